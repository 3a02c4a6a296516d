#pragma once
// No-slip walls: staircase (halfway) or Bouzidi interpolated bounce-back, the formulas in
// lbm/boundary/BounceBack.h. A wall moving tangentially at u_w (the k-epsilon wall function's
// slip, per link) adds the moving-wall term, as the resolved route's moving spheres do.
#include <array>
#include <vector>

#include "lbm/boundary/BounceBack.h"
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
    const double moving = wallVelocity ? movingWallTerm(L::w[q], L::c[q], wallVelocity[k].data()) : 0.0;
    const bool interpolated = scheme == WallScheme::Bouzidi;
    const std::size_t behind = x - b.offset(L::c[q]);
    const bool behindFlows = interpolated && (flags[behind] == CellType::Fluid || flags[behind] == CellType::Ghost);
    const double v = bouncedPopulation(interpolated, l.delta, f(q, x), f(o, x), behindFlows ? double(f(q, behind)) : 0.0,
                                       behindFlows, moving);
    f(o, wall) = T(v);
  }
}

}  // namespace ballast::lbm
