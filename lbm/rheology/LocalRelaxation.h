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
// Where the root lies on the capped or floored branch of the power law (a slow pipe's core sits at
// the cap), nu is a constant there and h(g) = 0 is that same quadratic: closed form, no pow.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "lbm/rheology/NewtonianViscosity.h"
#include "lbm/rheology/PowerLawViscosity.h"
#include "lbm/turbulence/ObservedEddyViscosity.h"
#include "lbm/turbulence/Smagorinsky.h"

namespace ballast::lbm {

struct Relaxed {
  double tau;       // local relaxation time
  double gammaDot;  // local shear rate (lattice units)
};

// VectorIterations: the Newton steps the kernel's vectorised loop takes (attempt()); from the last
// step's shear rate Newton needs 2-4.
template <class Viscosity, class Turbulence, int VectorIterations = 4>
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
      return onConstantBranch(viscosity.nu0, P, i);  // Newtonian + Smagorinsky: Hou et al. (1996)
    } else {
      const Branch b = branch(P, i);
      if (b.constant) return onConstantBranch(b.nu, b.P, i);
      auto [g, lo, hi] = start(b.P, guess);
      for (int it = 0; it < maxIterations && !newtonStep(b.P, g, lo, hi, i, viscosity);) ++it;
      return {b.P / g, g};  // h(g) = g tau - P = 0
    }
  }

  // The same as solve() without branches, for the kernel's vectorised loop: on the power-law
  // branch at most VectorIterations Newton steps from the guess (each state frozen once it has
  // converged), with the power law expanded about the start (one pow per cell; the expansion is
  // as exact as pow within 2 % of the start, PowerLawViscosity::near). `settled` is false where
  // the steps did not converge or left that range: the kernel then calls solve() for that cell.
  struct Attempt {
    Relaxed r;
    bool settled;
  };
  Attempt attempt(double P, double guess, std::size_t i) const {
    if constexpr (!Viscosity::shearDependent) {
      return {solve(P, guess, i), true};
    } else {
      const Branch b = branch(P, i);
      auto [g, lo, hi] = start(b.P, guess);
      const auto law = viscosity.near(g);
      bool done = false;
#pragma GCC unroll 8
      for (int it = 0; it < VectorIterations; ++it) {
        double gn = g, lon = lo, hin = hi;
        const bool converged = newtonStep(b.P, gn, lon, hin, i, law);
        g = done ? g : gn, lo = done ? lo : lon, hi = done ? hi : hin;
        done = done || converged;
      }
      const Relaxed c = onConstantBranch(b.nu, b.P, i);
      const double gammaDot = b.constant ? c.gammaDot : g, tau = b.constant ? c.tau : b.P / g;
      return {{tau, gammaDot}, b.constant || (done && law.accurate(g))};
    }
  }

  // Where the root of h lies. h is increasing, so it is on the constant branch below gLow when
  // h(gLow) >= 0, on the one above gHigh when h(gHigh) <= 0, else on the power law between them.
  struct Branch {
    double P;       // the stress measure, 0 for none (or a NaN one): zero shear
    bool constant;  // on a constant branch, of viscosity nu
    double nu;
  };
  Branch branch(double P, std::size_t i) const {
    P = P > 0.0 ? P : 0.0;
    const auto& v = viscosity;
    const bool below = v.gLow * (0.5 + 3.0 * (v.nuBelow + turbulence.eddyViscosity(v.gLow, i))) >= P;
    const bool above = v.gHigh * (0.5 + 3.0 * (v.nuAbove + turbulence.eddyViscosity(v.gHigh, i))) <= P;
    return {P, below || above, below ? v.nuBelow : v.nuAbove};
  }

  // The root of g (1/2 + 3 nu + 3 nu_t(g)) = P for a constant nu, with nu_t = c2 g + nu_t(0):
  // a g^2 + b g = P, g = 2 P / (b + sqrt(b^2 + 4 a P)) (the form without cancellation).
  Relaxed onConstantBranch(double nu, double P, std::size_t i) const {
    const double a = 3.0 * turbulence.c2(), b = 0.5 + 3.0 * (nu + turbulence.eddyViscosity(0.0, i));
    const double g = 2.0 * P / (b + std::sqrt(b * b + 4.0 * a * P));
    return {b + a * g, g};
  }

  // Newton on the power-law branch: the bracket [gLow, min(gHigh, 2P)] (tau >= 1/2 bounds g by
  // 2P), and the start, the last step's shear rate when it lies inside, else the middle.
  struct Start {
    double g, lo, hi;
  };
  Start start(double P, double guess) const {
    const double lo = viscosity.gLow, hi = std::min(viscosity.gHigh, 2.0 * P);
    return {(guess > lo && guess < hi) ? guess : 0.5 * (lo + hi), lo, hi};
  }

  // One safeguarded Newton step for h(g) = g (1/2 + 3 nu(g) + 3 nu_t(g)) - P on the power-law
  // branch: narrows the bracket [lo, hi] around the root, moves g, says whether it converged.
  // Written without branches so that the kernel's loop vectorises it. Law: the power-law branch
  // (PowerLawViscosity, one pow) or its expansion about a nearby shear rate (no pow).
  template <class Law>
  bool newtonStep(double P, double& g, double& lo, double& hi, std::size_t i, const Law& law) const {
    const auto v = law.onPowerLaw(g);
    const double h = g * (0.5 + 3.0 * (v.nu + turbulence.eddyViscosity(g, i))) - P;
    lo = h < 0.0 ? g : lo;
    hi = h > 0.0 ? g : hi;
    const double slope = 0.5 + 3.0 * (v.slope + turbulence.stressSlope(g, i));
    double next = g - h / slope;
    // Newton left the bracket: bisect. The bracket is closed: a Newton step that lands on the
    // root (h = 0 gives next = g), or rounds back onto g (= lo or hi), must count as converged,
    // not be bisected away.
    next = (next >= lo && next <= hi) ? next : 0.5 * (lo + hi);
    const bool converged = std::abs(next - g) <= tolerance * next;
    g = next;
    return converged;
  }

  static constexpr int maxIterations = 60;
  static constexpr double tolerance = 1e-12;
};

}  // namespace ballast::lbm
