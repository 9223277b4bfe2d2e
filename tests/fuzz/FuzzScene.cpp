// Fuzz target: the scene reader (scenes/README.md), with the shipped meshes and sensors beside it.
#include "FuzzInput.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/scene/SceneFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = trellis::fuzz::writeInput(data, size, "scenes/fuzz.yaml");
  try {
    trellis::loadSceneTemplate(path);
  } catch (const trellis::Error&) {
  }
  return 0;
}
