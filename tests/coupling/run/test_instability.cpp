// An unstable run stops with where, when and which quantity, and keeps its last good checkpoint.
// The scene drives a periodic box with a body force of 0.03 (lattice) per step, so |u| passes the
// 0.5 health limit at step 17 (u = 0.03 n); checkpoints every 5 steps leave step 15 as the last good one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "coupling/output/Checkpoint.h"
#include "coupling/run/Simulation.h"

using namespace ballast::coupling;
namespace fs = std::filesystem;

TEST(Instability, StopsWithLocationTimeQuantityAndKeepsLastCheckpoint) {
  // F_lattice = F dt^2 / (rho dx) = 0.03  ->  F = 0.03 * 1000 * 0.01 / 1e-6 = 3e5 N/m^3
  const char* text = R"(
[run]
end_time_s = 0.1
health_check_every_steps = 1
[lattice]
dx_m = 0.01
dt_s = 0.001
max_mach = 0.6
[fluid]
density_kg_m3 = 1000.0
rheology = "newtonian"
viscosity_Pa_s = 10.0
[domain]
shape = "box"
box_size_m = [0.04, 0.04, 0.04]
periodic = [true, true, true]
body_force_N_m3 = [300000.0, 0.0, 0.0]
[checkpoint]
every_s = 0.005
)";
  auto reader = CaseReader::fromString(text, {}, "unstable.toml");
  const fs::path out = fs::path(::testing::TempDir()) / "unstable";
  fs::remove_all(out);
  Simulation sim(readScene(reader), {out, true, false});
  const RunResult r = sim.run();
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_EQ(r.status, "unstable");
  EXPECT_NE(r.message.find("unstable at step 17"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("velocity"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("in cell (0, 0, 0)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("t = 0.017 s"), std::string::npos) << r.message;
  const auto cp = readCheckpoint(out / "checkpoint.h5");
  EXPECT_EQ(cp.steps, 15);
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["status"], "unstable");
}
