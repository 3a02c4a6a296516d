#pragma once
// Second-order tensors in the order xx, yy, zz, xy, xz, yz, and the non-equilibrium stress
// Pi = sum_q c_q c_q (f_q - f_eq_q), and its Guo-forcing correction (Krueger et al. 2017, Sec. 6.5).
#include <cmath>

#include "lbm/lattice/Lattice.h"

namespace ballast::lbm {

struct Sym3 {
  double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
  double contract() const { return xx * xx + yy * yy + zz * zz + 2.0 * (xy * xy + xz * xz + yz * yz); }
};

template <class L>
inline Sym3 nonEquilibriumStress(const double f[], const double feq[]) {
  // Opposite directions have the same c c: each pair adds its summed non-equilibrium once, and
  // only to the components where c_q c_q is not zero (the rest population adds nothing).
  Sum xx, yy, zz, xy, xz, yz;
#pragma GCC unroll 32
  for (int q = 0; q < L::Q; ++q) {
    const int o = L::opp[q];
    if (o <= q) continue;
    const double d = (f[q] - feq[q]) + (f[o] - feq[o]);
    const int cx = L::c[q][0], cy = L::c[q][1], cz = L::c[q][2];
    if (cx != 0) xx.add(d);
    if (cy != 0) yy.add(d);
    if (cz != 0) zz.add(d);
    if (cx * cy != 0) xy.add(cx * cy == 1 ? d : -d);
    if (cx * cz != 0) xz.add(cx * cz == 1 ? d : -d);
    if (cy * cz != 0) yz.add(cy * cz == 1 ? d : -d);
  }
  return {xx.value(), yy.value(), zz.value(), xy.value(), xz.value(), yz.value()};
}

// Adds (F u + u F)/2 (over eps in the volume-averaged fluid): with Guo forcing this is the part
// of the first-order stress that f - f_eq misses.
inline Sym3 withForcingCorrection(Sym3 P, const double u[3], const double F[3], double invEps = 1.0) {
  const double h = 0.5 * invEps;
  P.xx += 2.0 * h * F[0] * u[0]; P.yy += 2.0 * h * F[1] * u[1]; P.zz += 2.0 * h * F[2] * u[2];
  P.xy += h * (F[0] * u[1] + F[1] * u[0]);
  P.xz += h * (F[0] * u[2] + F[2] * u[0]);
  P.yz += h * (F[1] * u[2] + F[2] * u[1]);
  return P;
}

// P = sqrt(2 Pi:Pi) / (2 rho cs2); the shear rate is then gammaDot = P / tau.
inline double shearMeasure(const Sym3& Pi, double rho) { return std::sqrt(2.0 * Pi.contract()) * 1.5 / rho; }

}  // namespace ballast::lbm
