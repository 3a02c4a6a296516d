// The series' mass flux columns in a steady k-epsilon water pipe. Reference: mass conservation; in a
// steady flow every face carries the inflow. The scene is the water group's pipe section
// (cases/unresolved/water_group_table2.toml: 15 mm cells, regularized, k-epsilon, tau 0.500012)
// without stones, on halfway (staircase) links. One step's face flux there carries the lattice's
// odd-even mode (docs/unresolved.md; Bouzidi links do not carry it), alternating in
// sign from step to step and from face to face (tests/lbm/test_inlet_flux.cpp), so the series
// reports the mean of two consecutive steps. Measured (2026-12-25): in 11.30973 kg/s, the last face
// 11.30973 over two steps and 10.55000 on one step alone (-6.7 %). Tolerance 2e-3 of the inflow:
// the mode's mean over two steps vanishes and what is left is the start's acoustic transient,
// checked by the row before. The test also requires one step alone to be off by more than that, so
// it fails if the series goes back to one step or if this scene loses the mode it is about.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "coupling/run/Simulation.h"

using namespace ballast::coupling;

TEST(SeriesFlux, SteadyKEpsilonPipeCarriesTheInflowThroughTheLastFace) {
  const char* text = R"(
[run]
end_time_s = 6.0
[lattice]
collision = "regularized"
dx_m = 0.015
target_mach = 0.1
[rans]
model = "k_epsilon"
[fluid]
density_kg_m3 = 1000.0
rheology = "newtonian"
viscosity_Pa_s = 0.001
[domain]
shape = "pipe"
wall = "staircase"
pipe_diameter_m = 0.12
height_m = 0.6
[inlet]
law = "ramp"
ramp_start_s = 0.0
ramp_rate_m_s2 = 2.0
ramp_max_m_s = 1.0
[outlet]
absorbing = true
[output]
vtk_every_s = 0.0
series_every_s = 1.0
)";
  auto reader = CaseReader::fromString(text, {}, "series_flux.toml");
  const auto out = std::filesystem::path(::testing::TempDir()) / "series_flux";
  std::filesystem::remove_all(out);
  Simulation sim(readScene(reader), {out, true, false});
  ASSERT_EQ(sim.run().exitCode, 0);
  const auto in = sim.series().column("mass_flux_in_kg_s"), outFlux = sim.series().column("mass_flux_out_kg_s");
  ASSERT_GE(in.size(), 2u);
  const double q = in.back();
  EXPECT_NEAR(outFlux.back() / q, 1.0, 2e-3);
  EXPECT_NEAR(in[in.size() - 2] / q, 1.0, 2e-3) << "not steady";
  // One step alone: the populations now, the last face (the series' face, local = global on one block).
  const auto& units = sim.derived().units;
  const double toKgS = units.rho * units.dx * units.dx * units.dx / units.dt;
  const double oneStep = sim.fluid().massFluxZ(sim.derived().cells[2] - 2) * toKgS;
  EXPECT_GT(std::abs(oneStep / q - 1.0), 2e-3) << "the odd-even mode this test is about is absent: " << oneStep / q;
  std::printf("in %.5f kg/s, out (two steps) %.5f, out (one step) %.5f\n", q, outFlux.back(), oneStep);
}
