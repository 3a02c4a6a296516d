#pragma once
// A stationary wall: a shape and the material index that selects its pair coefficients.
#include "dem/geometry/InnerCylinder.h"
#include "dem/geometry/Plane.h"

#include <string>
#include <variant>

namespace ballast::dem {

using WallShape = std::variant<Plane, InnerCylinder>;

struct Wall {
  std::string name;
  WallShape shape;
  int material = 1;

  double distance(const Eigen::Vector3d& x) const {
    return std::visit([&](const auto& s) { return s.distance(x); }, shape);
  }
  Eigen::Vector3d normalTowards(const Eigen::Vector3d& x) const {
    return std::visit([&](const auto& s) { return s.normalTowards(x); }, shape);
  }
  double effectiveRadius(double r) const {
    return std::visit([&](const auto& s) { return s.effectiveRadius(r); }, shape);
  }
  void validate() const {
    std::visit([](const auto& s) { s.validate(); }, shape);
  }
};

}  // namespace ballast::dem
