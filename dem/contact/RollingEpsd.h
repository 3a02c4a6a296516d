#pragma once
// Elastic-plastic spring-dashpot rolling resistance, Ai, Chen, Rotter & Ooi, Powder Technol. 206
// (2011) 269, "model C" (EPSD2 in LIGGGHTS): a rolling spring k_r = 2.25 k_n mu_r^2 R*^2 whose
// torque is capped at M_m = mu_r R* F_n, plus a dashpot C_r = 2 eta_r sqrt(I_r k_r) that acts
// only below the cap. At rest the spring holds the stone: no oscillation.
#include "dem/contact/ContactHistory.h"

#include <cmath>

namespace ballast::dem::rolling {

struct EpsdInput {
  Eigen::Vector3d omegaRel;  // relative angular velocity omega_i - omega_j, rad/s
  double normalStiffness;    // k_n (Hertz tangent stiffness S_n), N/m
  double normalForce;        // F_n, N
  double muR;                // rolling friction coefficient
  double rStar;              // R*, m
  double rollingInertia;     // I_r = [1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2)]^-1, kg m^2
  double dampingRatio;       // eta_r (Ai et al. use 0.3)
};

// Advances the spring torque (history) by -k_r omega_r dt and returns the torque on particle i.
inline Eigen::Vector3d epsdTorque(Eigen::Vector3d& springTorque, const EpsdInput& in, double dt) {
  const double kr = 2.25 * in.normalStiffness * in.muR * in.muR * in.rStar * in.rStar;
  const double limit = in.muR * in.rStar * in.normalForce;
  springTorque -= kr * in.omegaRel * dt;  // 3-D spring: rolling and twist (HertzMindlin.cpp)
  const double magnitude = springTorque.norm();
  if (magnitude >= limit) {
    springTorque *= magnitude > 0.0 ? limit / magnitude : 0.0;
    return springTorque;  // fully mobilised: the dashpot is off (model C, f = 0)
  }
  const double cr = 2.0 * in.dampingRatio * std::sqrt(in.rollingInertia * kr);
  return springTorque - cr * in.omegaRel;
}

}  // namespace ballast::dem::rolling
