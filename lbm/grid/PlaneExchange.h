#pragma once
// How a block's ghost planes get their values: from the blocks beyond each face. The lattice
// library only packs and unpacks planes (lbm/grid/Halo.h); who lies beyond a face is this
// interface's business. PeriodicSelf (here) wraps a single block onto itself on its periodic
// axes; MpiPlaneExchange (lbm/parallel/) sends the planes to the neighbouring ranks of a
// Cartesian decomposition. Kernels never see either.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "lbm/grid/Block.h"

namespace ballast::lbm {

class PlaneExchange {
 public:
  virtual ~PlaneExchange() = default;
  // Whether a block lies beyond `side` (0: low, 1: high) of `axis` (another rank, or this block
  // itself on a periodic axis). Ghost cells there are copies, not boundaries.
  virtual bool linked(int axis, int side) const = 0;
  // Sends toLow / toHigh to the blocks beyond the low / high face and receives what they sent
  // towards this block into fromLow / fromHigh (same sizes as what this block sends the other
  // way). Unlinked sides are neither sent nor received.
  virtual void exchange(int axis, const std::vector<double>& toLow, const std::vector<double>& toHigh,
                        std::vector<double>& fromLow, std::vector<double>& fromHigh) = 0;
  // Reductions over all blocks of a per-block value (set-up sums, time-step limits that every
  // block must agree on).
  virtual double sumOverBlocks(double local) const { return local; }
  virtual double maxOverBlocks(double local) const { return local; }
  // Element by element, in place: every block ends with the same sums (a block that holds no
  // part of an element contributes 0, and x + 0 is exact, so an element one block fills alone
  // arrives unchanged).
  virtual void sumOverBlocks(std::vector<double>& /*values*/) const {}
  // Every block's `mine`, concatenated in block order, on every block (the DEM's slabs joined
  // after its sub-steps, coupling/parallel/DemSlabs.cpp).
  virtual std::vector<double> gatherOverBlocks(const std::vector<double>& mine) const { return mine; }
  // Which block this is among blockCount() (MPI: its rank) and where block b lies in a global grid
  // of `cells`, so that a run can name the pieces of its output and let one block write the rest.
  virtual int rank() const { return 0; }
  virtual int blockCount() const { return 1; }
  virtual Block blockOf(int /*b*/, std::array<int, 3> cells) const { return Block(cells); }
  // The text block `root` holds, on every block (a message only one block has found).
  virtual std::string broadcast(const std::string& text, int /*root*/) const { return text; }
};

// One block alone: a periodic axis is linked to itself, the plane leaving one face enters the other.
class PeriodicSelf final : public PlaneExchange {
 public:
  explicit PeriodicSelf(std::array<bool, 3> periodic) : periodic_(periodic) {}
  bool linked(int axis, int /*side*/) const override { return periodic_[axis]; }
  void exchange(int axis, const std::vector<double>& toLow, const std::vector<double>& toHigh,
                std::vector<double>& fromLow, std::vector<double>& fromHigh) override {
    if (!periodic_[axis]) return;
    fromLow = toHigh;
    fromHigh = toLow;
  }

 private:
  std::array<bool, 3> periodic_;
};

}  // namespace ballast::lbm
