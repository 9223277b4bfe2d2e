#pragma once
// The run behind `trellis generate`: reads and checks every input, then makes the dataset
// (or one shard of it) with the dataset library, printing progress and a summary.
#include <cstdint>
#include <string>

namespace trellis::cli {

struct GenerateArgs {
  std::string scene;
  std::string sensor;
  long long count = 1;
  std::uint64_t seed = 0;
  std::string out;
  int threads = 0;
  std::string frame = "sensor";
  std::string layout = "organized";
  std::string order = "destaggered";
  std::string encoding = "binary";
  std::string shard;        // "K/N", empty = the whole dataset
  bool contiguous = false;  // shard by contiguous ranges instead of interleaving
  bool resume = false;
  bool force = false;
  bool kitti = false;
  bool previews = false;
};

void runGenerate(const GenerateArgs& args);

}  // namespace trellis::cli
