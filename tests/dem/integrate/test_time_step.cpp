#include "../Scenarios.h"
#include "dem/integrate/TimeStep.h"

#include <gtest/gtest.h>

#include <numbers>
#include <sstream>

namespace ballast::dem::test {
namespace {

// Reference: EDEM manual / Li et al. 2005, dt_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766).
// For R = 15 mm, rho = 2650, E = 5e7 Pa, nu = 0.25 (G = 2e7 Pa): 5.916e-4 s (hand value).
TEST(TimeStep, RayleighTimeOfDefaultBallast) {
  const double expected = std::numbers::pi * 0.015 * std::sqrt(2650.0 / 2.0e7) / (0.1631 * 0.25 + 0.8766);
  EXPECT_NEAR(rayleighTimeStep(0.015, 2650.0, 2.0e7, 0.25), expected, 1e-15);
  EXPECT_NEAR(expected, 5.916e-4, 1e-6);
}

TEST(TimeStep, WorldRefusesStepAboveLimitAndQuotesIt) {
  World w = makeWorld();
  w.addStone({0.015, {0, 0, 1}, {}, {}, kBallast});
  const double limit = w.stableTimeStep();
  EXPECT_NEAR(limit, 0.2 * 5.916e-4, 1e-7);  // default safety fraction 0.2
  std::ostringstream quoted;
  quoted << limit;
  try {
    w.step(1.01 * limit);
    FAIL() << "a too large time step was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(quoted.str()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Rayleigh"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(w.step(limit));
}

}  // namespace
}  // namespace ballast::dem::test
