#include "dem/config/Validate.h"
#include "dem/geometry/InnerCylinder.h"
#include "dem/geometry/Plane.h"

#include <limits>

namespace ballast::dem {

void Plane::validate() const {
  requireInRange("walls.plane.normal (length)", normal.norm(), {0.999999, 1.000001});
}

void InnerCylinder::validate() const {
  requireInRange("walls.cylinder.radius_m", radius_m,
                 {0.0, std::numeric_limits<double>::infinity(), false, false});
  requireInRange("walls.cylinder.z_max_m", z_max_m, {z_min_m, 1e30, false, true});
}

}  // namespace ballast::dem
