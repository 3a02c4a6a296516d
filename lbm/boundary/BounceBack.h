#pragma once
// The value a no-slip link bounces back, for fixed walls (lbm/boundary/NoSlipWall.h) and for the
// resolved route's moving spheres (coupling/resolved/momentum_exchange/), one formula for both.
//   staircase (halfway, Ladd 1994):        f_opp(x) = f*_q(x) - m
//   Bouzidi, Firdaouss & Lallemand (2001), Eqs. 5-6, delta the wall's fraction of the link:
//     delta <  1/2: f_opp(x) = 2 delta f*_q(x) + (1 - 2 delta) f*_q(x - c_q) - m
//     delta >= 1/2: f_opp(x) = (f*_q(x) + (2 delta - 1) f*_opp(x) - m) / (2 delta)
// where * marks post-collision values and m = 6 w_q rho_0 c_q.u_w is the moving-wall term (Ladd
// 1994), rho_0 = 1. Without a flowing cell behind x (delta < 1/2 near a corner) the staircase
// value is used.

namespace ballast::lbm {

// 6 w_q rho_0 c_q.u_w, rho_0 = 1.
inline double movingWallTerm(double wq, const int c[3], const double uw[3]) {
  return 6.0 * wq * (c[0] * uw[0] + c[1] * uw[1] + c[2] * uw[2]);
}

// fq = f*_q(x), fOpp = f*_opp(x), fBehind = f*_q(x - c_q) (read only when behindFlows).
inline double bouncedPopulation(bool interpolated, double delta, double fq, double fOpp, double fBehind,
                                bool behindFlows, double moving) {
  if (!interpolated) return fq - moving;
  if (delta >= 0.5) return (fq + (2.0 * delta - 1.0) * fOpp - moving) / (2.0 * delta);
  if (behindFlows) return 2.0 * delta * fq + (1.0 - 2.0 * delta) * fBehind - moving;
  return fq - moving;
}

}  // namespace ballast::lbm
