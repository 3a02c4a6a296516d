#pragma once
// Power-law (Ostwald-de Waele) slurry, paper Eq. 12: tau = K gammaDot^n, so the apparent
// kinematic viscosity is nu = (K / rho) gammaDot^(n-1), here in lattice units (k = K/rho * dt^(2-n)/dx^2).
// For n < 1, nu grows without bound as gammaDot -> 0, so it is capped at nuMax (the zero-shear
// plateau every real slurry has; the cap is physics and is reported), and floored at nuMin
// (paper: 0.01 Pa s, reached above gammaDot = (0.01/K)^(1/(n-1)) ~ 950 1/s for the slurry).
#include <algorithm>
#include <cmath>

namespace ballast::lbm {

struct PowerLawViscosity {
  static constexpr bool shearDependent = true;
  double k = 0.0;      // consistency / density, lattice units
  double n = 1.0;      // flow index
  double nuMin = 0.0;  // floor (lattice units)
  double nuMax = 0.0;  // cap (lattice units)

  // Shear rates at which the cap and the floor take over.
  double gammaCap() const { return std::pow(nuMax / k, 1.0 / (n - 1.0)); }
  double gammaFloor() const { return std::pow(nuMin / k, 1.0 / (n - 1.0)); }

  double nu(double g) const {
    if (g <= 0.0) return n < 1.0 ? nuMax : nuMin;
    return std::clamp(k * std::pow(g, n - 1.0), nuMin, nuMax);
  }
  // The viscosity at which the stress g nu(g) equals sigma (stress / density, lattice units):
  // the inverse of the increasing stress law, piecewise closed form (cap, power law, floor).
  double nuAtStress(double sigma) const {
    if (!(sigma > 0.0)) return nu(0.0);
    const double gp = std::pow(sigma / k, 1.0 / n);  // the power-law branch's shear rate
    return std::clamp(k * std::pow(gp, n - 1.0), nuMin, nuMax);
  }
  // nu(g) and d(g * nu(g))/dg (nu in the clamped ranges, n k g^(n-1) in between), one pow.
  struct WithSlope {
    double nu, slope;
  };
  WithSlope withSlope(double g) const {
    if (g <= 0.0) return {nu(g), nu(g)};
    const double raw = k * std::pow(g, n - 1.0);
    if (raw >= nuMax) return {nuMax, nuMax};
    if (raw <= nuMin) return {nuMin, nuMin};
    return {raw, n * raw};
  }
};

}  // namespace ballast::lbm
