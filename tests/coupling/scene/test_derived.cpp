// Derived lattice parameters (issue 2): checked against hand-computed conversions
// nu_lat = nu dt / dx^2, tau = 1/2 + 3 nu_lat (Krueger et al. 2017, Eq. 7.14), Ma = u_lat sqrt(3).
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/scene/CaseReader.h"
#include "coupling/scene/Derived.h"

using namespace ballast::coupling;

namespace {
const char* kPipe = R"(
[run]
end_time_s = 3.0
[lattice]
collision = "regularized"
dx_m = 0.015
target_mach = 0.1
[les]
enabled = true
[fluid]
density_kg_m3 = 1100.0
rheology = "power_law"
consistency_K_Pa_sn = 2.1
flow_index_n = 0.22
viscosity_floor_Pa_s = 0.01
viscosity_cap_Pa_s = 10.0
[domain]
shape = "pipe"
pipe_diameter_m = 0.3
height_m = 2.0
[inlet]
law = "constant"
velocity_m_s = 3.5
)";

Derived deriveFrom(const std::string& text, std::vector<std::string> overrides = {}) {
  auto r = CaseReader::fromString(text, overrides, "t");
  return derive(readScene(r));
}

std::string refusal(const std::string& text, std::vector<std::string> overrides) {
  try {
    deriveFrom(text, overrides);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Derived, PaperPipeLatticeUnits) {
  const Derived d = deriveFrom(kPipe);
  const double dt = 0.1 / std::sqrt(3.0) * 0.015 / 3.5;  // target Mach 0.1 at 3.5 m/s
  EXPECT_NEAR(d.units.dt, dt, 1e-15);
  EXPECT_NEAR(d.mach, 0.1, 1e-12);
  const double nuFloor = 0.01 / 1100.0 * dt / (0.015 * 0.015);
  EXPECT_NEAR(d.model.nuMin, nuFloor, 1e-15);
  EXPECT_NEAR(d.tauFloor, 0.5 + 3.0 * nuFloor, 1e-14);
  // Shear rate where K gammaDot^(n-1) = floor: (0.01/2.1)^(1/(0.22-1)) = 948.9 1/s (DEVELOPERS.md: ~950)
  EXPECT_NEAR(d.gammaFloor_1_s, std::pow(0.01 / 2.1, 1.0 / (0.22 - 1.0)), 1e-9);
  EXPECT_NEAR(d.gammaFloor_1_s, 948.86, 0.01);
  EXPECT_EQ(d.cells[0], 22);
  EXPECT_EQ(d.cells[2], 133);
}

TEST(Derived, MachAboveLimitIsRefusedWithASuggestion) {
  const auto e = refusal(kPipe, {"lattice.target_mach=0.45", "lattice.max_mach=0.3"});
  EXPECT_NE(e.find("exceeds lattice.max_mach = 0.3"), std::string::npos) << e;
  EXPECT_NE(e.find("use lattice.dt_s <="), std::string::npos) << e;
}

TEST(Derived, TauTooCloseToHalfIsRefusedForTheOperator) {
  const auto e = refusal(kPipe, {"lattice.collision=bgk", "les.enabled=false"});
  EXPECT_NE(e.find("below 0.51, the stability limit of lattice.collision = \"bgk\" without an eddy viscosity"), std::string::npos) << e;
  EXPECT_NE(e.find("turn les.enabled = true"), std::string::npos) << e;
}

// lattice.stability_limit = "warn" (for stability maps, docs/stability.md): the same scene the
// test above refuses is derived, and the refusal's text becomes a warning, so nothing is lost.
TEST(Derived, StabilityLimitWarnRunsBelowTheLimitWithTheRefusalAsWarning) {
  const Derived d = deriveFrom(kPipe, {"lattice.collision=bgk", "les.enabled=false", "lattice.stability_limit=warn"});
  EXPECT_LT(d.tauMin, d.tauLimit);
  bool found = false;
  for (const auto& w : d.warnings) found |= w.find("below 0.51, the stability limit") != std::string::npos;
  EXPECT_TRUE(found);
  EXPECT_NE(refusal(kPipe, {"lattice.stability_limit=ignore"}).find("lattice.stability_limit"), std::string::npos);
}
