#pragma once
// A family of scenes: one case file, the cartesian product of `--vary key=v1,v2,...` lists, one
// run folder per combination under OUT/runs/, and one table OUT/sweep.csv (plus OUT/sweep.json,
// the plan). An interrupted sweep resumes: finished runs (a summary.json) are kept, a run with a
// checkpoint continues from it, any other partial run starts again.
#include <filesystem>
#include <string>
#include <vector>

namespace ballast::coupling {

struct SweepAxis {
  std::string key;                  // section.key
  std::vector<std::string> values;  // TOML values as written after '=' (strings in quotes)
};

// "key=v1,v2,..." -> axis; throws CaseError naming the argument when it has no key or no value.
SweepAxis parseSweepAxis(const std::string& argument);

struct SweepOptions {
  std::filesystem::path casePath;
  std::vector<std::string> overrides;  // --set, applied to every run
  std::vector<SweepAxis> vary;
  std::filesystem::path out;
  bool quiet = false;
};

struct SweepRun {
  std::string name;                    // folder under OUT/runs/
  std::vector<std::string> overrides;  // key=value of this combination
};

// The combinations in a stable order (first axis slowest) with their folder names.
std::vector<SweepRun> planSweep(const std::vector<SweepAxis>& vary);

// Validates every combination before the first run, runs what is not done, writes the table.
// Returns 0 when every run completed, else the first failing run's exit code.
int runSweep(const SweepOptions& options);

}  // namespace ballast::coupling
