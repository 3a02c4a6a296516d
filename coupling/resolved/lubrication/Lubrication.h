#pragma once
// Lubrication correction for resolved spheres (the waLBerla "lubrication" job). The lattice
// resolves the squeeze flow in a gap down to about one cell; below the cut-off gap h_c the missing
// part of the normal lubrication force is added explicitly (Ladd & Verberg, J. Stat. Phys. 104
// (2001) 1191, Eq. 79; Nguyen & Ladd, Phys. Rev. E 66 (2002) 046708, Eq. 5):
//   F_1 = -6 pi mu a*^2 u_n (1/h - 1/h_c) n,   h < h_c,   F_2 = -F_1,
// with a* = a1 a2 / (a1 + a2) (stone-stone) or a* = a (stone-wall, a2 -> infinity), n the unit
// vector from stone 1 to stone 2 (or to the wall), u_n = (v_1 - v_2).n the approach speed and
// h the surface gap. h is clamped below at h_min (surface roughness: the DEM contact takes over at
// h = 0), so the force stays finite. mu is the local apparent viscosity (a power-law slurry is
// treated as Newtonian at the viscosity the lattice sees in the gap: an approximation, see
// docs/resolved.md). SI units throughout.
#include <Eigen/Core>

namespace ballast::coupling {

struct LubricationParams {
  double cutoffGap_m = 0.0;   // h_c, one lattice cell
  double minimumGap_m = 0.0;  // h_min, e.g. 0.01 a or the stone roughness
};

// Normal lubrication force on stone 1 from a neighbour (stone or wall) at surface gap h along n.
//   reducedRadius: a*; approachSpeed: u_n = (v_1 - v_2).n, > 0 when closing.
Eigen::Vector3d lubricationForce(const LubricationParams& p, double viscosity_Pa_s, double reducedRadius_m,
                                 double gap_m, double approachSpeed_m_s, const Eigen::Vector3d& n);

}  // namespace ballast::coupling
