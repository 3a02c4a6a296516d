#pragma once
// No-slip walls. Staircase: halfway bounce-back, f_opp(x, t+1) = f*_q(x) (Ladd 1994).
// Curved: linear interpolated bounce-back of Bouzidi, Firdaouss & Lallemand (2001), Eqs. 5-6:
//   delta <  1/2: f_opp(x) = 2 delta f*_q(x) + (1 - 2 delta) f*_q(x - c_q)
//   delta >= 1/2: f_opp(x) = f*_q(x) / (2 delta) + (2 delta - 1)/(2 delta) f*_opp(x)
// where delta is the fraction of the link from x to the wall; * marks post-collision values.
// A wall moving tangentially at u_w (the k-epsilon wall function's slip, per link) adds
// -6 w_q rho_0 c_q.u_w to the bounced value, divided by 2 delta in the delta >= 1/2 branch (Ladd
// 1994; Bouzidi et al. 2001), as the resolved route's moving spheres do.
#include <array>
#include <vector>

#include "lbm/boundary/BoundaryLinks.h"
#include "lbm/grid/Block.h"
#include "lbm/grid/CellFlags.h"
#include "lbm/grid/PdfField.h"

namespace ballast::lbm {

enum class WallScheme { Staircase, Bouzidi };

template <class L, class T>
void applyNoSlipWall(const Block& b, const CellFlags& flags, const std::vector<WallLink>& links, WallScheme scheme,
                     PdfField<L, T>& f, const std::array<double, 3>* wallVelocity = nullptr) {
  const long n = long(links.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < n; ++k) {
    const WallLink& l = links[k];
    const int q = l.q, o = L::opp[q];
    const std::size_t x = l.cell;
    const std::size_t wall = x + b.offset(L::c[q]);
    const double fq = f(q, x);
    double moving = 0.0;
    if (wallVelocity) {
      const auto& uw = wallVelocity[k];
      moving = 6.0 * L::w[q] * (L::c[q][0] * uw[0] + L::c[q][1] * uw[1] + L::c[q][2] * uw[2]);
    }
    double v = fq - moving;
    if (scheme == WallScheme::Bouzidi) {
      const double d = l.delta;
      const std::size_t behind = x - b.offset(L::c[q]);
      if (d >= 0.5)
        v = fq / (2.0 * d) + (2.0 * d - 1.0) / (2.0 * d) * f(o, x) - moving / (2.0 * d);
      else if (flags[behind] == CellType::Fluid || flags[behind] == CellType::Ghost)
        v = 2.0 * d * fq + (1.0 - 2.0 * d) * f(q, behind) - moving;
    }
    f(o, wall) = T(v);
  }
}

}  // namespace ballast::lbm
