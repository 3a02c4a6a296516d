#pragma once
// Velocity Verlet (kick-drift-kick) for translation and rotation of spheres (Allen & Tildesley,
// Sec. 3.2). Rotation: omega is integrated like v (a sphere's inertia is isotropic, so there is no
// gyroscopic term), the orientation quaternion is turned by the exact rotation for constant omega.
#include "dem/particle/Particles.h"

namespace ballast::dem::verlet {

// v += h ((F + F_ext)/m + g);  omega += h (T + T_ext)/I
void kick(Particles& p, const Eigen::Vector3d& gravity, double h);

// x += dt v;  q <- exp(dt omega / 2) q (normalised)
void drift(Particles& p, double dt);

}  // namespace ballast::dem::verlet
