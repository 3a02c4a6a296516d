// ballast sweep (coupling/run/Sweep.h): the plan is the cartesian product in a stable order, bad
// arguments and bad combinations are refused before anything runs, and an interrupted sweep
// resumes: finished runs are kept byte for byte, the missing one is run again and reaches the
// same pick-up as in the first pass (the runs are deterministic at a fixed thread count).
#include <gtest/gtest.h>

#include <filesystem>

#include "RunFiles.h"
#include "coupling/run/Sweep.h"
#include "coupling/scene/CaseReader.h"

using namespace ballast::coupling;
using ballast::coupling::test::slurp;
namespace fs = std::filesystem;

TEST(Sweep, PlanIsTheCartesianProductFirstAxisSlowest) {
  const auto runs = planSweep({parseSweepAxis("a.x=1,2"), parseSweepAxis("b.y=\"p,q\",\"r\"")});
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].name, "a.x=1__b.y=p_q");
  EXPECT_EQ(runs[1].overrides, (std::vector<std::string>{"a.x=1", "b.y=\"r\""}));
  EXPECT_EQ(runs[3].name, "a.x=2__b.y=r");
  EXPECT_THROW(parseSweepAxis("novalue="), CaseError);
  EXPECT_THROW(parseSweepAxis("=1,2"), CaseError);
  EXPECT_THROW(parseSweepAxis("a.x=1,,2"), CaseError);
}

TEST(Sweep, RefusesABadCombinationBeforeRunning) {
  const fs::path out = fs::path(::testing::TempDir()) / "sweep_bad";
  fs::remove_all(out);
  SweepOptions o{std::string(BALLAST_SOURCE_DIR) + "/tests/coupling/run/tiny_stone_pipe.toml", {},
                 {parseSweepAxis("stones.density_kg_m3=2650,-5")}, out, true};
  try {
    runSweep(o);
    FAIL() << "accepted a density of -5";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("stones.density_kg_m3"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(Sweep, ResumesAnInterruptedSweep) {
  const fs::path out = fs::path(::testing::TempDir()) / "sweep_resume";
  fs::remove_all(out);
  SweepOptions o{std::string(BALLAST_SOURCE_DIR) + "/tests/coupling/run/tiny_stone_pipe.toml", {"run.end_time_s=0.3"},
                 {parseSweepAxis("stones.density_kg_m3=2140,2650")}, out, true};
  ASSERT_EQ(runSweep(o), 0);
  const fs::path kept = out / "runs" / "stones.density_kg_m3=2140" / "summary.json";
  const fs::path lost = out / "runs" / "stones.density_kg_m3=2650" / "summary.json";
  const std::string keptBefore = slurp(kept), lostBefore = slurp(lost);
  auto pickupPart = [](const std::string& summary) { return summary.substr(summary.find("\"pickup\"")); };
  fs::remove(lost);  // as if killed before its summary
  ASSERT_EQ(runSweep(o), 0);
  EXPECT_EQ(slurp(kept), keptBefore);
  ASSERT_TRUE(fs::exists(lost));
  // Same pick-up and results; only the wall time and MLUPS (after "performance") may differ.
  const std::string a = pickupPart(lostBefore), b = pickupPart(slurp(lost));
  EXPECT_EQ(a.substr(0, a.find("\"performance\"")), b.substr(0, b.find("\"performance\"")));
  const std::string table = slurp(out / "sweep.csv");
  EXPECT_NE(table.find("stones.density_kg_m3=2650,2650,completed"), std::string::npos) << table;
  // A different sweep into the same folder is refused.
  o.vary = {parseSweepAxis("stones.density_kg_m3=2140")};
  EXPECT_THROW(runSweep(o), CaseError);
}
