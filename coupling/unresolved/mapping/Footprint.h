#pragma once
// The cells a stone's volume sits in (coupling/unresolved/mapping/VoidFraction.h) and their
// weights (sum 1 over all blocks), plane by plane of the footprint's global bounding box along
// the pipe axis, so that sums over it can be made independent of a split into blocks
// (FootprintSums.h).
#include <cstddef>
#include <vector>

namespace ballast::coupling {

struct Footprint {
  std::vector<std::size_t> cell;  // this block's cells (Block::index), plane after plane
  std::vector<double> weight;
  // Per plane of the box, from floor(z_c - R) to floor(z_c + R) in global cells whether or not
  // this block holds it: the end of its cells in `cell`.
  std::vector<std::size_t> planeEnd;
};

}  // namespace ballast::coupling
