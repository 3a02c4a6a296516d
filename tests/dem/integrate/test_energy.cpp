// Energy conservation of an elastic, frictionless multi-sphere box (velocity Verlet).
#include "../Scenarios.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace ballast::dem::test {
namespace {

// Reference: a symplectic integrator keeps the total energy of a conservative system bounded
// (Hairer, Lubich & Wanner, Geometric Numerical Integration, Ch. IX). 27 spheres, 6 walls,
// e = 1, mu = 0, no gravity, dt = 2e-5 s ~ t_c/80 at 1 m/s; bound 0.1 % over 1e5 steps (brief).
TEST(VelocityVerlet, ElasticBoxConservesEnergy) {
  Scenario s;
  s.config.gravity_m_s2.setZero();
  s.stoneStone = frictionless(1.0);
  s.stoneWall = frictionless(1.0);
  World w = makeWorld(s);
  constexpr double L = 0.2, r = 0.015;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[a] = 1.0;
    w.addWall({"low", Plane{Eigen::Vector3d::Zero(), n}, kWall});
    w.addWall({"high", Plane{L * n, -n}, kWall});
  }
  std::mt19937_64 rng(7);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        w.addStone({r, Eigen::Vector3d(0.04 + 0.06 * i, 0.04 + 0.06 * j, 0.04 + 0.06 * k),
                    Eigen::Vector3d(u(), u(), u()) * 2.0, Eigen::Vector3d::Zero(), kBallast});
  const double e0 = w.kineticEnergy() + w.elasticEnergy();
  double worst = 0.0;
  for (int n = 0; n < 100000; ++n) {
    w.step(2e-5);
    if (n % 10 == 0) worst = std::max(worst, std::abs(w.kineticEnergy() + w.elasticEnergy() - e0) / e0);
  }
  std::printf("[figure] elastic box: max |E - E0|/E0 over 1e5 steps = %.3e, collisions %llu\n",
              worst, static_cast<unsigned long long>(w.collisions().total));
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(w.collisions().total, 20u);  // the box really collides
}

}  // namespace
}  // namespace ballast::dem::test
