#pragma once
#include <string>

namespace trellis {

// Lower-case hex SHA-256 of a file's bytes (OpenSSL); throws trellis::Error naming the file.
std::string sha256OfFile(const std::string& path);

}  // namespace trellis
