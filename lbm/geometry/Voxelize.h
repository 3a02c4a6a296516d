#pragma once
// Turns a Geometry into the cell flags and boundary links of one block.
#include "lbm/boundary/BoundaryLinks.h"
#include "lbm/geometry/Geometry.h"
#include "lbm/grid/Block.h"
#include "lbm/grid/CellFlags.h"
#include "lbm/grid/PlaneExchange.h"

namespace ballast::lbm {

// Flags of interior and ghost cells. Ghosts on faces the halo links to another block (or to this
// one, periodic) are Ghost where the cell they copy is fluid. Without a halo: the geometry's
// periodic axes wrap onto this block.
CellFlags voxelize(const Block& b, const Geometry& g, const PlaneExchange& halo);
CellFlags voxelize(const Block& b, const Geometry& g);

// One link per (fluid cell, direction) whose neighbour is a wall, inlet or outlet. Inlet shapes
// are normalised so that the mean over the inlet cross-section (of all blocks) is exactly 1.
template <class L>
BoundaryLinks findBoundaryLinks(const Block& b, const CellFlags& flags, const Geometry& g, const PlaneExchange& halo);

}  // namespace ballast::lbm
