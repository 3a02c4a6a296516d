#pragma once
// Volume fractions of stones in a vertical pipe.
#include "dem/particle/Particles.h"

namespace ballast::dem {

// Cv = V_b / V_p with V_b the volume of all stones and V_p = pi R^2 h the pipe volume over the
// observed height h (paper Sec. 4: 30 kg of 30 mm stones in D = 0.3 m, h = 2 m give 8.1 %).
double volumeConcentration(const Particles& p, double pipeRadius_m, double observedHeight_m);

// Porosity of the slab z0 <= z <= z1 of a pipe of radius R: 1 - (stone volume inside the slab,
// spheres cut exactly by the two planes) / (pi R^2 (z1 - z0)).
double slabPorosity(const Particles& p, double pipeRadius_m, double z0_m, double z1_m);

}  // namespace ballast::dem
