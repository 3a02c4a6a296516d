#pragma once
// Large-eddy closure. nu_t = (Cs Delta)^2 |S|, |S| = sqrt(2 S:S) (Smagorinsky 1963), Delta = dx = 1.

namespace ballast::lbm {

struct NoTurbulence {
  static constexpr bool enabled = false;
  double eddyViscosity(double /*gammaDot*/) const { return 0.0; }
};

struct Smagorinsky {
  static constexpr bool enabled = true;
  double cs = 0.17;  // Smagorinsky constant
  double eddyViscosity(double gammaDot) const { return cs * cs * gammaDot; }
  double c2() const { return cs * cs; }
};

}  // namespace ballast::lbm
