#include "lbm/geometry/Voxelize.h"

#include <cstdlib>
#include <stdexcept>

#include "lbm/grid/Halo.h"
#include "lbm/lattice/D3Q19.h"
#include "lbm/lattice/D3Q27.h"

namespace ballast::lbm {

namespace {
std::array<int, 3> global(const Block& b, std::size_t i) {
  auto c = b.coords(i);
  return {c[0] + b.origin[0], c[1] + b.origin[1], c[2] + b.origin[2]};
}
}  // namespace

// Ghost cells take the type of the global cell they stand for (wrapped on periodic axes); on a
// face linked to a block (this one, periodic, or a neighbour rank) fluid ghosts are Ghost: copies
// that the halo fills, not boundaries.
CellFlags voxelize(const Block& b, const Geometry& g, const PlaneExchange& halo) {
  CellFlags flags(b);
  const auto n = g.cells();
  const auto periodic = g.periodic();
  for (std::size_t i = 0; i < b.cellCount(); ++i) {
    if (b.isRowPadding(i)) continue;  // stays Wall: no cell links to it
    auto c = global(b, i);
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) c[a] = (c[a] % n[a] + n[a]) % n[a];
    flags[i] = g.classify(c);
  }
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      if (!halo.linked(axis, side)) continue;
      forEachGhost(b, axis, side, [&](std::size_t ghost, std::size_t) {
        if (flags[ghost] == CellType::Fluid) flags[ghost] = CellType::Ghost;
      });
    }
  return flags;
}

CellFlags voxelize(const Block& b, const Geometry& g) { return voxelize(b, g, PeriodicSelf(g.periodic())); }

template <class L>
BoundaryLinks findBoundaryLinks(const Block& b, const CellFlags& flags, const Geometry& g, const PlaneExchange& halo) {
  BoundaryLinks links;
  double fluxSum36 = 0.0;  // 36 x the inlet's volume flux per unit mean velocity, cells^2
  double inletCells = 0.0, outletCells = 0.0;
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z);
        if (flags[i] != CellType::Fluid) continue;
        const auto gi = global(b, i);
        for (int q = 1; q < L::Q; ++q) {
          const std::size_t nb = i + b.offset(L::c[q]);
          const auto cell = std::uint32_t(i);
          const auto dir = std::uint8_t(q);
          switch (flags[nb]) {
            case CellType::Wall:
            case CellType::Solid:
              links.wall.push_back({cell, dir, g.wallFraction(gi, L::c[q])});
              break;
            case CellType::Inlet: {
              const double s = g.inletShape(global(b, nb));
              links.inlet.push_back({cell, dir, s});
              // The mass this link injects per step is 6 w_q |c_qz| rho0 u (VelocityInlet.h): a
              // column of inlet links carries 1 rho0 u, an edge cell whose diagonals meet the wall less.
              // Summed in units of 1/36 (216 w_q is an integer for D3Q19 and D3Q27), so that a plug's
              // sum is exact and the same for every decomposition.
              fluxSum36 += 216.0 * L::w[q] * std::abs(L::c[q][2]) * s;
              if (L::c[q][0] == 0 && L::c[q][1] == 0) ++inletCells;
              break;
            }
            case CellType::Outlet:
              if (links.outlet.empty() || links.outlet.back().cell != cell) ++outletCells;  // links come cell by cell
              links.outlet.push_back({cell, dir});
              break;
            case CellType::Fluid:
            case CellType::Ghost:
              break;
          }
        }
      }
  // Scale the profile so that the flux is u_mean times the geometry's inlet area (the pipe's
  // pi R^2), or times the number of inlet cells.
  const double fluxSum = halo.sumOverBlocks(fluxSum36) / 36.0;
  inletCells = halo.sumOverBlocks(inletCells);
  if (inletCells > 0) {
    if (!(fluxSum > 0.0)) throw std::runtime_error("inlet profile has zero mean over the inlet cells");
    links.inletArea = g.inletArea() > 0.0 ? g.inletArea() : inletCells;
    const double norm = links.inletArea / fluxSum;
    for (auto& l : links.inlet) l.shape *= norm;
  }
  links.outletArea = halo.sumOverBlocks(outletCells);
  return links;
}

template BoundaryLinks findBoundaryLinks<D3Q19>(const Block&, const CellFlags&, const Geometry&, const PlaneExchange&);
template BoundaryLinks findBoundaryLinks<D3Q27>(const Block&, const CellFlags&, const Geometry&, const PlaneExchange&);

}  // namespace ballast::lbm
