// Taylor-Green vortex at Re = 1600 with Smagorinsky LES (see tgv1600.h for the set-up and the
// DNS reference). CI size: 32^3 through t* = 20 (U = 0.1, nu = 3.2e-4, tau0 = 0.50095: the
// molecular viscosity alone would be far under-resolved, so this is a stress test of the closure
// and the regularized collision). The 64^3 stability run is in test_tgv1600_validation.cpp
// (label validation), the 128^3 dissipation comparison in cases/validation/tgv1600.sh.
#include <gtest/gtest.h>

#include <cstdio>

#include "tgv1600.h"

using namespace ballast::lbm;

namespace {
// No forcing: the kinetic energy may only decay (up to acoustic exchange with the O(Ma^2)
// pressure field: 1e-4 of E_k(0) per sample allowed), checked after the start's acoustic
// transient, t* >= 2; and it must decay (DNS: E_k(20) ~ 0.02; a frozen field would fail).
void expectDecay(const tgv::Result& r) {
  for (std::size_t i = 1; i < r.ek.size(); ++i)
    if (r.t[i - 1] >= 2.0) {
      EXPECT_LT(r.ek[i], r.ek[i - 1] + 1.25e-5) << "t*=" << r.t[i];
    }
  EXPECT_LT(r.ek.back(), 0.05);
  EXPECT_GT(r.ek.back(), 0.0);
}
}  // namespace

TEST(TaylorGreen1600, Smagorinsky32StableThroughT20) {
  const auto r = tgv::run(tgv::lesModel(LesModel::Smagorinsky, 0.1), 32, 0.1, 1600.0, 20.0, 0.25);
  ASSERT_FALSE(r.instability.has_value()) << r.instability->quantity << " " << r.instability->value;
  std::printf("TGV1600 32^3 Cs=0.1 regularized: E_k(t*=0.25) = %.5f, E_k(20) = %.5f, dissipation peak %.5f at t* = %.2f\n",
              r.ek.front(), r.ek.back(), r.peak, r.tPeak);
  // Reference: E_k(0) = U^2/8 exactly; the DNS has lost < 0.3 % of it by t* = 0.25 (van Rees et al.
  // 2011). At 32^3 the equilibrium start (no f_neq) launches an acoustic transient that exchanges
  // ~2 % of E_k with the pressure field during t* < 2 (measured 0.1211 at t* = 0.25, 0.1227 at 0.5):
  // 5 % tolerance.
  EXPECT_NEAR(r.ek.front(), 0.125, 0.125 * 0.05);
  expectDecay(r);
}

// WALE (lbm/turbulence/WaleClosure.h): the same CI-size stress test, stable, and the energy decays.
TEST(TaylorGreen1600, Wale32StableThroughT20) {
  const auto r = tgv::run(tgv::lesModel(LesModel::Wale, kWaleConstant), 32, 0.1, 1600.0, 20.0, 0.25);
  ASSERT_FALSE(r.instability.has_value()) << r.instability->quantity << " " << r.instability->value;
  std::printf("TGV1600 32^3 WALE regularized: E_k(20) = %.5f, dissipation peak %.5f at t* = %.2f\n", r.ek.back(), r.peak,
              r.tPeak);
  expectDecay(r);
}
