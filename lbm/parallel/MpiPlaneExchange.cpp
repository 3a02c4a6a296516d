#include "lbm/parallel/MpiPlaneExchange.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace ballast::lbm {

MpiPlaneExchange::MpiPlaneExchange(MPI_Comm comm, std::array<int, 3> dims, std::array<bool, 3> periodic)
    : dims_(dims) {
  int size = 0;
  MPI_Comm_size(comm, &size);
  if (dims[0] * dims[1] * dims[2] != size)
    throw std::invalid_argument("decomposition " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                                " x " + std::to_string(dims[2]) + " does not match " + std::to_string(size) +
                                " MPI ranks (allowed: a product equal to the rank count)");
  const int wrap[3] = {periodic[0], periodic[1], periodic[2]};
  MPI_Cart_create(comm, 3, dims_.data(), wrap, /*reorder=*/0, &cart_);
  MPI_Comm_rank(cart_, &rank_);
  MPI_Cart_coords(cart_, rank_, 3, coords_.data());
  for (int a = 0; a < 3; ++a) MPI_Cart_shift(cart_, a, 1, &neighbour_[a][0], &neighbour_[a][1]);
}

// A fluid that outlives MPI_Finalize (a shared_ptr released late) must not free the communicator.
MpiPlaneExchange::~MpiPlaneExchange() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (cart_ != MPI_COMM_NULL && !finalized) MPI_Comm_free(&cart_);
}

// Two swaps per axis: upwards (my top plane to the high neighbour, the low neighbour's top plane
// into my low ghosts), then downwards. An unlinked side is MPI_PROC_NULL: nothing moves there.
void MpiPlaneExchange::exchange(int axis, const std::vector<double>& toLow, const std::vector<double>& toHigh,
                                std::vector<double>& fromLow, std::vector<double>& fromHigh) {
  const int low = neighbour_[axis][0], high = neighbour_[axis][1];
  MPI_Sendrecv(toHigh.data(), int(toHigh.size()), MPI_DOUBLE, high, 2 * axis, fromLow.data(), int(fromLow.size()),
               MPI_DOUBLE, low, 2 * axis, cart_, MPI_STATUS_IGNORE);
  MPI_Sendrecv(toLow.data(), int(toLow.size()), MPI_DOUBLE, low, 2 * axis + 1, fromHigh.data(), int(fromHigh.size()),
               MPI_DOUBLE, high, 2 * axis + 1, cart_, MPI_STATUS_IGNORE);
}

double MpiPlaneExchange::sumOverBlocks(double local) const {
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, cart_);
  return global;
}

void MpiPlaneExchange::sumOverBlocks(std::vector<double>& values) const {
  if (!values.empty()) MPI_Allreduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_DOUBLE, MPI_SUM, cart_);
}

std::vector<double> MpiPlaneExchange::gatherOverBlocks(const std::vector<double>& mine) const {
  const int blocks = blockCount();
  std::vector<int> counts(std::size_t(blocks), 0), starts(std::size_t(blocks), 0);
  const int n = int(mine.size());
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, cart_);
  std::size_t total = 0;
  for (int b = 0; b < blocks; ++b) {
    if (total + std::size_t(counts[std::size_t(b)]) > std::size_t(std::numeric_limits<int>::max()))
      throw std::runtime_error("MpiPlaneExchange::gatherOverBlocks: over 2^31 values");
    starts[std::size_t(b)] = int(total);
    total += std::size_t(counts[std::size_t(b)]);
  }
  std::vector<double> all(total);
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), starts.data(), MPI_DOUBLE, cart_);
  return all;
}

double MpiPlaneExchange::maxOverBlocks(double local) const {
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, cart_);
  return global;
}

Block MpiPlaneExchange::blockOf(int b, std::array<int, 3> cells) const {
  std::array<int, 3> c{};
  MPI_Cart_coords(cart_, b, 3, c.data());
  return decomposedBlock(cells, dims_, c);
}

std::string MpiPlaneExchange::broadcast(const std::string& text, int root) const {
  int n = int(text.size());
  MPI_Bcast(&n, 1, MPI_INT, root, cart_);
  std::string out = rank_ == root ? text : std::string(std::size_t(n), '\0');
  MPI_Bcast(out.data(), n, MPI_CHAR, root, cart_);
  return out;
}

}  // namespace ballast::lbm
