#pragma once
// Fluid volume fraction eps of the unresolved route (paper Sec. 2.3, "porous model"), for stones
// larger than cells: each stone's volume is distributed over the Fluid cells it overlaps with
// weights w_ic = exact overlap volume (SphereCellOverlap.h) / sum of those volumes, so sum_c w_ic
// = 1 and the solid on the grid is the stones' volume exactly, also where a stone overlaps the
// pipe wall or the inlet (its share there is moved to its Fluid cells). The same weights average
// the fluid onto the stone and spread the stone's reaction back (coupling/unresolved/).
//
// Smoothing (optional): the stone's volume is spread uniformly over a concentric ball of radius
// kernelRadius = smoothing * R (a normalised top-hat kernel; its cell volumes by the shared-node
// rule of ballCellVolumes, ~1e-3 of a cell, 5x faster), which bounds eps from below for
// stones larger than cells (a 75 mm stone has fully solid 15 mm cells otherwise). eps is clamped
// at `minimum`; clampedCells() reports how many cells needed it.
#include <cstddef>
#include <vector>

#include "coupling/resolved/mapping/LatticeSphere.h"
#include "coupling/unresolved/mapping/Footprint.h"
#include "coupling/unresolved/mapping/FootprintSums.h"
#include "lbm/grid/Block.h"
#include "lbm/grid/CellFlags.h"
#include "lbm/grid/PlaneExchange.h"

namespace ballast::coupling {

struct VoidFractionParams {
  // Kernel radius / stone radius, in [1, 4] (1: the exact overlap itself). Default 3: an isolated
  // stone then leaves eps >= 26/27 whatever its size, and the self-induced velocity correction
  // (forces/SelfInducedVelocity.h) is within 1 % (settling tests: 2 R gives +5 %, because the
  // correction is amplified by 1 / (1 - K beta) with K beta = 6 R / (5 l) in Stokes flow).
  double smoothing = 3.0;
  double minimum = 0.05;     // lower bound of eps
  // Cells: a stone that moved less keeps its footprint (a settled bed then costs nothing; the
  // exact overlaps are ~7 us per cut cell, ~1.5 ms for a kernel of 3 cells). The field then moves
  // in steps of at most pi l^2 remapShift of solid volume per stone.
  double remapShift = 0.01;
};

class VoidFraction {
 public:
  // blocks: the fluid's halo when the pipe is split into blocks along its axis (null: one block).
  // The footprints' weights are then normalised over all blocks (FootprintSums.h), and map() is
  // collective: every block calls it with the same spheres.
  VoidFraction(const lbm::Block& block, const lbm::CellFlags& flags, VoidFractionParams params,
               const lbm::PlaneExchange* blocks = nullptr);

  // Spheres in lattice units (LatticeSphere: centre in global cell coordinates, radius in cells).
  // A stone keeps its footprint until it has moved remapShift from where it was last mapped.
  void map(const std::vector<LatticeSphere>& spheres);
  // Where each footprint was computed (centre and radius, cells), and a restart from them: the
  // footprints are recomputed there, so the field continues bit for bit.
  const std::vector<LatticeSphere>& anchors() const { return anchors_; }
  void restore(const std::vector<LatticeSphere>& anchors);

  const std::vector<double>& epsilon() const { return eps_; }  // per cell of the block
  const Footprint& footprint(std::size_t stone) const { return footprints_[stone]; }
  double solidVolume() const;  // sum over this block's cells of 1 - eps before clamping (cells^3)
  std::size_t clampedCells() const { return clamped_; }  // in this block

 private:
  Footprint footprintOf(const LatticeSphere& s) const;
  void accumulate(const std::vector<LatticeSphere>& spheres);

  lbm::Block block_;
  const lbm::CellFlags& flags_;
  VoidFractionParams p_;
  FootprintSums sums_;
  std::vector<Footprint> footprints_;
  std::vector<LatticeSphere> anchors_;
  std::vector<double> solid_, eps_;
  std::size_t clamped_ = 0;
};

}  // namespace ballast::coupling
