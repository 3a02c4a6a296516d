#pragma once
// Periodic axes: the ghost planes are copies of the opposite interior planes, axis after axis.
// Axis a runs over the ghosts of the axes before it and the interior of the axes after it, so
// edges and corners come out right. An MPI decomposition replaces these copies by halo messages;
// the kernels stay as they are.
#include <array>
#include <cstddef>

#include "lbm/grid/Block.h"
#include "lbm/grid/PdfField.h"

namespace ballast::lbm {

// Calls fn(ghostIndex, sourceIndex) for every ghost cell of `axis` on `side` (0: low, 1: high).
template <class Fn>
void forEachPeriodicGhost(const Block& b, int axis, int side, Fn&& fn) {
  const int n[3] = {b.size[0], b.size[1], b.size[2]};
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = a < axis ? -1 : 0;
    hi[a] = a < axis ? n[a] : n[a] - 1;
  }
  lo[axis] = hi[axis] = side == 0 ? -1 : n[axis];
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        int s[3] = {x, y, z};
        s[axis] = side == 0 ? n[axis] - 1 : 0;
        fn(b.index(x, y, z), b.index(s[0], s[1], s[2]));
      }
}

// Only the populations that enter the block are copied: on the low side those with c[axis] > 0,
// on the high side those with c[axis] < 0 (a corner needs both of its axes, and has them).
template <class L, class T>
void applyPeriodic(const Block& b, std::array<bool, 3> periodic, PdfField<L, T>& f) {
  for (int axis = 0; axis < 3; ++axis) {
    if (!periodic[axis]) continue;
#pragma omp parallel for schedule(static)
    for (int q = 0; q < L::Q; ++q) {
      if (L::c[q][axis] == 0) continue;
      T* d = f.direction(q);
      forEachPeriodicGhost(b, axis, L::c[q][axis] > 0 ? 0 : 1, [d](std::size_t g, std::size_t s) { d[g] = d[s]; });
    }
  }
}

}  // namespace ballast::lbm
