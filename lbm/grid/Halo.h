#pragma once
// Filling a block's ghost layer from the blocks beyond its faces (lbm/grid/PlaneExchange.h), one
// axis after the other. Axis a's planes run over the ghosts of the axes before it and the interior
// of the axes after it, so edges and corners arrive in two or three hops and no diagonal message
// is needed. A single periodic block and an MPI decomposition run exactly this code.
#include <cstddef>
#include <vector>

#include "lbm/grid/Block.h"
#include "lbm/grid/PdfField.h"
#include "lbm/grid/PlaneExchange.h"

namespace ballast::lbm {

// Calls fn(ghostIndex, interiorIndex) for every ghost cell of `axis` on `side` (0: low, 1: high),
// paired with the interior cell on the opposite face: the cell a single periodic block copies, and
// the plane (at the same place in the plane) that this block sends the other way.
template <class Fn>
void forEachGhost(const Block& b, int axis, int side, Fn&& fn) {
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

// Cells in the ghost plane of `axis` (as forEachGhost walks it).
inline std::size_t planeCells(const Block& b, int axis) {
  std::size_t n = 1;
  for (int a = 0; a < 3; ++a)
    if (a != axis) n *= std::size_t(a < axis ? b.size[a] + 2 * Block::ghost : b.size[a]);
  return n;
}

// Reusable send and receive planes of one block.
struct HaloBuffers {
  std::vector<double> toLow, toHigh, fromLow, fromHigh;
  void resize(bool low, bool high, std::size_t n) {
    toLow.resize(low ? n : 0), fromLow.resize(low ? n : 0);
    toHigh.resize(high ? n : 0), fromHigh.resize(high ? n : 0);
  }
};

// Populations: only those that stream into the block cross a face, on the low side the ones with
// c[axis] > 0 (they left the low neighbour's top plane), on the high side those with c[axis] < 0.
// That covers what the kernel pulls and the second fluid cell an interpolated wall link reads.
// The k-th crossing direction fills slot k of the plane buffer, in parallel over directions.
template <class L, class T>
void exchangePopulations(const Block& b, PlaneExchange& ex, PdfField<L, T>& f, HaloBuffers& buf) {
  for (int axis = 0; axis < 3; ++axis) {
    const bool low = ex.linked(axis, 0), high = ex.linked(axis, 1);
    if (!low && !high) continue;
    const std::size_t plane = planeCells(b, axis);
    int up[L::Q], down[L::Q], nUp = 0, nDown = 0;  // directions crossing upwards / downwards
    for (int q = 0; q < L::Q; ++q) {
      if (L::c[q][axis] > 0) up[nUp++] = q;
      if (L::c[q][axis] < 0) down[nDown++] = q;
    }
    buf.resize(low, high, std::size_t(nUp) * plane);
#pragma omp parallel for schedule(static)
    for (int k = 0; k < nUp; ++k) {
      const T* u = f.direction(up[k]);
      const T* d = f.direction(down[k]);
      std::size_t m = std::size_t(k) * plane;
      if (high) forEachGhost(b, axis, 0, [&, m](std::size_t, std::size_t s) mutable { buf.toHigh[m++] = double(u[s]); });
      if (low) forEachGhost(b, axis, 1, [&, m](std::size_t, std::size_t s) mutable { buf.toLow[m++] = double(d[s]); });
    }
    ex.exchange(axis, buf.toLow, buf.toHigh, buf.fromLow, buf.fromHigh);
#pragma omp parallel for schedule(static)
    for (int k = 0; k < nUp; ++k) {
      T* u = f.direction(up[k]);
      T* d = f.direction(down[k]);
      std::size_t m = std::size_t(k) * plane;
      if (low) forEachGhost(b, axis, 0, [&, m](std::size_t g, std::size_t) mutable { u[g] = T(buf.fromLow[m++]); });
      if (high) forEachGhost(b, axis, 1, [&, m](std::size_t g, std::size_t) mutable { d[g] = T(buf.fromHigh[m++]); });
    }
  }
}

// Scalar fields (k-epsilon): every ghost value, from the whole opposite plane.
inline void exchangeFields(const Block& b, PlaneExchange& ex, const std::vector<std::vector<double>*>& fields,
                           HaloBuffers& buf) {
  for (int axis = 0; axis < 3; ++axis) {
    const bool low = ex.linked(axis, 0), high = ex.linked(axis, 1);
    if (!low && !high) continue;
    const std::size_t plane = planeCells(b, axis);
    buf.resize(low, high, fields.size() * plane);
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::vector<double>& v = *fields[k];
      std::size_t m = k * plane;
      if (high) forEachGhost(b, axis, 0, [&, m](std::size_t, std::size_t s) mutable { buf.toHigh[m++] = v[s]; });
      m = k * plane;
      if (low) forEachGhost(b, axis, 1, [&, m](std::size_t, std::size_t s) mutable { buf.toLow[m++] = v[s]; });
    }
    ex.exchange(axis, buf.toLow, buf.toHigh, buf.fromLow, buf.fromHigh);
    for (std::size_t k = 0; k < fields.size(); ++k) {
      std::vector<double>& v = *fields[k];
      std::size_t m = k * plane;
      if (low) forEachGhost(b, axis, 0, [&, m](std::size_t g, std::size_t) mutable { v[g] = buf.fromLow[m++]; });
      m = k * plane;
      if (high) forEachGhost(b, axis, 1, [&, m](std::size_t g, std::size_t) mutable { v[g] = buf.fromHigh[m++]; });
    }
  }
}

}  // namespace ballast::lbm
