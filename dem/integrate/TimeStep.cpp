#include "dem/integrate/TimeStep.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace ballast::dem {

double rayleighTimeStep(double radius, double density, double shear, double nu) {
  return std::numbers::pi * radius * std::sqrt(density / shear) / (0.1631 * nu + 0.8766);
}

double hertzContactTime(double mStar, double rStar, double eStar, double v) {
  return 2.87 * std::pow(mStar * mStar / (rStar * eStar * eStar * v), 0.2);
}

double hertzMaxOverlap(double mStar, double rStar, double eStar, double v) {
  return std::pow(15.0 * mStar * v * v / (16.0 * eStar * std::sqrt(rStar)), 0.4);
}

void requireStableTimeStep(double dt, double rayleigh, double safety) {
  if (dt > 0.0 && dt <= safety * rayleigh) return;
  std::ostringstream msg;
  msg << "time step dt = " << dt << " s is not in (0, " << safety * rayleigh
      << "] s: the limit is " << safety << " x Rayleigh time " << rayleigh << " s";
  throw std::invalid_argument(msg.str());
}

}  // namespace ballast::dem
