#include "coupling/resolved/lubrication/Lubrication.h"

#include <algorithm>
#include <cmath>

namespace ballast::coupling {

Eigen::Vector3d lubricationForce(const LubricationParams& p, double mu, double aStar, double h, double un,
                                 const Eigen::Vector3d& n) {
  if (h >= p.cutoffGap_m) return Eigen::Vector3d::Zero();
  const double hh = std::max(h, p.minimumGap_m);
  // F_1 = -6 pi mu a*^2 u_n (1/h - 1/h_c) n   (Nguyen & Ladd 2002, Eq. 5)
  return -6.0 * M_PI * mu * aStar * aStar * un * (1.0 / hh - 1.0 / p.cutoffGap_m) * n;
}

}  // namespace ballast::coupling
