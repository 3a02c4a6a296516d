#pragma once
// One byte per cell saying what the cell is. Only Fluid cells are collided; the others hold
// populations written by the boundary sweep (walls, inlet, outlet) or by the ghost exchange.
#include <cstdint>
#include <vector>

#include "lbm/grid/Block.h"

namespace ballast::lbm {

enum class CellType : std::uint8_t { Fluid = 0, Wall = 1, Inlet = 2, Outlet = 3, Ghost = 4, Solid = 5 };

// Cells that carry flow: this block's fluid, or a neighbour block's (the ghost layer's copies).
inline bool flowing(CellType t) { return t == CellType::Fluid || t == CellType::Ghost; }

struct CellFlags {
  std::vector<CellType> type;
  explicit CellFlags(const Block& b, CellType init = CellType::Wall) : type(b.cellCount(), init) {}
  CellType operator[](std::size_t i) const { return type[i]; }
  CellType& operator[](std::size_t i) { return type[i]; }
};

}  // namespace ballast::lbm
