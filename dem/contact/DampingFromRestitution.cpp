#include "dem/contact/DampingFromRestitution.h"

#include "dem/config/Validate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ballast::dem {

double edemDampingRatio(double e) {
  const double lnE = std::log(e);
  return -lnE / std::sqrt(lnE * lnE + std::numbers::pi * std::numbers::pi);
}

double hertzNoTensionRestitution(double zeta) {
  const double c = std::sqrt(5.0) * zeta;
  auto accel = [c](double x, double v) {
    const double xp = std::max(x, 0.0);
    return -std::max(0.0, xp * std::sqrt(xp) + c * std::sqrt(std::sqrt(xp)) * v);
  };
  constexpr double h = 2e-4;
  double x = 0.0, v = 1.0;
  for (long step = 0; step < 100000000L; ++step) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double xNew = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vNew = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xNew <= 0.0 && vNew < 0.0) return -vNew;  // separated: force is zero near x = 0
    x = xNew;
    v = vNew;
  }
  return 0.0;  // never separated within 1e4 contact time scales: fully damped
}

double dampingRatioForRestitution(double e) {
  requireInRange("restitution", e, {0.0, 1.0, false, true});
  if (e == 1.0) return 0.0;
  double low = 0.0, high = 1.0;
  while (hertzNoTensionRestitution(high) > e) high *= 2.0;
  for (int iteration = 0; iteration < 32; ++iteration) {
    const double mid = 0.5 * (low + high);
    (hertzNoTensionRestitution(mid) > e ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

}  // namespace ballast::dem
