#include "lbm/geometry/Voxelize.h"

#include <stdexcept>

#include "lbm/boundary/Periodic.h"
#include "lbm/lattice/D3Q19.h"
#include "lbm/lattice/D3Q27.h"

namespace ballast::lbm {

namespace {
std::array<int, 3> global(const Block& b, std::size_t i) {
  auto c = b.coords(i);
  return {c[0] + b.origin[0], c[1] + b.origin[1], c[2] + b.origin[2]};
}
}  // namespace

CellFlags voxelize(const Block& b, const Geometry& g) {
  CellFlags flags(b);
  for (std::size_t i = 0; i < b.cellCount(); ++i) flags[i] = g.classify(global(b, i));
  const auto periodic = g.periodic();
  for (int axis = 0; axis < 3; ++axis) {
    if (!periodic[axis]) continue;
    for (int side = 0; side < 2; ++side)
      forEachPeriodicGhost(b, axis, side, [&](std::size_t ghost, std::size_t src) {
        flags[ghost] = flags[src] == CellType::Fluid ? CellType::Ghost : flags[src];
      });
  }
  return flags;
}

template <class L>
BoundaryLinks findBoundaryLinks(const Block& b, const CellFlags& flags, const Geometry& g) {
  BoundaryLinks links;
  double shapeSum = 0.0;
  std::size_t shapeCount = 0;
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
              if (L::c[q][0] == 0 && L::c[q][1] == 0) shapeSum += s, ++shapeCount;
              break;
            }
            case CellType::Outlet:
              links.outlet.push_back({cell, dir});
              break;
            case CellType::Fluid:
            case CellType::Ghost:
              break;
          }
        }
      }
  if (shapeCount > 0) {
    if (!(shapeSum > 0.0)) throw std::runtime_error("inlet profile has zero mean over the inlet cells");
    const double norm = double(shapeCount) / shapeSum;
    for (auto& l : links.inlet) l.shape *= norm;
  }
  return links;
}

template BoundaryLinks findBoundaryLinks<D3Q19>(const Block&, const CellFlags&, const Geometry&);
template BoundaryLinks findBoundaryLinks<D3Q27>(const Block&, const CellFlags&, const Geometry&);

}  // namespace ballast::lbm
