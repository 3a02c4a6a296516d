#pragma once
// The wall-adapting local eddy viscosity (WALE) of Nicoud & Ducros (1999, Flow Turb. Combust. 62,
// Eq. 13), from the resolved velocity gradient g_ij = du_i/dx_j, lattice units (Delta = dx = 1):
//     S^d_ij = (g_ik g_kj + g_jk g_ki) / 2 - delta_ij g_kl g_lk / 3
//     nu_t   = Cw^2 (S^d:S^d)^(3/2) / ((S:S)^(5/2) + (S^d:S^d)^(5/4))
// S^d vanishes in pure shear, so nu_t vanishes in a laminar shear layer and falls as y^3 towards a
// no-slip wall without a damping function or a wall distance (Nicoud & Ducros 1999, Sec. 3):
// the boundary layer of a resolved stone keeps the slurry's own viscosity, where the Smagorinsky
// eddy viscosity (Cs Delta)^2 |S| grows with the cell size (docs/crosscheck.md, "In the slurry").
#include <cmath>

namespace ballast::lbm {

// Cw = 0.325: the default of ANSYS Fluent's WALE model (Fluent Theory Guide), the paper's solver;
// Nicoud & Ducros (1999) relate Cw^2 = 10.6 Cs^2 (Cw 0.55 for the Smagorinsky Cs 0.17 used here).
inline constexpr double kWaleConstant = 0.325;
// The cap of the WALE nu_t, lattice units (tau <= 2 + 3 nu): the k-epsilon default's value.
inline constexpr double kWaleEddyViscosityCap = 0.5;

// g[i][j] = du_i/dx_j, lattice units; returns nu_t in lattice units.
inline double waleEddyViscosity(const double (&g)[3][3], double cw) {
  double g2[3][3];  // g_ik g_kj
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) g2[i][j] = g[i][0] * g[0][j] + g[i][1] * g[1][j] + g[i][2] * g[2][j];
  const double trace = (g2[0][0] + g2[1][1] + g2[2][2]) / 3.0;
  double sdsd = 0.0, ss = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double sd = 0.5 * (g2[i][j] + g2[j][i]) - (i == j ? trace : 0.0);
      const double s = 0.5 * (g[i][j] + g[j][i]);
      sdsd += sd * sd, ss += s * s;
    }
  const double rootSd = std::sqrt(sdsd);  // the powers 3/2, 5/2, 5/4 by square roots (no pow)
  const double denominator = ss * ss * std::sqrt(ss) + sdsd * std::sqrt(rootSd);
  return denominator > 0.0 ? cw * cw * sdsd * rootSd / denominator : 0.0;
}

}  // namespace ballast::lbm
