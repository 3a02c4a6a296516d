#pragma once
// Ghost planes between the ranks of a Cartesian MPI decomposition (lbm/grid/PlaneExchange.h).
// One rank owns one block; along each axis a rank swaps planes with its low and high neighbour
// (MPI_Sendrecv, one message per face and axis; corners travel in two or three hops, see
// lbm/grid/Halo.h). Periodic axes wrap; a rank can be its own neighbour. Only this library
// (ballast_lbm_mpi) needs MPI: a single-rank build of ballast does not link it.
#include <mpi.h>

#include <array>

#include "lbm/grid/Block.h"
#include "lbm/grid/Decomposition.h"
#include "lbm/grid/PlaneExchange.h"

namespace ballast::lbm {

class MpiPlaneExchange final : public PlaneExchange {
 public:
  // dims: ranks per axis, their product the size of comm (MPI's ordering: the last axis fastest).
  MpiPlaneExchange(MPI_Comm comm, std::array<int, 3> dims, std::array<bool, 3> periodic);
  ~MpiPlaneExchange() override;
  MpiPlaneExchange(const MpiPlaneExchange&) = delete;
  MpiPlaneExchange& operator=(const MpiPlaneExchange&) = delete;

  MPI_Comm comm() const { return cart_; }
  std::array<int, 3> dims() const { return dims_; }
  std::array<int, 3> coords() const { return coords_; }
  // This rank's block of a global grid.
  Block block(std::array<int, 3> cells) const { return decomposedBlock(cells, dims_, coords_); }

  bool linked(int axis, int side) const override { return neighbour_[axis][side] != MPI_PROC_NULL; }
  void exchange(int axis, const std::vector<double>& toLow, const std::vector<double>& toHigh,
                std::vector<double>& fromLow, std::vector<double>& fromHigh) override;
  double sumOverBlocks(double local) const override;
  double maxOverBlocks(double local) const override;
  void sumOverBlocks(std::vector<double>& values) const override;
  std::vector<double> gatherOverBlocks(const std::vector<double>& mine) const override;
  int rank() const override { return rank_; }
  int blockCount() const override { return dims_[0] * dims_[1] * dims_[2]; }
  Block blockOf(int b, std::array<int, 3> cells) const override;
  std::string broadcast(const std::string& text, int root) const override;

 private:
  MPI_Comm cart_ = MPI_COMM_NULL;
  int rank_ = 0;
  std::array<int, 3> dims_{1, 1, 1}, coords_{0, 0, 0};
  int neighbour_[3][2];
};

}  // namespace ballast::lbm
