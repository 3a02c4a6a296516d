#pragma once
// Infinite plane wall; stones live on the side its normal points to.
#include <Eigen/Core>

namespace ballast::dem {

struct Plane {
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit length (checked by validate())

  // Signed distance of x from the plane (positive on the stone side), m.
  double distance(const Eigen::Vector3d& x) const { return (x - point_m).dot(normal); }
  // Unit normal from the wall towards x.
  Eigen::Vector3d normalTowards(const Eigen::Vector3d&) const { return normal; }
  // R* of a sphere of radius r against the flat wall.
  double effectiveRadius(double r) const { return r; }
  void validate() const;
};

}  // namespace ballast::dem
