// Gravity on the fluid (Guo body force rho g): a closed box at rest develops the hydrostatic
// pressure p(z) = p0 - rho g z. Reference: hydrostatics, dp/dz = -rho g. The lattice equation of
// state is linear (p = cs2 rho c^2) and the body force is a constant density, so the discrete
// steady state is exactly linear; the tolerance (1e-6 relative) covers the decay of the initial
// acoustic transient over the simulated time.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "coupling/run/Simulation.h"
#include "lbm/units/UnitConverter.h"

using namespace ballast::coupling;

TEST(Gravity, HydrostaticPressureInAClosedBox) {
  const char* text = R"(
[run]
end_time_s = 2.0
[lattice]
dx_m = 0.005
dt_s = 0.001
[fluid]
density_kg_m3 = 1000.0
rheology = "newtonian"
viscosity_Pa_s = 7.5                # lattice nu = 0.3: acoustic modes decay in ~150 steps
[domain]
shape = "box"
box_size_m = [0.02, 0.02, 0.1]
fluid_gravity_m_s2 = [0.0, 0.0, -9.81]
)";
  auto reader = CaseReader::fromString(text, {}, "hydrostatic.toml");
  const auto out = std::filesystem::path(::testing::TempDir()) / "hydrostatic";
  std::filesystem::remove_all(out);
  Simulation sim(readScene(reader), {out, true, false});
  ASSERT_EQ(sim.run().exitCode, 0);
  const auto& f = sim.fluid();
  const auto& b = f.block();
  const auto& units = sim.derived().units;
  const double pBottom = units.pressureToSI(f.cell(b.index(1, 1, 0)).rho);
  const double pTop = units.pressureToSI(f.cell(b.index(1, 1, b.size[2] - 1)).rho);
  const double expected = 1000.0 * 9.81 * (b.size[2] - 1) * 0.005;
  EXPECT_NEAR(pBottom - pTop, expected, 1e-6 * expected);
  EXPECT_LT(std::abs(f.cell(b.index(1, 1, 10)).u[2]), 1e-8);
}
