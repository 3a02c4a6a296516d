#include "dem/material/Material.h"

#include "dem/config/Validate.h"

#include <limits>

namespace ballast::dem {

void Material::validate() const {
  const std::string prefix = "materials." + name + ".";
  const double inf = std::numeric_limits<double>::infinity();
  requireInRange(prefix + "density_kg_m3", density_kg_m3, {0.0, inf, false, false});
  requireInRange(prefix + "youngs_modulus_Pa", youngs_modulus_Pa, {0.0, inf, false, false});
  requireInRange(prefix + "poisson_ratio", poisson_ratio, {0.0, 0.5, true, false});
}

Material defaultWallMaterial() { return Material{"wall", 7850.0, 5.0e7, 0.25}; }

}  // namespace ballast::dem
