#pragma once
// Hertz normal contact of two elastic spheres (Hertz 1882; Johnson, Contact Mechanics 1985,
// Sec. 4.2). E* effective modulus, R* effective radius, delta overlap (all SI).
#include <cmath>

namespace ballast::dem::hertz {

// F_n = 4/3 E* sqrt(R*) delta^(3/2)
inline double force(double eStar, double rStar, double delta) {
  return 4.0 / 3.0 * eStar * std::sqrt(rStar) * delta * std::sqrt(delta);
}

// S_n = dF_n/d delta = 2 E* sqrt(R* delta)   (EDEM manual, Hertz-Mindlin no-slip)
inline double stiffness(double eStar, double rStar, double delta) {
  return 2.0 * eStar * std::sqrt(rStar * delta);
}

// U = 8/15 E* sqrt(R*) delta^(5/2) (integral of F_n)
inline double energy(double eStar, double rStar, double delta) {
  return 8.0 / 15.0 * eStar * std::sqrt(rStar) * delta * delta * std::sqrt(delta);
}

}  // namespace ballast::dem::hertz
