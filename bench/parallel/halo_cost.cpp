// halo_cost: what a rank of the MPI decomposition spends on its halo, measured here, as the input
// of the scaling model (docs/scaling.md, bench/parallel/scaling_model.py).
//
// Run: mpirun -np 2 build/bench/parallel/halo_cost [--across N] [--planes L] [--steps S] [--out FILE]
// The scene is the paper's pipe split along its axis: N cells across the 0.3 m pipe, L planes per
// rank, the production fluid (TRT D3Q19 double, power-law slurry + Smagorinsky LES, Bouzidi walls,
// inlet and outlet). In one run it measures, per rank and per fluid step:
//   - the whole step of the decomposed fluid (Fluid::step with MpiPlaneExchange);
//   - the time inside the MPI messages of that step (a decorator around the exchange);
//   - the time of the same step on the same block with no neighbours (compute only);
//   - MPI_Sendrecv ping-pong latency and bandwidth between the two ranks for message sizes from
//     8 B to the size of one plane message (the alpha-beta model of the messages).
// Ratios in one run, no absolute target: the model scales them to other machines by stated factors.
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lbm/Fluid.h"
#include "lbm/geometry/Pipe.h"
#include "lbm/parallel/MpiPlaneExchange.h"

using namespace ballast::lbm;

namespace {

// Forwards to the MPI exchange and accumulates the wall time spent in the messages.
class TimedExchange final : public PlaneExchange {
 public:
  explicit TimedExchange(std::shared_ptr<MpiPlaneExchange> mpi) : mpi_(std::move(mpi)) {}
  bool linked(int axis, int side) const override { return mpi_->linked(axis, side); }
  void exchange(int axis, const std::vector<double>& toLow, const std::vector<double>& toHigh,
                std::vector<double>& fromLow, std::vector<double>& fromHigh) override {
    const double t = MPI_Wtime();
    mpi_->exchange(axis, toLow, toHigh, fromLow, fromHigh);
    seconds += MPI_Wtime() - t;
    bytes += double(toLow.size() + toHigh.size()) * sizeof(double);
  }
  double sumOverBlocks(double v) const override { return mpi_->sumOverBlocks(v); }
  double maxOverBlocks(double v) const override { return mpi_->maxOverBlocks(v); }
  double seconds = 0.0, bytes = 0.0;

 private:
  std::shared_ptr<MpiPlaneExchange> mpi_;
};

// One-block exchange with no neighbour: the same step without any halo work.
class Isolated final : public PlaneExchange {
 public:
  bool linked(int, int) const override { return false; }
  void exchange(int, const std::vector<double>&, const std::vector<double>&, std::vector<double>&,
                std::vector<double>&) override {}
};

FluidModel slurry() {
  FluidModel m;  // the default scene's fluid at 15 mm (lattice units scale with dx; the cost does not)
  m.powerLaw = true, m.powerLawK = 0.02, m.powerLawN = 0.22, m.nuMin = 0.002, m.nuMax = 0.3;
  m.les = true;
  m.wallScheme = WallScheme::Bouzidi;
  return m;
}

double secondsPerStep(Fluid& f, int steps, MPI_Comm comm) {
  f.step();
  MPI_Barrier(comm);
  const double t = MPI_Wtime();
  for (int s = 0; s < steps; ++s) f.step();
  double dt = (MPI_Wtime() - t) / steps, worst = 0.0;
  MPI_Allreduce(&dt, &worst, 1, MPI_DOUBLE, MPI_MAX, comm);
  return worst;
}

// Half the round trip of an n-double message between ranks 0 and 1 (best of reps).
double pingPong(int n, int rank, int reps) {
  std::vector<double> buf(std::size_t(std::max(n, 1)), 1.0);
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double t = MPI_Wtime();
    if (rank == 0) {
      MPI_Send(buf.data(), n, MPI_DOUBLE, 1, 0, MPI_COMM_WORLD);
      MPI_Recv(buf.data(), n, MPI_DOUBLE, 1, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    } else if (rank == 1) {
      MPI_Recv(buf.data(), n, MPI_DOUBLE, 0, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Send(buf.data(), n, MPI_DOUBLE, 0, 0, MPI_COMM_WORLD);
    }
    best = std::min(best, (MPI_Wtime() - t) / 2.0);
  }
  MPI_Bcast(&best, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int across = 64, planes = 32, steps = 20;
  std::string out;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--across") across = std::stoi(argv[i + 1]);
    else if (a == "--planes") planes = std::stoi(argv[i + 1]);
    else if (a == "--steps") steps = std::stoi(argv[i + 1]);
    else if (a == "--out") out = argv[i + 1];
  }
  const int nxy = across + 2;
  const Pipe pipe(nxy, planes * size, 0.5 * across, false);
  auto mpi = std::make_shared<MpiPlaneExchange>(MPI_COMM_WORLD, std::array<int, 3>{1, 1, size}, pipe.periodic());
  auto timed = std::make_shared<TimedExchange>(mpi);
  const Block block = mpi->block(pipe.cells());
  auto rest = [](std::array<int, 3>, double& rho, std::array<double, 3>& u) { rho = 1.0, u = {0.0, 0.0, 0.0}; };

  auto decomposed = makeFluid(slurry(), pipe, block, timed);
  decomposed->initialize(rest);
  decomposed->setInletVelocity({0.0, 0.0, 0.03});
  for (int s = 0; s < 50; ++s) decomposed->step();  // a developed shear field for the power law
  timed->seconds = timed->bytes = 0.0;
  const double tStep = secondsPerStep(*decomposed, steps, MPI_COMM_WORLD);
  double tMsg = timed->seconds / (steps + 1), msgMax = 0.0;
  MPI_Allreduce(&tMsg, &msgMax, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  const double bytesPerStep = timed->bytes / (steps + 1);

  auto alone = makeFluid(slurry(), pipe, block, std::make_shared<Isolated>());
  alone->initialize(rest);
  alone->setInletVelocity({0.0, 0.0, 0.03});
  for (int s = 0; s < 50; ++s) alone->step();
  const double tCompute = secondsPerStep(*alone, steps, MPI_COMM_WORLD);

  nlohmann::json j;
  j["ranks"] = size;
  j["omp_threads"] = omp_get_max_threads();
  j["cells_across"] = across;
  j["planes_per_rank"] = planes;
  j["block_cells"] = block.interiorCount();
  j["fluid"] = slurry().describe();
  j["step_s"] = tStep;
  j["message_s"] = msgMax;
  j["compute_only_s"] = tCompute;
  j["halo_bytes_sent_per_step"] = bytesPerStep;
  j["message_share"] = msgMax / tStep;                 // MPI messages / decomposed step
  j["step_difference_share"] = (tStep - tCompute) / tStep;  // messages + pack/unpack, within timing noise
  nlohmann::json pp = nlohmann::json::array();
  if (size >= 2) {
    const int planeMessage = 5 * nxy * nxy;  // doubles: 5 crossing directions of one plane
    for (int n = 1; n <= planeMessage; n *= 4) pp.push_back({{"bytes", n * 8}, {"seconds", pingPong(n, rank, 50)}});
    pp.push_back({{"bytes", planeMessage * 8}, {"seconds", pingPong(planeMessage, rank, 50)}});
  }
  j["ping_pong"] = pp;
  if (rank == 0) {
    std::printf("%s\n", j.dump(2).c_str());
    if (!out.empty()) std::ofstream(out) << j.dump(2) << "\n";
  }
  MPI_Finalize();
  return 0;
}
