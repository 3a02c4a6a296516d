#pragma once
// Constant kinematic viscosity, lattice units.

namespace ballast::lbm {

struct NewtonianViscosity {
  static constexpr bool shearDependent = false;
  double nu0 = 1.0 / 6.0;
  double nu(double /*gammaDot*/) const { return nu0; }
};

}  // namespace ballast::lbm
