#pragma once
// Mindlin no-slip tangential spring with Coulomb limit and history (Mindlin & Deresiewicz 1953,
// as simplified in the EDEM manual's Hertz-Mindlin no-slip model; history handling as LIGGGHTS).
#include "dem/contact/ContactHistory.h"

#include <cmath>

namespace ballast::dem::mindlin {

// S_t = 8 G* sqrt(R* delta)   (EDEM manual)
inline double stiffness(double gStar, double rStar, double delta) {
  return 8.0 * gStar * std::sqrt(rStar * delta);
}

// Advances the spring by the tangential slip velocity vt over dt and returns the tangential force
// on particle i: F_t = -S_t xi - gamma_t v_t, limited to |F_t| <= mu_s F_n; at the limit the
// spring is shortened to mu_s F_n / S_t and the dashpot is off (LIGGGHTS tangential_history).
inline Eigen::Vector3d force(Eigen::Vector3d& spring, const Eigen::Vector3d& normal,
                             const Eigen::Vector3d& vt, double st, double gammaT,
                             double coulombLimit, double dt) {
  rotateIntoTangentPlane(spring, normal);
  spring += vt * dt;
  const double springForce = st * spring.norm();
  if (springForce > coulombLimit) {
    spring *= coulombLimit / springForce;
    return -st * spring;
  }
  return -st * spring - gammaT * vt;
}

}  // namespace ballast::dem::mindlin
