#pragma once
// Elastic solid properties of one material. Defaults: ballast of Table 3 (rho = 2650 kg/m^3) with
// the reduced Young's modulus chosen in docs/dem.md ("Young's modulus").
#include <string>

namespace ballast::dem {

struct Material {
  std::string name = "ballast";
  double density_kg_m3 = 2650.0;    // Table 3 of the paper
  double youngs_modulus_Pa = 5.0e7; // reduced stiffness (EDEM practice), see docs/dem.md
  double poisson_ratio = 0.25;      // typical rock

  // G = E / (2 (1 + nu))
  double shearModulus_Pa() const { return youngs_modulus_Pa / (2.0 * (1.0 + poisson_ratio)); }

  // Throws std::invalid_argument naming "materials.<name>.<field>".
  void validate() const;
};

// Pipe wall and support screen: same reduced stiffness as the ballast (all materials are
// softened by the same factor so that wall contacts do not dictate the time step).
Material defaultWallMaterial();

}  // namespace ballast::dem
