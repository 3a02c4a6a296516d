// The impulse of the external loads (Particles::externalImpulse, what the unresolved coupling
// reads back as the mean load of its DEM sub-steps).
#include "../Scenarios.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ballast::dem::test {
namespace {

// The impulse of the external loads is their time integral: on a free stone (no gravity, no
// contact) it equals the momentum change, m (v - v0) = sum F dt, to round-off: 800 half-kicks,
// each rounding v (|v| < 3 m/s) at eps, against |v - v0| ~ 2.5 m/s, bound ~1e-13 relative.
TEST(World, ExternalImpulseIsTheMomentumTheLoadsGave) {
  Scenario c;
  c.config.gravity_m_s2 = Eigen::Vector3d::Zero();
  World w = makeWorld(c);
  StoneSpec s;
  s.radius_m = 0.01;
  s.velocity_m_s = Eigen::Vector3d(0.1, 0.0, -0.2);
  w.addStone(s);
  const Eigen::Vector3d v0 = w.particles().velocity[0];
  for (int k = 0; k < 400; ++k) {
    w.setExternalForce(0, Eigen::Vector3d(std::sin(0.01 * k), 0.3, -1.0 + 0.002 * k));
    w.step(7e-5);
  }
  const Eigen::Vector3d gained = w.particles().mass[0] * (w.particles().velocity[0] - v0);
  EXPECT_LT((gained - w.particles().externalImpulse[0]).norm(), 1e-12 * w.particles().externalImpulse[0].norm());
  w.clearExternalImpulse();
  EXPECT_EQ(w.particles().externalImpulse[0], Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace ballast::dem::test
