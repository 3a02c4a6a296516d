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

// Bouzidi's interpolation does not conserve mass: a link returns v instead of the f*_q(x) - m of
// halfway bounce-back. Where the flow changes fast along the wall (a plug inflow meeting the pipe
// wall) this lost 1-6 % of the inflow in the first cells of coarse pipes (tests/lbm/test_inlet_flux.cpp).
// The difference is given back to the cell's rest population (c_0 = 0: the momentum of the
// interpolation is untouched), so each cell exchanges with the wall exactly the mass of halfway
// bounce-back; the mass-conserving idea of Bao, Yuan & Schaefer (2008, J. Comput. Phys. 227).
// The links are in cell order, and a pipe wall's cells lie apart on the grid: the loads of a link
// miss the cache (perf: 30 % of a plain pipe step, most of it waiting on these loads), so the
// populations of the link kPrefetchAhead links on are requested before they are needed.
// lost: scratch of the caller, resized here (one per link), so that no step allocates.
template <class L, class T>
void applyNoSlipWall(const Block& b, const CellFlags& flags, const std::vector<WallLink>& links, WallScheme scheme,
                     PdfField<L, T>& f, std::vector<double>& lost, const std::array<double, 3>* wallVelocity = nullptr) {
  constexpr long kPrefetchAhead = 16;
  const long n = long(links.size());
  const bool interpolated = scheme == WallScheme::Bouzidi;
  lost.resize(interpolated ? n : 0);  // per link: halfway value - interpolated value
#pragma omp parallel for schedule(static)
  for (long k = 0; k < n; ++k) {
    if (k + kPrefetchAhead < n) {
      const WallLink& a = links[k + kPrefetchAhead];
      __builtin_prefetch(&f(a.q, a.cell));
      __builtin_prefetch(&f(L::opp[a.q], a.cell));
      __builtin_prefetch(&f(a.q, a.cell - b.offset(L::c[a.q])));
      __builtin_prefetch(&f(L::opp[a.q], a.cell + b.offset(L::c[a.q])), 1);
    }
    const WallLink& l = links[k];
    const int q = l.q, o = L::opp[q];
    const std::size_t x = l.cell;
    const std::size_t wall = x + b.offset(L::c[q]);
    const double moving = wallVelocity ? movingWallTerm(L::w[q], L::c[q], wallVelocity[k].data()) : 0.0;
    const std::size_t behind = x - b.offset(L::c[q]);
    const bool behindFlows = interpolated && (flags[behind] == CellType::Fluid || flags[behind] == CellType::Ghost);
    const double v = bouncedPopulation(interpolated, l.delta, f(q, x), f(o, x), behindFlows ? double(f(q, behind)) : 0.0,
                                       behindFlows, moving);
    f(o, wall) = T(v);
    if (interpolated) lost[k] = double(f(q, x)) - moving - double(f(o, wall));
  }
  // In link order, one thread: a cell's links are consecutive (q order), so the sums are the same
  // for every thread count and every decomposition of the grid. Reads no value pass 1 wrote.
  for (long k = 0; k < long(lost.size()); ++k) f(0, links[k].cell) = T(f(0, links[k].cell) + lost[k]);
}

}  // namespace ballast::lbm
