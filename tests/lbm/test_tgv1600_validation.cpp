// Taylor-Green vortex at Re = 1600, Smagorinsky LES on 64^3 through t* = 20 (label validation:
// ~0.55e9 cell updates, about 2-4 min on one core). Set-up and DNS reference in tgv1600.h.
// Tolerance: the issue asks for the dissipation peak within 15 % of the DNS value 0.0127 at 128^3;
// 64^3 measured 0.01198 at t* = 8.3 (-5.7 %, cases/validation/tgv1600.sh), so the same 15 % band
// is asserted here, and the peak time within 1.5 of the DNS t* ~ 9 (sampling every 0.1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tgv1600.h"

using namespace ballast::lbm;

TEST(TaylorGreen1600Validation, Smagorinsky64StableAndDissipationPeak) {
  const auto r = tgv::run(tgv::lesModel(LesModel::Smagorinsky, 0.1), 64, 0.1, 1600.0, 20.0, 0.1);
  ASSERT_FALSE(r.instability.has_value()) << r.instability->quantity << " " << r.instability->value;
  std::printf("TGV1600 64^3 Cs=0.1 regularized: dissipation peak %.5f at t* = %.2f (DNS 0.0127 at ~9), E_k(20) = %.5f\n",
              r.peak, r.tPeak, r.ek.back());
  EXPECT_NEAR(r.peak, 0.0127, 0.15 * 0.0127);
  EXPECT_NEAR(r.tPeak, 9.0, 1.5);
}

// The same vortex with the WALE closure (lbm/turbulence/WaleClosure.h) at Fluent's Cw = 0.325:
// the DNS peak within the same 15 % band. The transition of the TGV is the test of a closure that
// must switch itself on where the flow turns turbulent (its initial field is two-dimensional
// vortices, where WALE's S^d is not zero).
TEST(TaylorGreen1600Validation, Wale64StableAndDissipationPeak) {
  const auto r = tgv::run(tgv::lesModel(LesModel::Wale, kWaleConstant), 64, 0.1, 1600.0, 20.0, 0.1);
  ASSERT_FALSE(r.instability.has_value()) << r.instability->quantity << " " << r.instability->value;
  std::printf("TGV1600 64^3 WALE Cw=%.3g regularized: dissipation peak %.5f at t* = %.2f (DNS 0.0127 at ~9), E_k(20) = %.5f\n",
              kWaleConstant, r.peak, r.tPeak, r.ek.back());
  EXPECT_NEAR(r.peak, 0.0127, 0.15 * 0.0127);
  EXPECT_NEAR(r.tPeak, 9.0, 1.5);
}
