#pragma once
// Inside of a vertical circular pipe along z (analytic surface, exact curvature); stones live
// inside. Open ends: contact exists only for centres with z_min_m <= z <= z_max_m.
#include <Eigen/Core>

#include <cmath>

namespace ballast::dem {

struct InnerCylinder {
  double centre_x_m = 0.0;
  double centre_y_m = 0.0;
  double radius_m = 0.15;
  double z_min_m = -1e30;
  double z_max_m = 1e30;

  // Distance from x to the wall (positive inside), m; infinite beyond the open ends.
  double distance(const Eigen::Vector3d& x) const {
    if (x.z() < z_min_m || x.z() > z_max_m) return 1e30;
    return radius_m - radialOffset(x).norm();
  }
  // Unit normal from the wall towards the centre x (points at the axis).
  Eigen::Vector3d normalTowards(const Eigen::Vector3d& x) const {
    const Eigen::Vector3d radial = radialOffset(x);
    const double rho = radial.norm();
    return rho > 0.0 ? Eigen::Vector3d(-radial / rho) : Eigen::Vector3d::UnitX();
  }
  // Sphere r inside a cylinder Rc: principal relative radii r (axial) and r Rc/(Rc - r)
  // (azimuthal, concave); R* = their geometric mean = r / sqrt(1 - r/Rc) (Johnson 1985, Sec. 4.2).
  double effectiveRadius(double r) const { return r / std::sqrt(1.0 - r / radius_m); }
  void validate() const;

 private:
  Eigen::Vector3d radialOffset(const Eigen::Vector3d& x) const {
    return {x.x() - centre_x_m, x.y() - centre_y_m, 0.0};
  }
};

}  // namespace ballast::dem
