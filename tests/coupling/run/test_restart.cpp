// A run restarted from its checkpoint continues bit for bit (DEVELOPERS.md, Standards): the
// populations, the power-law shear-rate state and the time series equal those of an
// uninterrupted run exactly. Reference: the uninterrupted run itself (a conservation of state).
#include <gtest/gtest.h>

#include <filesystem>

#include "RunFiles.h"
#include "coupling/run/Simulation.h"

using namespace ballast::coupling;
using ballast::coupling::test::slurp;
namespace fs = std::filesystem;

namespace {
Scene tinyPipe(std::vector<std::string> overrides) { return test::sceneFrom("tests/coupling/output/tiny_pipe.toml", overrides); }

// The run to 0.6 s in one go, and to 0.3 s then restarted to 0.6 s, with the same overrides.
void expectRestartBitForBit(const std::string& name, const std::vector<std::string>& overrides) {
  const fs::path base = fs::path(::testing::TempDir()) / name;
  fs::remove_all(base);
  auto with = [&](std::vector<std::string> more) {
    more.insert(more.end(), overrides.begin(), overrides.end());
    return more;
  };
  RunOptions whole{base / "whole", true, false};
  Simulation uninterrupted(tinyPipe(with({"run.end_time_s=0.6"})), whole);
  ASSERT_EQ(uninterrupted.run().exitCode, 0);

  RunOptions part{base / "part", true, false};
  {
    Simulation first(tinyPipe(with({"run.end_time_s=0.3", "checkpoint.every_s=0.3"})), part);
    ASSERT_EQ(first.run().exitCode, 0);
  }
  part.restart = true;
  Simulation resumed(restartScene(part.out, {"run.end_time_s=0.6"}), part);
  ASSERT_EQ(resumed.run().exitCode, 0);

  EXPECT_EQ(resumed.fluid().steps(), uninterrupted.fluid().steps());
  const auto a = uninterrupted.fluid().saveState(), b = resumed.fluid().saveState();
  ASSERT_EQ(a.size(), b.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.size(); ++k) differing += (a[k] != b[k]);
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(slurp(whole.out / "series.csv"), slurp(part.out / "series.csv"));
}
}  // namespace

TEST(Restart, ContinuesBitForBit) { expectRestartBitForBit("restart", {}); }

// WALE keeps a per-cell nu_t between steps (the next collision reads it): the checkpoint carries
// it. Negative control (2026-12-21): with WaleClosure::state() empty this test fails.
TEST(Restart, ContinuesBitForBitWithWale) {
  expectRestartBitForBit("restart_wale", {"les.model=wale", "lattice.stability_limit=warn"});
}
