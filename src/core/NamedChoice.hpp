#pragma once
// One of a few named choices, as users write them on the command line, in Python or in a file
// ("--frame lidar", Generator(frame="lidar")): one lookup and one error wording for every caller.
#include <array>
#include <string>
#include <utility>

#include "trellis/core/Error.hpp"

namespace trellis {

// The value named `value`; else throws trellis::Error "OPTION: unknown value 'V' (a, b, ...)".
template <typename Enum, std::size_t N>
Enum namedChoice(const std::string& option, const std::string& value,
                 const std::array<std::pair<const char*, Enum>, N>& choices) {
  std::string names;
  for (const auto& [name, e] : choices) {
    if (value == name) return e;
    names += (names.empty() ? "" : ", ") + std::string(name);
  }
  throw Error(option + ": unknown value '" + value + "' (" + names + ")");
}

}  // namespace trellis
