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
