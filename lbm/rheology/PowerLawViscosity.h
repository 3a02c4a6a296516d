#pragma once
// Power-law (Ostwald-de Waele) slurry, paper Eq. 12: tau = K gammaDot^n, so the apparent
// kinematic viscosity is nu = (K / rho) gammaDot^(n-1), here in lattice units (k = K/rho * dt^(2-n)/dx^2).
// For n < 1, nu grows without bound as gammaDot -> 0, so it is capped at nuMax (the zero-shear
// plateau every real slurry has; the cap is physics and is reported), and floored at nuMin
// (paper: 0.01 Pa s, reached above gammaDot = (0.01/K)^(1/(n-1)) ~ 950 1/s for the slurry).
#include <algorithm>
#include <cmath>

// glibc's vector maths library (libmvec) has pow for SSE to AVX-512; declaring that lets GCC
// vectorise the power law in the stream-collide loop (ballast_lbm links libmvec).
#if defined(__GLIBC__) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
extern "C" double pow(double, double) noexcept __attribute__((simd("notinbranch")));
#endif

namespace ballast::lbm {

struct PowerLawViscosity {
  static constexpr bool shearDependent = true;
  double k = 0.0;      // consistency / density, lattice units
  double n = 1.0;      // flow index
  double nuMin = 0.0;  // floor (lattice units)
  double nuMax = 0.0;  // cap (lattice units)
  // Outside [gLow, gHigh] nu is constant: nuBelow below, nuAbove above (for n < 1 the cap, then
  // the floor; for n > 1 the other way round; for n = 1 one constant).
  double gLow = 1.0, gHigh = 1.0, nuBelow = 0.0, nuAbove = 0.0;

  PowerLawViscosity() = default;
  PowerLawViscosity(double k_, double n_, double nuMin_, double nuMax_) : k(k_), n(n_), nuMin(nuMin_), nuMax(nuMax_) {
    if (n < 1.0) gLow = gammaCap(), gHigh = gammaFloor(), nuBelow = nuMax, nuAbove = nuMin;
    if (n > 1.0) gLow = gammaFloor(), gHigh = gammaCap(), nuBelow = nuMin, nuAbove = nuMax;
    if (n == 1.0) nuBelow = nuAbove = std::clamp(k, nuMin, nuMax);
  }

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
  // nu = k g^(n-1) and the slope of the stress d(g nu)/dg = n nu, on the power-law branch itself
  // (gLow <= g <= gHigh), so without the clamps' branches: one pow.
  struct WithSlope {
    double nu, slope;
  };
  WithSlope onPowerLaw(double g) const {
    const double raw = k * std::pow(g, n - 1.0);
    return {raw, n * raw};
  }
};

}  // namespace ballast::lbm
