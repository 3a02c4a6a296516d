#pragma once
// Sums over each stone's footprint that come out the same, to the last bit, however the pipe's
// axis is cut into blocks (MPI ranks, issue 8). Floating-point addition is not associative, so a
// sum split at a block face and added over the ranks would differ from the one-block sum by
// round-off, and the DEM would amplify that. Here every block adds the cells of each footprint
// plane it holds, in the footprint's order, into that plane's own slot; the slots are summed over
// the blocks (each slot has one contributing block, and x + 0 is exact); then every block adds
// the planes in order. A single block runs the same arithmetic, so the results are equal.
// The planes are those of the footprint's global bounding box along z (Footprint::planeEnd, the
// same count on every block): a split along the pipe axis only. Across the pipe a plane is shared
// by blocks, and its sum is then exact only to round-off.
#include <cstddef>
#include <vector>

#include "coupling/unresolved/mapping/Footprint.h"
#include "lbm/grid/PlaneExchange.h"

namespace ballast::coupling {

class FootprintSums {
 public:
  // blocks: the fluid's halo (null: one block, nothing to exchange).
  explicit FootprintSums(const lbm::PlaneExchange* blocks = nullptr) : blocks_(blocks) {}

  // out[j * width + v] = sum over footprint(stones[j])'s cells n of the v-th value that
  // add(stones[j], n, acc) adds to acc[v]. Footprints are independent: they run in parallel.
  template <class FootprintOf, class Add>
  void sum(const std::vector<std::size_t>& stones, int width, FootprintOf footprint, Add add,
           std::vector<double>& out) {
    const std::size_t m = stones.size(), w = std::size_t(width);
    offset_.assign(m + 1, 0);
    for (std::size_t j = 0; j < m; ++j) offset_[j + 1] = offset_[j] + footprint(stones[j]).planeEnd.size() * w;
    planes_.assign(offset_[m], 0.0);
#pragma omp parallel for schedule(dynamic, 4)
    for (std::size_t j = 0; j < m; ++j) {
      const Footprint& f = footprint(stones[j]);
      std::size_t n = 0;
      for (std::size_t p = 0; p < f.planeEnd.size(); ++p)
        for (double* acc = &planes_[offset_[j] + p * w]; n < f.planeEnd[p]; ++n) add(stones[j], n, acc);
    }
    if (blocks_ && blocks_->blockCount() > 1) blocks_->sumOverBlocks(planes_);
    out.assign(m * w, 0.0);
    for (std::size_t j = 0; j < m; ++j)
      for (std::size_t s = offset_[j]; s < offset_[j + 1]; s += w)
        for (std::size_t v = 0; v < w; ++v) out[j * w + v] += planes_[s + v];
  }

 private:
  const lbm::PlaneExchange* blocks_;
  std::vector<std::size_t> offset_;
  std::vector<double> planes_;
};

}  // namespace ballast::coupling
