#pragma once
// What a stone sees of the fluid, SI units, averaged over the stone's footprint with its
// void-fraction weights (mapping/VoidFraction.h): ubar = sum_c w_ic u_c, and so on. A 75 mm stone
// in 15 mm cells averages ~65 cells; a 15 mm stone one to eight.
#include <Eigen/Core>
#include <cmath>

namespace ballast::coupling {

struct LocalFluid {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();   // interstitial fluid velocity u_s, m/s
  Eigen::Vector3d vorticity = Eigen::Vector3d::Zero();  // curl u_s, 1/s
  Eigen::Vector3d convection = Eigen::Vector3d::Zero();  // (u_s . grad) u_s, m/s^2 (Eq. 9)
  double viscosity_Pa_s = 1e-3;  // apparent viscosity mu_s (power law at the cells' shear rate)
  double shearRate_1_s = 0.0;    // the cells' shear rate
  double density_kg_m3 = 1000.0;
  double eps = 1.0;              // fluid volume fraction
  double k_m2_s2 = 0.0;          // turbulent kinetic energy (k-epsilon; with turbulent dispersion only)
  double dissipation_m2_s3 = 0.0;  // its dissipation rate
};

// The slurry's rheology in SI (paper Eq. 12), for the viscosity a stone's drag sees.
struct Rheology {
  bool powerLaw = false;
  double K_Pa_sn = 0.0, n = 1.0, floor_Pa_s = 0.0, cap_Pa_s = 0.0;
  // A Newtonian fluid as this law: K = mu, n = 1, floor = cap = mu.
  static Rheology newtonian(double mu_Pa_s) { return {false, mu_Pa_s, 1.0, mu_Pa_s, mu_Pa_s}; }
  double viscosity(double shearRate_1_s) const {
    if (!(shearRate_1_s > 0.0)) return cap_Pa_s;
    const double mu = K_Pa_sn * std::pow(shearRate_1_s, n - 1.0);
    return mu < floor_Pa_s ? floor_Pa_s : mu > cap_Pa_s ? cap_Pa_s : mu;
  }
};

struct StoneKinematics {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // u_b, m/s
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();     // omega_b, rad/s
  double diameter_m = 0.03;
};

}  // namespace ballast::coupling
