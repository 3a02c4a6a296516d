// Scenes with stones (the unresolved route through Simulation): a restart continues bit for bit
// (fluid populations and force fields, DEM state, series), bad [stones] input is refused naming
// the key, and the stones' momentum balance holds in the pipe. Reference for the restart: the
// uninterrupted run itself.
#include <gtest/gtest.h>

#include <filesystem>

#include "RunFiles.h"
#include "coupling/run/Simulation.h"
#include "coupling/scene/Derived.h"

using namespace ballast::coupling;
using ballast::coupling::test::slurp;
namespace fs = std::filesystem;

namespace {
Scene stonePipe(std::vector<std::string> overrides) {
  return test::sceneFrom("tests/coupling/run/tiny_stone_pipe.toml", overrides);
}
std::string errorOf(const std::vector<std::string>& overrides) {
  try {
    stonePipe(overrides);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

namespace {
struct RestartCase {
  std::string caseFile = "tests/coupling/run/tiny_stone_pipe.toml";
  std::string split = "run.end_time_s=0.2", end = "run.end_time_s=0.4";
  std::size_t stones = 2;
};

void expectRestartBitForBit(const std::string& name, std::vector<std::string> overrides, const RestartCase& c = {}) {
  const fs::path base = fs::path(::testing::TempDir()) / name;
  fs::remove_all(base);
  RunOptions whole{base / "whole", true, false};
  auto all = overrides;
  all.push_back(c.end);
  Simulation uninterrupted(test::sceneFrom(c.caseFile, all), whole);
  ASSERT_EQ(uninterrupted.run().exitCode, 0);
  ASSERT_NE(uninterrupted.stones(), nullptr);
  ASSERT_EQ(uninterrupted.stones()->world().particles().size(), c.stones);

  RunOptions part{base / "part", true, false};
  std::vector<ballast::lbm::CellType> flagsAtCheckpoint;
  {
    auto firstPart = overrides;
    firstPart.push_back(c.split);
    Simulation first(test::sceneFrom(c.caseFile, firstPart), part);
    ASSERT_EQ(first.run().exitCode, 0);
    flagsAtCheckpoint = first.fluid().flags().type;
  }
  part.restart = true;
  Simulation resumed(restartScene(part.out, {c.end}), part);
  // Before its first step the restarted fluid has the cell types the run had at the checkpoint
  // (the resolved route's Solid cells come from the checkpointed mapping, not from the geometry).
  EXPECT_TRUE(flagsAtCheckpoint == resumed.fluid().flags().type);
  ASSERT_EQ(resumed.run().exitCode, 0);

  const auto a = uninterrupted.fluid().saveState(), b = resumed.fluid().saveState();
  ASSERT_EQ(a.size(), b.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.size(); ++k) differing += (a[k] != b[k]);
  EXPECT_EQ(differing, 0u);
  const auto& P = uninterrupted.stones()->world().particles();
  const auto& Q = resumed.stones()->world().particles();
  ASSERT_EQ(P.size(), Q.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    EXPECT_EQ(P.position[i], Q.position[i]);
    EXPECT_EQ(P.velocity[i], Q.velocity[i]);
  }
  EXPECT_EQ(slurp(whole.out / "series.csv"), slurp(part.out / "series.csv"));
  // The stones moved: the test is not about a bed at rest.
  double speed = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) speed += std::abs(P.velocity[i].z());
  EXPECT_GT(speed, 1e-3);
}
}  // namespace

TEST(StoneScene, RestartContinuesBitForBit) { expectRestartBitForBit("stone_restart", {}); }

// With k-epsilon the checkpoint carries k, eps and nu_t as well (the wall slip follows from them).
TEST(StoneScene, RestartWithKEpsilonContinuesBitForBit) {
  expectRestartBitForBit("stone_restart_rans", {"les.enabled=false", "rans.model=\"k_epsilon\""});
}

// Turbulent dispersion keeps each stone's seen fluctuation u' in the checkpoint (its deviates are
// keyed by seed, stone and step, not drawn from a stream); the absorbing outlet is stateless. The
// fluctuation acts: the stones end elsewhere than without it.
TEST(StoneScene, RestartWithTurbulentDispersionContinuesBitForBit) {
  const std::vector<std::string> rans = {"les.enabled=false", "rans.model=\"k_epsilon\"", "outlet.absorbing=true"};
  auto dispersed = rans;
  dispersed.push_back("coupling.turbulent_dispersion=true");
  expectRestartBitForBit("stone_restart_dispersion", dispersed);
  auto end = [](std::vector<std::string> o) {
    o.push_back("run.end_time_s=0.4");
    Simulation run(test::sceneFrom("tests/coupling/run/tiny_stone_pipe.toml", o),
                   RunOptions{fs::path(::testing::TempDir()) / "stone_dispersion_effect", true, false});
    EXPECT_EQ(run.run().exitCode, 0);
    return run.stones()->world().particles().position;
  };
  const auto with = end(dispersed), without = end(rans);
  ASSERT_EQ(with.size(), without.size());
  double moved = 0.0;
  for (std::size_t i = 0; i < with.size(); ++i) moved += (with[i] - without[i]).norm();
  EXPECT_GT(moved, 1e-6) << "the dispersion changed nothing";
}

// The resolved route's checkpoint carries the sphere mapping (owners of the covered cells, marked
// Solid again on restart), the previous step's loads and the mass bookkeeping: a 20 mm stone at
// 8 cells per diameter lifted by a fast ramp in a small viscous pipe continues bit for bit.
TEST(StoneScene, ResolvedRouteRestartContinuesBitForBit) {
  RestartCase c;
  c.caseFile = "cases/crosscheck/single_20mm_viscous_resolved.toml";
  c.split = "run.end_time_s=0.1";
  c.end = "run.end_time_s=0.2";
  c.stones = 1;
  expectRestartBitForBit("stone_restart_resolved",
                         {"lattice.dt_s=2e-4", "domain.pipe_diameter_m=0.05", "domain.height_m=0.1", "inlet.ramp_start_s=0",
                          "inlet.ramp_rate_m_s2=1.5", "output.vtk_every_s=0", "checkpoint.every_s=0.1"},
                         c);
}

TEST(StoneScene, RefusesTwoTurbulenceClosures) {
  const std::string e = errorOf({"les.enabled=true", "rans.model=\"k_epsilon\""});
  EXPECT_NE(e.find("rans.model"), std::string::npos) << e;
  EXPECT_NE(e.find("les.enabled"), std::string::npos) << e;
}

TEST(StoneScene, RefusesBadStoneInputNamingTheKey) {
  EXPECT_NE(errorOf({"stones.total_mass_kg=1.0"}).find("exactly one of stones.count and stones.total_mass_kg"),
            std::string::npos);
  EXPECT_NE(errorOf({"stones.diameter_m=0.08"}).find("stones.diameter_m"), std::string::npos);
  EXPECT_NE(errorOf({"stones.density_kg_m3=50"}).find("stones.density_kg_m3"), std::string::npos);
  EXPECT_NE(errorOf({"coupling.kernel_radius_factor=1.2"}).find("coupling.kernel_radius_factor"), std::string::npos);
  EXPECT_NE(errorOf({"coupling.drag=\"stokes\""}).find("coupling.drag"), std::string::npos);
  EXPECT_NE(errorOf({"domain.periodic_z=true"}).find("[stones] needs"), std::string::npos);
  EXPECT_NE(errorOf({"coupling.dem_decomposition=\"stripes\""}).find("coupling.dem_decomposition"), std::string::npos);
  EXPECT_NE(errorOf({"stones.sliding_friction=-0.1"}).find("stones.sliding_friction"), std::string::npos);
  EXPECT_NE(errorOf({"stones.wall_restitution=0"}).find("stones.wall_restitution"), std::string::npos);
  EXPECT_NE(errorOf({"stones.wall_rolling_friction=1.5"}).find("stones.wall_rolling_friction"), std::string::npos);
  // The shape factor acts through the two laws that take it, and is refused with the others.
  EXPECT_NE(errorOf({"stones.shape_factor=0.91"}).find("stones.shape_factor"), std::string::npos);
  EXPECT_EQ(errorOf({"stones.shape_factor=0.91", "coupling.drag=\"gidaspow\""}), "");
  EXPECT_EQ(errorOf({"stones.shape_factor=0.91", "coupling.drag=\"ganser\""}), "");
  // The self-induced correction is for the single-stone laws; Gidaspow's runs (and ballast check) say so.
  EXPECT_FALSE(stonePipe({"coupling.drag=\"gidaspow\""}).coupling.selfInducedCorrection);
  EXPECT_TRUE(stonePipe({"coupling.drag=\"ganser\""}).coupling.selfInducedCorrection);
}

// The contact coefficients reach the DEM: Table 3 of the paper unless the case file says otherwise
// (restitution 0.35 / 0.55, sliding friction 1 / 0.5, rolling friction 0.05 / 0.15 for
// stone-stone / stone-wall), each key on its own pair.
TEST(StoneScene, ContactCoefficientsAreTable3UnlessTold) {
  const fs::path out = fs::path(::testing::TempDir()) / "stone_pairs";
  auto pairsOf = [&](std::vector<std::string> overrides) {
    fs::remove_all(out);
    overrides.push_back("output.vtk_every_s=0");
    Simulation sim(stonePipe(overrides), RunOptions{out, true, false});
    const auto& w = sim.stones()->world();
    return std::pair{w.pair(0, 0), w.pair(0, 1)};
  };
  const auto [ss, sw] = pairsOf({});
  EXPECT_EQ(ss.slidingFriction, 1.0);
  EXPECT_EQ(ss.rollingFriction, 0.05);
  EXPECT_EQ(sw.slidingFriction, 0.5);
  EXPECT_EQ(sw.rollingFriction, 0.15);
  const auto [ss2, sw2] = pairsOf({"stones.sliding_friction=0.3", "stones.wall_rolling_friction=0.2",
                                   "stones.restitution=0.9"});
  EXPECT_EQ(ss2.slidingFriction, 0.3);
  EXPECT_EQ(ss2.rollingFriction, 0.05);
  EXPECT_EQ(sw2.slidingFriction, 0.5);
  EXPECT_EQ(sw2.rollingFriction, 0.2);
  EXPECT_LT(ss2.dampingRatio, ss.dampingRatio);  // a livelier restitution, less damping
  EXPECT_EQ(sw2.dampingRatio, sw.dampingRatio);
}

// The resolved route on 2 cells per stone diameter went unstable at its first steps: refused now,
// naming the route, the diameter and dx, with the dx for 8 cells per diameter.
TEST(StoneScene, ResolvedRouteRefusesTooFewCellsPerDiameter) {
  try {
    derive(stonePipe({"coupling.route=\"resolved\"", "checkpoint.every_s=0"}));
    FAIL() << "accepted 2 cells per diameter";
  } catch (const CaseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("coupling.route = \"resolved\""), std::string::npos) << m;
    EXPECT_NE(m.find("2 cells per diameter"), std::string::npos) << m;
    EXPECT_NE(m.find("lattice.dx_m <= 0.0025"), std::string::npos) << m;
  }
}

// coupling.route = "resolved" through a scene: the stone is mapped onto the lattice, and the
// cells it covers hold its volume (a sphere of 8 cells per diameter covers 268 cell centres;
// 4/3 pi 4^3 = 268.1: the staircase volume within 3 %).
TEST(StoneScene, ResolvedRouteMapsTheStoneOntoTheLattice) {
  const fs::path out = fs::path(::testing::TempDir()) / "stone_resolved";
  fs::remove_all(out);
  Scene s = test::sceneFrom("cases/crosscheck/single_20mm_viscous_resolved.toml",
                            {"run.end_time_s=0.3", "output.vtk_every_s=0", "domain.height_m=0.1"});
  Simulation sim(std::move(s), RunOptions{out, true, false});
  ASSERT_EQ(sim.run().exitCode, 0);
  const auto& b = sim.fluid().block();
  std::size_t solid = 0;
  for (std::size_t i = 0; i < b.cellCount(); ++i) solid += sim.fluid().flags()[i] == ballast::lbm::CellType::Solid;
  const double sphereCells = 4.0 / 3.0 * M_PI * 64.0;
  EXPECT_NEAR(double(solid) / sphereCells, 1.0, 0.03) << solid << " solid cells";
  EXPECT_EQ(sim.stones()->world().particles().size(), 1u);
}

// With no inflow before the end, lattice.target_mach cannot set dt: the scene is refused naming
// the keys (it used to derive dt = 1e8 s and run no step).
TEST(StoneScene, ZeroInletCannotSetTheTimeStepFromTheMachNumber) {
  const Scene s = test::sceneFrom("cases/crosscheck/single_20mm_viscous_resolved.toml", {"run.end_time_s=0.1"});
  try {
    derive(s);
    FAIL() << "no error";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("give lattice.dt_s"), std::string::npos) << e.what();
  }
}

// A restart that extends a ramp would move a dt derived from lattice.target_mach (the peak inlet
// velocity grows): refused, naming the dt to keep; with that dt given, it continues.
TEST(StoneScene, RestartKeepsTheCheckpointTimeStep) {
  const fs::path out = fs::path(::testing::TempDir()) / "restart_dt";
  fs::remove_all(out);
  {
    Simulation first(test::sceneFrom("cases/crosscheck/single_20mm_viscous_unresolved.toml",
                                     {"run.end_time_s=0.5", "checkpoint.every_s=0.25", "output.vtk_every_s=0"}),
                     RunOptions{out, true, false});
    ASSERT_EQ(first.run().exitCode, 0);
  }
  std::string message;
  try {
    Simulation resumed(restartScene(out, {"run.end_time_s=1.0"}), RunOptions{out, true, true});
  } catch (const CaseError& e) {
    message = e.what();
  }
  const auto at = message.find("--set lattice.dt_s=");
  ASSERT_NE(at, std::string::npos) << message;
  const std::string keep = message.substr(at + 6, message.find(' ', at + 6) - at - 6);  // "lattice.dt_s=..."
  Simulation resumed(restartScene(out, {"run.end_time_s=1.0", keep}), RunOptions{out, true, true});
  EXPECT_EQ(resumed.run().exitCode, 0);
}
