#include "trellis/core/Types.hpp"

#include <cstring>

namespace trellis {

namespace {
constexpr const char* kClassNames[kClassCount] = {"none", "ground", "structure", "parallelepiped",
                                                  "tree", "robot", "other"};
}

const char* className(SemanticClass c) {
  const auto i = static_cast<std::uint32_t>(c);
  return i < kClassCount ? kClassNames[i] : "invalid";
}

bool parseClassName(const char* name, SemanticClass& out) {
  for (int i = 0; i < kClassCount; ++i) {
    if (std::strcmp(name, kClassNames[i]) == 0) {
      out = static_cast<SemanticClass>(i);
      return true;
    }
  }
  return false;
}

}  // namespace trellis
