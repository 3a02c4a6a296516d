#pragma once
// Self-induced velocity of a stone larger than the cells (Balachandar, Liu & Lakhote 2019, J.
// Comput. Phys. 376; Evrard, Denner & van Wachem 2020, J. Comput. Phys. X 8). The stone's reaction
// -F is spread over its kernel (a ball of radius l) and the fluid it sets moving is sampled with
// the same weights, so the sampled velocity is u_s = u_undisturbed - K F and Eqs. 6-8, which
// want the undisturbed velocity, would see too small a slip.
//
// Stokes limit (exact for the continuous top-hat kernel): the ball-averaged velocity of a force
// spread uniformly over the ball is <u> = F <1/r> / (6 pi mu) with <1/r> = 6/(5 l) the mean
// inverse distance of two points in the ball, so K = 1 / (5 pi mu l).
// Advective limit (Re_l >> 1): the deposited momentum leaves with the relative stream, F =
// rho |u_r| u_self pi l^2 at the rear, half of it on average over the ball: K = 1/(2 pi rho |u_r| l^2).
// The model joins both as 1/K = 5 pi mu l + 2 pi rho |u_r| l^2 (a Pade blend; its accuracy is
// measured by the settling tests at Re 1-400 in tests/coupling/unresolved/).
//
// Given the sampled relative velocity w = u_s - u_b, the undisturbed one r solves
// r = w + K(|r|) F(r); r is parallel to w and |r| (1 - K beta(|r|)) = |w| is solved by the
// Illinois variant of regula falsi (Dowell & Jarratt 1971, BIT 11): bracketing like bisection,
// superlinear, to 1e-14 relative in about 8 evaluations of the drag law instead of bisection's 60.
#include <Eigen/Core>
#include <cmath>
#include <functional>

#include "coupling/unresolved/forces/LocalFluid.h"

namespace ballast::coupling {

inline double selfInducedMobility(double mu, double rho, double l, double relativeSpeed) {
  return 1.0 / (5.0 * M_PI * mu * l + 2.0 * M_PI * rho * relativeSpeed * l * l);
}

// The undisturbed relative velocity for a drag F = beta(r) r, beta given as a function of the
// relative velocity the drag law sees; l the kernel radius.
template <class Beta>
Eigen::Vector3d undisturbedRelativeVelocity(const Eigen::Vector3d& sampled, const LocalFluid& f, double l,
                                            const Beta& beta) {
  const double w = sampled.norm();
  if (!(w > 0.0)) return sampled;
  const Eigen::Vector3d e = sampled / w;
  // h(r) = r (1 - K(r) beta(r)) - w, increasing where K beta < 1 (always: K beta <= 6 R /(5 l)
  // in the Stokes limit, and the kernel is at least 1.5 R where this is used).
  auto h = [&](double r) { return r * (1.0 - selfInducedMobility(f.viscosity_Pa_s, f.density_kg_m3, l, r) * beta(r * e)) - w; };
  double lo = w, hi = 2.0 * w, hLo = h(lo), hHi = h(hi);
  for (int k = 0; k < 60 && hHi < 0.0; ++k) lo = hi, hLo = hHi, hi *= 2.0, hHi = h(hi);
  int replaced = 0;  // the end the last step moved: -1 low, +1 high
  for (int it = 0; it < 100 && hi - lo > 1e-14 * hi; ++it) {
    double r = (lo * hHi - hi * hLo) / (hHi - hLo);
    if (!(r > lo && r < hi)) r = 0.5 * (lo + hi);
    const double hr = h(r);
    if (hr == 0.0) return r * e;
    if (hr < 0.0) {
      lo = r, hLo = hr;
      if (replaced == -1) hHi *= 0.5;  // the high end stayed twice: halve its value (Illinois)
      replaced = -1;
    } else {
      hi = r, hHi = hr;
      if (replaced == 1) hLo *= 0.5;
      replaced = 1;
    }
  }
  return 0.5 * (lo + hi) * e;
}

}  // namespace ballast::coupling
