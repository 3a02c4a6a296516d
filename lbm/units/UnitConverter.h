#pragma once
// Physical (SI) <-> lattice units. A scene gives dx [m], dt [s] and a reference density rho [kg/m^3];
// every other conversion follows from dimensional analysis (Krueger et al. 2017, Ch. 7).
#include <cmath>

namespace ballast::lbm {

struct UnitConverter {
  double dx = 1.0;    // m
  double dt = 1.0;    // s
  double rho = 1.0;   // kg/m^3, lattice density 1

  double velocity(double u_m_s) const { return u_m_s * dt / dx; }
  double velocityToSI(double u) const { return u * dx / dt; }
  double viscosity(double nu_m2_s) const { return nu_m2_s * dt / (dx * dx); }
  double viscosityToSI(double nu) const { return nu * dx * dx / dt; }
  double shearRate(double g_1_s) const { return g_1_s * dt; }
  double shearRateToSI(double g) const { return g / dt; }
  double time(double t_s) const { return t_s / dt; }
  double length(double l_m) const { return l_m / dx; }
  // Force density [N/m^3] -> lattice: f dt^2 / (rho dx)
  double forceDensity(double f_N_m3) const { return f_N_m3 * dt * dt / (rho * dx); }
  double forceToSI(double F) const { return F * rho * dx * dx * dx * dx / (dt * dt); }
  // Pressure relative to the reference: p = cs2 (rho_lat - 1) rho (dx/dt)^2
  double pressureToSI(double rhoLattice) const { return (rhoLattice - 1.0) / 3.0 * rho * dx * dx / (dt * dt); }
  // Power-law consistency K [Pa s^n] -> lattice k in nu = k gammaDot^(n-1)
  double powerLawConsistency(double K, double n) const { return K / rho * std::pow(dt, 2.0 - n) / (dx * dx); }
  static double tau(double nuLattice) { return 0.5 + 3.0 * nuLattice; }
};

}  // namespace ballast::lbm
