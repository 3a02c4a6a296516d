#pragma once
// A per-cell eddy viscosity as a turbulence policy of LocalRelaxation: nu_t is the field that an
// EddyViscosityField (lbm/turbulence/EddyViscosityField.h: the k-epsilon transport, or the WALE
// closure) computed after the last step, added to the (power-law) viscosity inside the same local
// relaxation. In return the kernel records each cell's interstitial velocity, and its shear rate
// and molecular viscosity where the field asks for them (k-epsilon does, WALE does not: null).
#include <cstddef>

namespace ballast::lbm {

struct ObservedEddyViscosity {
  static constexpr bool shearDependent = false;
  static constexpr bool observesFlow = true;
  const double* nuT = nullptr;        // per cell, lattice units
  double* velocity[3] = {nullptr, nullptr, nullptr};
  double* shearRate = nullptr;        // sqrt(2 S:S); null: not recorded
  double* nuMolecular = nullptr;      // apparent viscosity without nu_t; null together with shearRate

  double eddyViscosity(double /*g*/, std::size_t i) const { return nuT[i]; }
  double stressSlope(double /*g*/, std::size_t i) const { return nuT[i]; }
  static constexpr double c2() { return 0.0; }
  // u: the kernel's velocity, invEps: 1 / void fraction (interstitial = u invEps), tau: relaxation.
  void observe(std::size_t i, const double* u, double invEps, double g, double tau) const {
    for (int a = 0; a < 3; ++a) velocity[a][i] = u[a] * invEps;
    if (!shearRate) return;
    shearRate[i] = g;
    nuMolecular[i] = (tau - 0.5) / 3.0 - nuT[i];
  }
};

}  // namespace ballast::lbm
