#pragma once
// Large-eddy closure. nu_t = (Cs Delta)^2 |S|, |S| = sqrt(2 S:S) (Smagorinsky 1963), Delta = dx = 1.
//
// Turbulence policies of LocalRelaxation (lbm/rheology/LocalRelaxation.h) share one shape:
//   shearDependent   nu_t depends on the local shear rate (solved with it)
//   observesFlow     the kernel hands it each cell's velocity and shear rate (observe(); RANS only)
//   eddyViscosity(g, i), stressSlope(g, i) = d(g nu_t)/dg at shear rate g in cell i;
//   c2()             the part of nu_t proportional to g: nu_t(g, i) = c2 g + eddyViscosity(0, i).
#include <cstddef>

namespace ballast::lbm {

struct NoTurbulence {
  static constexpr bool shearDependent = false;
  static constexpr bool observesFlow = false;
  double eddyViscosity(double /*g*/, std::size_t /*i*/) const { return 0.0; }
  double stressSlope(double /*g*/, std::size_t /*i*/) const { return 0.0; }
  static constexpr double c2() { return 0.0; }
};

struct Smagorinsky {
  static constexpr bool shearDependent = true;
  static constexpr bool observesFlow = false;
  double cs = 0.17;  // Smagorinsky constant
  double eddyViscosity(double g, std::size_t /*i*/) const { return cs * cs * g; }
  double stressSlope(double g, std::size_t /*i*/) const { return 2.0 * cs * cs * g; }
  double c2() const { return cs * cs; }
};

}  // namespace ballast::lbm
