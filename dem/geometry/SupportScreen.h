#pragma once
// The support screen at the pipe bottom: the slurry passes through it, the stones rest on it.
// For the DEM it is a horizontal plane wall facing up, with its own material (and pair table).
#include "dem/geometry/Plane.h"

namespace ballast::dem {

inline Plane supportScreen(double height_m) {
  return Plane{Eigen::Vector3d(0.0, 0.0, height_m), Eigen::Vector3d::UnitZ()};
}

}  // namespace ballast::dem
