#pragma once
// A Cartesian decomposition of a global grid into dims[0] x dims[1] x dims[2] blocks: along each
// axis the cells are split as evenly as possible, the first (cells % dims) blocks one cell longer.
// Pure arithmetic (no MPI): every rank computes every block the same way.
#include <array>
#include <stdexcept>
#include <string>

#include "lbm/grid/Block.h"

namespace ballast::lbm {

inline Block decomposedBlock(std::array<int, 3> cells, std::array<int, 3> dims, std::array<int, 3> coords) {
  Block b;
  for (int a = 0; a < 3; ++a) {
    if (dims[a] < 1 || cells[a] < dims[a])
      throw std::invalid_argument("decomposition: " + std::to_string(dims[a]) + " blocks along axis " +
                                  std::to_string(a) + " of " + std::to_string(cells[a]) +
                                  " cells (allowed: 1 to the cell count)");
    const int base = cells[a] / dims[a], extra = cells[a] % dims[a], c = coords[a];
    b.size[a] = base + (c < extra ? 1 : 0);
    b.origin[a] = c * base + (c < extra ? c : extra);
  }
  return b;
}

}  // namespace ballast::lbm
