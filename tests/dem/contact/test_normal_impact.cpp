// Normal impacts of spheres: elastic contact time and maximum overlap against Hertz theory, and
// the restitution recovered by the corrected damping mapping.
#include "../Scenarios.h"
#include "dem/integrate/TimeStep.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace ballast::dem::test {
namespace {

constexpr double kRadius = 0.015;  // 30 mm stone

struct ImpactResult {
  double contactTime;
  double maxOverlap;
  double restitution;
};

// Sphere-plane (plane = true) or sphere-sphere head-on impact at relative speed v, no gravity.
// The contact starts at t = 0 (stones just touching); its end is interpolated linearly between
// the two steps that bracket the zero of the overlap.
ImpactResult impact(double v, double restitution, bool plane, double dtPerContact = 2000.0) {
  Scenario s;
  s.config.gravity_m_s2.setZero();
  s.stoneStone = frictionless(restitution);
  s.stoneWall = frictionless(restitution);
  World w = makeWorld(s);
  const double m = sphereMass(kRadius, w.material(kBallast).density_kg_m3);
  const double eStar = effectiveYoungs(w.material(kBallast));
  const double mStar = plane ? m : 0.5 * m, rStar = plane ? kRadius : 0.5 * kRadius;
  const double dt = hertzContactTime(mStar, rStar, eStar, v) / dtPerContact;
  auto overlap = [&] {
    const auto& p = w.particles();
    return plane ? kRadius - p.position[0].z() : 2.0 * kRadius - (p.position[0] - p.position[1]).norm();
  };
  if (plane) {
    w.addWall(floorWall());
    w.addStone({kRadius, {0, 0, kRadius}, {0, 0, -v}, {0, 0, 0}, kBallast});
  } else {
    w.addStone({kRadius, {0, 0, kRadius}, {0, 0, -0.5 * v}, {0, 0, 0}, kBallast});
    w.addStone({kRadius, {0, 0, -kRadius}, {0, 0, 0.5 * v}, {0, 0, 0}, kBallast});
  }
  double previous = 0.0, maxOverlap = 0.0;
  for (int n = 1;; ++n) {
    w.step(dt);
    const double d = overlap();
    maxOverlap = std::max(maxOverlap, d);
    if (d <= 0.0 && n > 1) {
      const double tEnd = (n - 1) * dt + dt * previous / (previous - d);
      const double vOut = plane ? w.particles().velocity[0].z()
                                : w.particles().velocity[0].z() - w.particles().velocity[1].z();
      return {tEnd, maxOverlap, vOut / v};
    }
    previous = d;
  }
}

class ElasticImpact : public ::testing::TestWithParam<std::tuple<bool, double>> {};

// Reference: Johnson, Contact Mechanics (1985) Eqs. 11.23-11.24,
// t_c = 2.87 (m*^2/(R* E*^2 v))^(1/5), delta_max = (15 m* v^2/(16 E* sqrt(R*)))^(2/5).
// Tolerance 1 % (brief); 2.87 is the rounded exact 2.868, the integrator error at t_c/2000 is
// ~1e-6, so the remaining difference is the rounding of the constant (0.07 %).
TEST_P(ElasticImpact, MatchesHertzContactTimeAndOverlap) {
  const auto [plane, v] = GetParam();
  const ImpactResult r = impact(v, 1.0, plane);
  Material ballast;
  const double m = sphereMass(kRadius, ballast.density_kg_m3);
  const double mStar = plane ? m : 0.5 * m, rStar = plane ? kRadius : 0.5 * kRadius;
  const double eStar = effectiveYoungs(ballast);
  const double tRatio = r.contactTime / hertzContactTime(mStar, rStar, eStar, v);
  const double dRatio = r.maxOverlap / hertzMaxOverlap(mStar, rStar, eStar, v);
  std::printf("[figure] elastic %s v=%.1f t_c/theory=%.5f delta_max/theory=%.5f e=%.6f\n",
              plane ? "sphere-plane" : "sphere-sphere", v, tRatio, dRatio, r.restitution);
  EXPECT_NEAR(tRatio, 1.0, 0.01);
  EXPECT_NEAR(dRatio, 1.0, 0.01);
  EXPECT_NEAR(r.restitution, 1.0, 1e-4);  // elastic: energy conserved
}

INSTANTIATE_TEST_SUITE_P(Speeds, ElasticImpact,
                         ::testing::Combine(::testing::Bool(),
                                            ::testing::Values(0.1, 0.5, 1.0, 2.0, 5.0)));

class DampedImpact : public ::testing::TestWithParam<std::tuple<bool, double, double>> {};

// Reference: the input restitution (Table 3: 0.35 stone-stone, 0.55 stone-wall). Tolerance 2 %
// (brief). The mapping is speed independent by self-similarity; t_c/200 steps as in production
// runs would add < 0.5 % (see docs/dem.md).
TEST_P(DampedImpact, RecoversInputRestitution) {
  const auto [plane, v, e] = GetParam();
  const double measured = impact(v, e, plane, 200.0).restitution;
  std::printf("[figure] damped %s v=%.1f e_in=%.2f e_measured=%.4f\n",
              plane ? "sphere-plane" : "sphere-sphere", v, e, measured);
  EXPECT_NEAR(measured / e, 1.0, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Speeds, DampedImpact,
                         ::testing::Combine(::testing::Bool(),
                                            ::testing::Values(0.1, 0.5, 1.0, 2.0, 5.0),
                                            ::testing::Values(0.35, 0.55)));

}  // namespace
}  // namespace ballast::dem::test
