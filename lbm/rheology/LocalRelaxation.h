#pragma once
// Local relaxation time from the local stress, composed from a viscosity model and a turbulence
// closure (the OpenLB pattern: rheology -> effective viscosity -> collision operator).
//
// In lattice units the BGK non-equilibrium stress gives the strain rate through the relaxation
// time itself: gammaDot = P / tau with P = sqrt(2 Pi:Pi) / (2 rho cs2), Pi = sum c c f_neq
// (Krueger et al. 2017, Eq. 8.15). With tau = 1/2 + (nu(gammaDot) + nu_t(gammaDot)) / cs2 the
// consistent shear rate solves
//     h(g) = g (1/2 + 3 nu(g) + 3 Cs^2 g) - P = 0,
// which is strictly increasing in g (g nu(g) is the stress and grows with g), so it has one root
// in (0, 2P]. Newtonian + Smagorinsky is the quadratic of Hou et al. (1996), solved in closed
// form; a power law is solved by safeguarded Newton started from the previous step's shear rate.
// A RANS eddy viscosity (k-epsilon) is a given per-cell nu_t: it shifts h(g) by 3 nu_t g.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "lbm/rheology/NewtonianViscosity.h"
#include "lbm/rheology/PowerLawViscosity.h"
#include "lbm/turbulence/RansEddyViscosity.h"
#include "lbm/turbulence/Smagorinsky.h"

namespace ballast::lbm {

struct Relaxed {
  double tau;       // local relaxation time
  double gammaDot;  // local shear rate (lattice units)
};

template <class Viscosity, class Turbulence>
struct LocalRelaxation {
  using TurbulenceModel = Turbulence;
  Viscosity viscosity;
  Turbulence turbulence;

  // tau depends on the local stress (or, with RANS, on the cell): the kernel computes P.
  static constexpr bool shearDependent =
      Viscosity::shearDependent || Turbulence::shearDependent || Turbulence::observesFlow;
  // True when a per-cell shear-rate state is carried between steps (Newton initial guess).
  static constexpr bool needsState = Viscosity::shearDependent;

  double tauAt(double g, std::size_t i) const {
    return 0.5 + 3.0 * (viscosity.nu(g) + turbulence.eddyViscosity(g, i));
  }

  // P: the stress measure of the cell, guess: its last shear rate, i: the cell (per-cell nu_t).
  Relaxed solve(double P, double guess, std::size_t i = 0) const {
    if constexpr (!shearDependent) {
      return {0.5 + 3.0 * viscosity.nu0, 0.0};
    } else if constexpr (!Viscosity::shearDependent && !Turbulence::shearDependent) {
      const double tau = tauAt(0.0, i);  // Newtonian + a given nu_t: tau known, g = P / tau
      return {tau, P / tau};
    } else if constexpr (!Viscosity::shearDependent) {
      // tau^2 - tau0 tau - 3 Cs^2 P = 0  (Hou et al. 1996)
      const double tau0 = 0.5 + 3.0 * viscosity.nu0;
      const double tau = 0.5 * (tau0 + std::sqrt(tau0 * tau0 + 12.0 * turbulence.c2() * P));
      return {tau, P / tau};
    } else {
      if (!(P > 0.0)) return {tauAt(0.0, i), 0.0};
      const double g = shearRate(P, guess, i);
      return {tauAt(g, i), g};
    }
  }

  // Root of h(g) = g (1/2 + 3 nu(g) + 3 nu_t(g)) - P, bracketed in [lo, hi] = [0, 2P].
  double shearRate(double P, double guess, std::size_t i) const {
    double lo = 0.0, hi = 2.0 * P;
    double g = (guess > lo && guess < hi) ? guess : 0.5 * hi;
    for (int it = 0; it < maxIterations; ++it) {
      const auto v = viscosity.withSlope(g);  // one pow per iteration
      const double nuT = turbulence.eddyViscosity(g, i);
      const double h = g * (0.5 + 3.0 * (v.nu + nuT)) - P;
      if (h == 0.0) return g;
      if (h > 0.0) hi = g; else lo = g;
      const double slope = 0.5 + 3.0 * (v.slope + turbulence.stressSlope(g, i));
      double next = g - h / slope;
      // Newton left the bracket: bisect. The bracket is closed: a Newton step that lands on the
      // root, or rounds back onto g (= lo or hi), must count as converged, not be bisected away.
      if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - g) <= tolerance * next) return next;
      g = next;
    }
    return g;
  }

  static constexpr int maxIterations = 60;
  static constexpr double tolerance = 1e-12;
};

}  // namespace ballast::lbm
