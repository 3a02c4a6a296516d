#pragma once
// HDF5 checkpoint of a run: everything needed to continue bit for bit. Written to a temporary
// file and renamed, so the previous checkpoint stays valid until the new one is complete.
//   /steps (int64), /time_s, /series_rows (int64), /scene_toml (string)
//   /fluid/state (double[]), /dem/state (double[], optional)
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ballast::coupling {

struct CheckpointData {
  std::int64_t steps = 0;
  double time_s = 0.0;
  std::int64_t seriesRows = 0;
  std::string sceneToml;
  std::vector<double> fluid;
  std::vector<double> dem;
};

void writeCheckpoint(const std::filesystem::path& path, const CheckpointData& data);
CheckpointData readCheckpoint(const std::filesystem::path& path);

}  // namespace ballast::coupling
