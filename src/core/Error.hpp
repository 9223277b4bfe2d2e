#pragma once
// Every library reports problems by throwing trellis::Error; only the CLI prints and exits.
#include <stdexcept>
#include <string>

namespace trellis {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace trellis
