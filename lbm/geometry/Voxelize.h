#pragma once
// Turns a Geometry into the cell flags and boundary links of one block.
#include "lbm/boundary/BoundaryLinks.h"
#include "lbm/geometry/Geometry.h"
#include "lbm/grid/Block.h"
#include "lbm/grid/CellFlags.h"

namespace ballast::lbm {

// Flags of interior and ghost cells; periodic ghosts mirror their source cell (Fluid -> Ghost).
CellFlags voxelize(const Block& b, const Geometry& g);

// One link per (fluid cell, direction) whose neighbour is a wall, inlet or outlet. Inlet shapes
// are normalised so that the mean over the inlet cross-section is exactly 1.
template <class L>
BoundaryLinks findBoundaryLinks(const Block& b, const CellFlags& flags, const Geometry& g);

}  // namespace ballast::lbm
