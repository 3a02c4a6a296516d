#pragma once
// HDF5 checkpoint of a run: everything needed to continue bit for bit. Written to a temporary
// file and renamed, so the previous checkpoint stays valid until the new one is complete.
//   /steps (int64), /time_s, /series_rows (int64), /scene_toml (string), /blocks (int64: the
//   blocks of the decomposition, one file per block; absent in older files: 1)
//   /fluid_state (double[], this block's); with stones: /dem (group, dem/io/Checkpoint.h) and
//   /coupling_state (double[], the coupling's own state)
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dem/io/WorldState.h"

namespace ballast::coupling {

struct CheckpointData {
  std::int64_t steps = 0;
  double time_s = 0.0;
  std::int64_t seriesRows = 0;
  std::int64_t blocks = 1;
  std::string sceneToml;
  std::vector<double> fluid;
  std::optional<dem::WorldState> world;
  std::vector<double> coupling;
};

void writeCheckpoint(const std::filesystem::path& path, const CheckpointData& data);
CheckpointData readCheckpoint(const std::filesystem::path& path);

}  // namespace ballast::coupling
