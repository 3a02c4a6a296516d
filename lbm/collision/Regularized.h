#pragma once
// Regularized BGK (Latt & Chopard 2006): before relaxing, the non-equilibrium part is projected on
// its second-order Hermite moment, f_neq -> w_q/(2 cs2^2) Q_q:Pi with Q_q = c_q c_q - cs2 I. The
// ghost modes that make plain BGK blow up at tau -> 1/2 are removed, which is what keeps coarse
// turbulent pipe cells (tau ~ 0.5002-0.51) stable.
#include "lbm/collision/Stress.h"

namespace ballast::lbm {

template <class L>
struct Regularized {
  static constexpr const char* name = "regularized";
  static constexpr bool needsStress = true;

  // S: the Guo source per direction, or null without a body force.
  void collide(double f[], const double feq[], const double S[], double tau, const Sym3& Pi) const {
    // With Guo forcing f - feq = f1 - S/2, so BGK reads feq + (1 - 1/tau) f1 + S/2; Pi here is the
    // stress of f1 (forcing-corrected by the kernel), and only f1 is regularized.
    const double keepNeq = 1.0 - 1.0 / tau, keepS = 0.5;
    const double trace = Pi.xx + Pi.yy + Pi.zz;
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) {
      // Q_q:Pi = c.Pi.c - cs2 tr(Pi), the off-diagonal terms only where c_q has both components
      Sum cPic;
      const int cx = L::c[q][0], cy = L::c[q][1], cz = L::c[q][2];
      if (cx != 0) cPic.add(Pi.xx);
      if (cy != 0) cPic.add(Pi.yy);
      if (cz != 0) cPic.add(Pi.zz);
      if (cx * cy != 0) cPic.add(2.0 * cx * cy * Pi.xy);
      if (cx * cz != 0) cPic.add(2.0 * cx * cz * Pi.xz);
      if (cy * cz != 0) cPic.add(2.0 * cy * cz * Pi.yz);
      const double QPi = cPic.value() - cs2 * trace;
      f[q] = feq[q] + keepNeq * 4.5 * L::w[q] * QPi;
      if (S) f[q] += keepS * S[q];
    }
  }
};

}  // namespace ballast::lbm
