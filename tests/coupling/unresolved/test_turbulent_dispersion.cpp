// Turbulent dispersion (coupling/unresolved/forces/TurbulentDispersion.h) against the closed forms
// of the Ornstein-Uhlenbeck process it integrates (exactly, step by step): the stationary variance
// sigma^2 = 2k/3 per component, and Taylor's (1921, Proc. London Math. Soc. 20) dispersion of the
// displacement it drives, <X^2> = 2 sigma^2 T (t - T (1 - exp(-t/T))). The tolerances are about four
// standard errors of the sample sizes used (stated per test).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupling/unresolved/forces/TurbulentDispersion.h"

using namespace ballast::coupling;

namespace {
constexpr double kK = 0.1, kEps = 1.0;  // m^2/s^2, m^2/s^3: the 20 mm water group's outer ring
}

// Crossing trajectories (Csanady 1963): at rest relative to the fluid a stone sees the eddies'
// Lagrangian time 0.15 k/eps; slipping at u_r it sees 1 / (1/T_L + u_r / L_e).
TEST(TurbulentDispersion, SeenIntegralTimeShortensWithSlip) {
  const double tl = 0.15 * kK / kEps, le = std::pow(0.09, 0.75) * std::pow(kK, 1.5) / kEps;
  EXPECT_NEAR(seenIntegralTime(kK, kEps, 0.0), tl, 1e-15);
  EXPECT_NEAR(seenIntegralTime(kK, kEps, 0.7), 1.0 / (1.0 / tl + 0.7 / le), 1e-15);
  EXPECT_LT(seenIntegralTime(kK, kEps, 0.7), 0.5 * tl);  // L_e = 5.2 mm: crossed in 7 ms
  EXPECT_EQ(nextSeenFluctuation(Eigen::Vector3d(1, 2, 3), 0.0, kEps, 0.1, 1e-3, Eigen::Vector3d(1, 1, 1)).norm(), 0.0);
}

// The deviates: mean 0 and variance 1 per component over 10^5 keys (standard errors 0.0032 and
// 0.0045: tolerances 0.015 and 0.02), uncorrelated between components (|r| < 0.015).
TEST(TurbulentDispersion, DeviatesAreStandardNormal) {
  const int n = 100000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  double xy = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = standardNormal3(7, i % 1000, i / 1000);
    sum += x, sq += x.cwiseProduct(x), xy += x[0] * x[2];
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(sum[a] / n, 0.0, 0.015) << a;
    EXPECT_NEAR(sq[a] / n, 1.0, 0.02) << a;
  }
  EXPECT_NEAR(xy / n, 0.0, 0.015);
  EXPECT_NE(standardNormal3(7, 1, 2)[0], standardNormal3(8, 1, 2)[0]);  // the seed matters
}

// One stone's u' over 2e5 steps of T/10: its variance per component is 2k/3. The series holds
// ~1e4 independent stretches (2T each), so the variance's standard error is ~1.4 % per
// component, ~0.8 % pooled: tolerance 3 %.
TEST(TurbulentDispersion, StationaryVarianceIsTwoThirdsK) {
  const double slip = 0.7, T = seenIntegralTime(kK, kEps, slip), dt = 0.1 * T;
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  double sq = 0.0;
  const int n = 200000, burn = 1000;
  for (int s = 0; s < n + burn; ++s) {
    u = nextSeenFluctuation(u, kK, kEps, slip, dt, standardNormal3(3, 42, s));
    if (s >= burn) sq += u.squaredNorm();
  }
  std::printf("variance of u' / (2k/3) = %.4f\n", sq / (3.0 * n) / (2.0 * kK / 3.0));
  EXPECT_NEAR(sq / (3.0 * n) / (2.0 * kK / 3.0), 1.0, 0.03);
}

// 4000 stones, each from u' = 0 drawn from the stationary state, for t = 20 T: the mean square
// displacement per component against Taylor's law. 12000 samples of X^2 (a chi-square of one
// degree each): standard error sqrt(2/12000) = 1.3 %; tolerance 5 %. The sum of u' dt over steps
// of T/10 differs from the continuous integral by O(dt/T)^2 (< 0.1 %).
TEST(TurbulentDispersion, DisplacementFollowsTaylor) {
  const double slip = 0.3, T = seenIntegralTime(kK, kEps, slip), dt = 0.1 * T, sigma2 = 2.0 * kK / 3.0;
  const int stones = 4000, steps = 200;
  double msd = 0.0;
  for (int id = 0; id < stones; ++id) {
    Eigen::Vector3d u = std::sqrt(sigma2) * standardNormal3(11, id, -1), x = Eigen::Vector3d::Zero();
    for (int s = 0; s < steps; ++s) {
      const Eigen::Vector3d next = nextSeenFluctuation(u, kK, kEps, slip, dt, standardNormal3(11, id, s));
      x += 0.5 * (u + next) * dt;  // trapezoid: the process's integral to O(dt^2)
      u = next;
    }
    msd += x.squaredNorm() / 3.0;
  }
  const double t = steps * dt, taylor = 2.0 * sigma2 * T * (t - T * (1.0 - std::exp(-t / T)));
  std::printf("mean square displacement / Taylor's = %.4f (t = %.0f T)\n", msd / stones / taylor, t / T);
  EXPECT_NEAR(msd / stones / taylor, 1.0, 0.05);
}
