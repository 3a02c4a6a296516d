// The default case (README's first command): one 30 mm stone (rho 2650) on the screen of the
// 300 mm pipe in the paper's slurry, Eq. 13 ramp, unresolved route at the paper's 15 mm cells.
// Reference: the paper's single-stone pick-up velocity, 1.00 m/s (Sec. 4, Fig. 10;
// ../shared/reference/paper.toml working_condition.single_pickup_m_s.d30mm). Tolerance 25 %: the
// route's documented deviation for this stone is -19 % (docs/unresolved.md: 0.81 m/s; the 75 mm
// stone is within 5.4 %), so a change in the coupling that moves it by a few % more fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "RunFiles.h"
#include "coupling/run/Simulation.h"

using namespace ballast::coupling;
namespace fs = std::filesystem;

TEST(PickUpScene, DefaultSingleStoneNearThePaper) {
  const fs::path out = fs::path(::testing::TempDir()) / "pickup_default";
  fs::remove_all(out);
  Simulation sim(test::sceneFrom("cases/default.toml", {"output.vtk_every_s=0", "checkpoint.every_s=0"}),
                 RunOptions{out, true, false});
  ASSERT_EQ(sim.run().exitCode, 0);
  const std::string report = sim.pickUpReport();
  RecordProperty("report", report);
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  const auto& lifted = j["results"]["pickup"]["single_stone_lifted"];
  ASSERT_FALSE(lifted.is_null()) << report;
  const double u = lifted["inlet_velocity_m_s"].get<double>();
  EXPECT_NEAR(u / 1.00, 1.0, 0.25) << report;
  // Onset before lift, lift before the stone leaves the section.
  EXPECT_LT(j["results"]["pickup"]["onset"]["inlet_velocity_m_s"].get<double>(), u);
  EXPECT_GT(j["results"]["pickup"]["group_80_percent_out"]["inlet_velocity_m_s"].get<double>(), u);
}

// analysis.stop_at_pickup ends the run 0.2 s (analysis.stop_delay_s) after the single-stone
// pick-up. Reference: the same scene run to its end. dt comes from run.end_time_s in both, so the
// stopped run is the full one cut short: the same pick-up to the last bit (one process, the same
// thread count), and its last series row is the first one at or after the lift + 0.2 s.
TEST(PickUpScene, StopAtPickUpCutsTheFullRunShortAfterTheSameLift) {
  auto runDefault = [](const std::string& name, std::vector<std::string> sets) {
    const fs::path out = fs::path(::testing::TempDir()) / name;
    fs::remove_all(out);
    sets.insert(sets.end(), {"output.vtk_every_s=0", "checkpoint.every_s=0"});
    Simulation sim(test::sceneFrom("cases/default.toml", sets), RunOptions{out, true, false});
    const RunResult r = sim.run();
    EXPECT_EQ(r.exitCode, 0) << r.message;
    std::ifstream in(out / "summary.json");
    return std::make_pair(nlohmann::json::parse(in), r.message);
  };
  const auto [full, fullMessage] = runDefault("pickup_full", {});
  const auto [cut, cutMessage] = runDefault("pickup_stopped", {"analysis.stop_at_pickup=true", "analysis.stop_delay_s=0.2"});
  const auto& lifted = full["results"]["pickup"]["single_stone_lifted"];
  ASSERT_FALSE(lifted.is_null());
  EXPECT_EQ(cut["results"]["pickup"]["single_stone_lifted"], lifted);
  EXPECT_EQ(cut["results"]["pickup"]["onset"], full["results"]["pickup"]["onset"]);
  EXPECT_TRUE(fullMessage.empty());
  EXPECT_NE(cutMessage.find("analysis.stop_at_pickup"), std::string::npos) << cutMessage;
  const double tLift = lifted["time_s"].get<double>(), tEnd = cut["results"]["time_s"].get<double>();
  EXPECT_GE(tEnd, tLift + 0.2 - 1e-9);
  EXPECT_LT(tEnd, tLift + 0.2 + 0.02 + 1e-9);  // output.series_every_s = 0.02 in cases/default.toml
  EXPECT_LT(cut["results"]["steps_done"].get<double>(), full["results"]["steps_done"].get<double>());
}
