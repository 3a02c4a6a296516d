#pragma once
// Power-law (Ostwald-de Waele) slurry, paper Eq. 12: tau = K gammaDot^n, so the apparent
// kinematic viscosity is nu = (K / rho) gammaDot^(n-1), here in lattice units (k = K/rho * dt^(2-n)/dx^2).
// For n < 1, nu grows without bound as gammaDot -> 0, so it is capped at nuMax (the zero-shear
// plateau every real slurry has; the cap is physics and is reported), and floored at nuMin
// (paper: 0.01 Pa s, reached above gammaDot = (0.01/K)^(1/(n-1)) ~ 950 1/s for the slurry).
#include <algorithm>
#include <array>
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
    binomial[0] = 1.0;
    for (int m = 1; m <= seriesOrder; ++m) binomial[std::size_t(m)] = binomial[std::size_t(m - 1)] * (n - m) / m;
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

  // The power-law branch near a shear rate g0, without pow: nu(g) = nu(g0) (1 + t)^(n-1),
  // t = g / g0 - 1, by its binomial series to order seriesOrder. For n in (0, 2] every binomial
  // coefficient C(n-1, m) is at most 1 in size, so for |t| <= seriesRange the truncation is below
  // seriesRange^9 / (1 - seriesRange) = 5.3e-16 relative, the rounding of pow itself.
  // The kernel's Newton steps use it (LocalRelaxation::attempt): one pow per cell instead of one per step.
  static constexpr int seriesOrder = 8;
  static constexpr double seriesRange = 0.02;
  std::array<double, seriesOrder + 1> binomial{};  // C(n-1, m), m = 0..seriesOrder
  struct Expansion {
    const PowerLawViscosity& law;
    double invG0, nu0;
    double t(double g) const { return g * invG0 - 1.0; }
    WithSlope onPowerLaw(double g) const {
      const double x = t(g);
      double sum = law.binomial[seriesOrder];
#pragma GCC unroll 8
      for (int m = seriesOrder - 1; m >= 0; --m) sum = sum * x + law.binomial[std::size_t(m)];
      const double raw = nu0 * sum;
      return {raw, law.n * raw};
    }
    bool accurate(double g) const { return std::abs(t(g)) <= seriesRange; }
  };
  Expansion near(double g0) const { return {*this, 1.0 / g0, onPowerLaw(g0).nu}; }
};

}  // namespace ballast::lbm
