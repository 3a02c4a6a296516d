#pragma once
// Constant directional torque rolling friction (CDT), the EDEM default (EDEM manual; Ai et al.
// 2011 "type A"): M_r = -mu_r R* F_n omega_r / |omega_r|. It chatters at rest (its sign follows
// omega_r, which it flips every step); use RollingEpsd for beds at rest.
#include <Eigen/Geometry>

namespace ballast::dem::rolling {

inline Eigen::Vector3d constantTorque(const Eigen::Vector3d& omegaRel, double muR, double rStar,
                                      double normalForce) {
  const double w = omegaRel.norm();
  if (w == 0.0) return Eigen::Vector3d::Zero();
  return -muR * rStar * normalForce / w * omegaRel;
}

}  // namespace ballast::dem::rolling
