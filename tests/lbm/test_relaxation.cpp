// Local relaxation: the solved shear rate must satisfy the implicit relation exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "lbm/rheology/LocalRelaxation.h"

using namespace ballast::lbm;

// Reference: the defining relation gammaDot * tau(gammaDot) = P (Krueger Eq. 8.15 with
// tau = 1/2 + 3 nu); the tolerance is the solver's own relative tolerance (1e-12) times a margin.
TEST(LocalRelaxation, PowerLawSatisfiesImplicitRelation) {
  LocalRelaxation<PowerLawViscosity, Smagorinsky> r{{0.05, 0.22, 1e-4, 2.0}, {0.17}};
  for (double P : {1e-9, 1e-6, 1e-4, 1e-3, 1e-2, 0.1}) {
    const Relaxed s = r.solve(P, 0.0);
    EXPECT_NEAR(s.gammaDot * s.tau, P, 1e-10 * P) << "P=" << P;
    EXPECT_GE(s.tau, 0.5 + 3e-4 - 1e-15);
  }
}

// Reference: Hou et al. (1996) closed form for Newtonian + Smagorinsky.
TEST(LocalRelaxation, SmagorinskyClosedForm) {
  LocalRelaxation<NewtonianViscosity, Smagorinsky> r{{0.01}, {0.17}};
  const double P = 0.02;
  const Relaxed s = r.solve(P, 0.0);
  const double nu = 0.01 + 0.17 * 0.17 * s.gammaDot;
  EXPECT_NEAR(s.tau, 0.5 + 3.0 * nu, 1e-14);
  EXPECT_NEAR(s.gammaDot * s.tau, P, 1e-14);
}

// nuAtStress inverts the stress law sigma(g) = g nu(g) of the clamped power law on all three
// branches (cap, power law, floor): nu(g) at the g with g nu(g) = sigma, to round-off.
TEST(PowerLawViscosity, ViscosityAtStressInvertsTheStressLaw) {
  const PowerLawViscosity v{2e-3, 0.22, 1e-4, 0.3};
  for (double g : {1e-9, 1e-6, 1e-3, 1e-1, 10.0, 1e3}) {
    const double sigma = g * v.nu(g);
    EXPECT_NEAR(v.nuAtStress(sigma), v.nu(g), 1e-12 * v.nu(g)) << "g = " << g;
  }
  EXPECT_EQ(v.nuAtStress(0.0), v.nuMax);
}

// Reference: the clamped power law itself. On every branch (cap, power law, floor, for a
// shear-thinning, a shear-thickening and a Newtonian flow index) the solved pair must satisfy
// both the implicit relation g tau = P and tau = 1/2 + 3 (nu(g) + Cs^2 g), to the solver's
// tolerance (1e-12 relative, times a margin). The branch test must put the cell where the root
// is, and the kernel's fixed-step attempt, started from a guess 1e-3 off (a step's change), must
// settle on the same root: its Newton steps use the power law's series about the guess
// (PowerLawViscosity::near, exact to ~5e-16), so it matches solve() to the solver's tolerance
// and satisfies the law evaluated with pow. From a guess 10 % off the root lies outside the
// series' 2 % range, and the attempt must defer the cell instead of settling it there.
TEST(LocalRelaxation, EveryBranchMatchesTheViscosityLaw) {
  for (double n : {0.22, 1.5, 1.0}) {
    LocalRelaxation<PowerLawViscosity, Smagorinsky> r{{0.05, n, 1e-3, 0.5}, {0.17}};
    const PowerLawViscosity& v = r.viscosity;
    int below = 0, between = 0, above = 0;
    for (double P = 1e-8; P < 1e5; P *= 1.7) {
      const Relaxed s = r.solve(P, 0.0);
      const double tauLaw = 0.5 + 3.0 * (v.nu(s.gammaDot) + 0.17 * 0.17 * s.gammaDot);
      EXPECT_NEAR(s.gammaDot * s.tau, P, 1e-11 * P) << "n=" << n << " P=" << P;
      EXPECT_NEAR(s.tau, tauLaw, 1e-11 * tauLaw) << "n=" << n << " P=" << P;
      const bool onPowerLaw = s.gammaDot > v.gLow * (1 + 1e-9) && s.gammaDot < v.gHigh * (1 - 1e-9);
      EXPECT_EQ(r.branch(P, 0).constant, !onPowerLaw) << "n=" << n << " P=" << P;
      const double guess = s.gammaDot * (1.0 + 1e-3);
      const auto a = r.attempt(P, guess, 0);
      EXPECT_TRUE(a.settled) << "n=" << n << " P=" << P;
      EXPECT_NEAR(a.r.gammaDot, r.solve(P, guess).gammaDot, 2e-12 * s.gammaDot) << "n=" << n << " P=" << P;
      const double tauAttempt = 0.5 + 3.0 * (v.nu(a.r.gammaDot) + 0.17 * 0.17 * a.r.gammaDot);
      EXPECT_NEAR(a.r.gammaDot * a.r.tau, P, 1e-11 * P) << "n=" << n << " P=" << P;
      EXPECT_NEAR(a.r.tau, tauAttempt, 1e-11 * tauAttempt) << "n=" << n << " P=" << P;
      if (onPowerLaw && s.gammaDot * 1.1 < v.gHigh) {
        EXPECT_FALSE(r.attempt(P, s.gammaDot * 1.1, 0).settled) << "n=" << n << " P=" << P;
      }
      below += s.gammaDot < v.gLow, above += s.gammaDot > v.gHigh, between += onPowerLaw;
    }
    EXPECT_GT(below, 3) << n;
    EXPECT_GT(above, 3) << n;
    if (n != 1.0) {
      EXPECT_GT(between, 3) << n;
    }
  }
}

// Reference: pow itself. The binomial series of (1 + t)^(n-1) to order 8, scaled by nu(g0),
// against k g^(n-1) by pow, over the series' whole range |t| <= 2 % and the case files' flow
// indices [0.05, 2]: the truncation bound is 0.02^9 / 0.98 = 5.3e-16 relative (every
// coefficient C(n-1, m) is at most 1 in size), so 4e-15 leaves room for the rounding of pow, of
// the 9 multiply-adds and of nu(g0). The slope is n nu, as on the law itself. accurate() holds
// inside the range and not 1 % outside it.
TEST(PowerLawViscosity, SeriesAboutAShearRateMatchesPow) {
  for (double n : {0.05, 0.22, 0.5, 0.9, 1.5, 2.0}) {
    const PowerLawViscosity v{2.1e-5, n, 1e-12, 1e12};
    for (double g0 : {1e-6, 3e-3, 0.4}) {
      const auto e = v.near(g0);
      for (double t = -0.02; t <= 0.02 + 1e-12; t += 0.0025) {
        const double g = g0 * (1.0 + t);
        const double exact = v.onPowerLaw(g).nu;
        EXPECT_NEAR(e.onPowerLaw(g).nu, exact, 4e-15 * exact) << "n=" << n << " g0=" << g0 << " t=" << t;
        EXPECT_NEAR(e.onPowerLaw(g).slope, n * exact, 4e-15 * n * exact);
      }
      EXPECT_FALSE(e.accurate(g0 * 1.03));
      EXPECT_FALSE(e.accurate(g0 * 0.97));
      EXPECT_TRUE(e.accurate(g0 * 1.019));
    }
  }
}
