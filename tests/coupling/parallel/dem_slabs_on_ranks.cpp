// `mpirun -np N dem_slabs_on_ranks`: the DEM divided into N slabs along z, one per MPI rank
// (dem/parallel/DistributedWorld.h over coupling/parallel/StoneSlabsOverPlanes.h and
// lbm/parallel/MpiPlaneExchange.h), against one World holding every stone, run by rank 0.
// Reference: that World, exactly (the argument is in tests/dem/parallel/test_distributed_world.cpp,
// which checks the same with threads): after 1500 steps every stone is owned by one rank, and its
// position, velocity and spin are bit-identical; the outlet log, the started collisions and the
// stones that moved add up over the ranks; joined into one World (dem::joinSlabs over
// MpiPlaneExchange::gatherOverBlocks), they are that World. Scenes: the stirred bed (stones crossing the faces in
// a bed, five pushed out through the outlet) and the sticking pairs (Mindlin springs that must
// move with their stones). Exit status 0 when both hold.
#include "../../dem/parallel/SlabScenes.h"

#include "coupling/parallel/StoneSlabsOverPlanes.h"
#include "dem/parallel/DistributedWorld.h"
#include "lbm/parallel/MpiPlaneExchange.h"

#include <mpi.h>

#include <cstdio>
#include <memory>

namespace {

using namespace ballast;

constexpr int kSteps = 1500;
constexpr int kValues = 9;  // per stone: position, velocity, spin

// 0 when every check holds on rank 0 (printed), 1 otherwise. `moves`: the stones that must move
// between ranks, as a function of the rank count (0: at least one per face).
int check(const char* name, dem::World (*scene)(), double zTop, int (*moves)(int ranks),
          const std::shared_ptr<lbm::MpiPlaneExchange>& planes) {
  const int rank = planes->rank(), ranks = planes->blockCount();
  const double h = zTop / ranks;  // equal slabs over the bed
  dem::World mine = scene();
  dem::DistributedWorld slab(mine, {rank * h, (rank + 1) * h}, 0.025, std::make_shared<coupling::StoneSlabsOverPlanes>(planes));
  for (int s = 0; s < kSteps; ++s) slab.step(dem::test::kDt);

  dem::World whole = scene();
  const std::size_t n = std::size_t(whole.particles().id.back()) + 1;  // ids 0 .. n-1, as inserted
  // -0.0 where this rank holds nothing: x + (-0.0) = x for every x, signed zeros included.
  std::vector<double> state(kValues * n, -0.0), owners(n, 0.0);
  const dem::Particles& p = mine.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (mine.isGhost(i)) continue;
    const auto id = std::size_t(p.id[i]);
    owners[id] += 1.0;
    for (int a = 0; a < 3; ++a) {
      state[kValues * id + a] = p.position[i][a];
      state[kValues * id + 3 + a] = p.velocity[i][a];
      state[kValues * id + 6 + a] = p.angularVelocity[i][a];
    }
  }
  planes->sumOverBlocks(state);  // one rank holds each stone: x + 0 is exact
  planes->sumOverBlocks(owners);
  const double removed = planes->sumOverBlocks(double(mine.removal().log.size()));
  const double collisions = planes->sumOverBlocks(double(mine.collisions().total));
  const double moved = planes->sumOverBlocks(double(slab.traffic().moved));
  const double records = planes->sumOverBlocks(double(slab.traffic().contactRecords));
  // The slabs joined into one World again over MPI (dem::joinSlabs of every rank's piece).
  dem::World joined = scene();
  dem::joinSlabs(joined, planes->gatherOverBlocks(slab.ownedPiece(true)));
  if (rank != 0) return 0;

  for (int s = 0; s < kSteps; ++s) whole.step(dem::test::kDt);
  int bad = 0;
  const dem::Particles& q = whole.particles();
  std::vector<char> present(n, 0);
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto id = std::size_t(q.id[i]);
    present[id] = 1;
    bool same = owners[id] == 1.0;
    for (int a = 0; a < 3; ++a)
      same = same && state[kValues * id + a] == q.position[i][a] && state[kValues * id + 3 + a] == q.velocity[i][a] &&
             state[kValues * id + 6 + a] == q.angularVelocity[i][a];
    if (!same && bad++ < 5)
      std::printf("%s: stone %zu owned by %g ranks, z %.17g against %.17g in one World\n", name, id, owners[id],
                  state[kValues * id + 2], q.position[i][2]);
  }
  for (std::size_t id = 0; id < n; ++id)
    if (!present[id] && owners[id] != 0.0 && bad++ < 5) std::printf("%s: stone %zu left one World but not the slabs\n", name, id);
  if (removed != double(whole.removal().log.size()) || collisions != double(whole.collisions().total)) {
    std::printf("%s: outlet log %g, collisions %g over the ranks against %zu, %llu in one World\n", name, removed, collisions,
                whole.removal().log.size(), static_cast<unsigned long long>(whole.collisions().total));
    ++bad;
  }
  const dem::Particles& j = joined.particles();
  const bool joinedSame = j.id == q.id && j.position == q.position && j.velocity == q.velocity &&
                          j.angularVelocity == q.angularVelocity && j.force == q.force &&
                          j.contactCount == q.contactCount && joined.touchingStoneContacts().size() ==
                          whole.touchingStoneContacts().size() && joined.removal().log.size() == whole.removal().log.size() &&
                          joined.collisions().total == whole.collisions().total;
  if (!joinedSame) {
    std::printf("%s: the slabs joined over the ranks differ from one World\n", name);
    ++bad;
  }
  const int expected = moves(ranks);
  if (expected > 0 ? moved != expected || records != expected : moved < ranks - 1 || records < ranks - 1) {
    std::printf("%s: %g stones and %g contacts moved between ranks, expected %s%d of each\n", name, moved, records,
                expected > 0 ? "" : "at least ", expected > 0 ? expected : ranks - 1);
    ++bad;
  }
  std::printf("%s on %d ranks: %zu stones %s one World after %d steps; %g moved between ranks with %g contacts\n", name,
              ranks, q.size(), bad ? "DIFFER from" : "bit-identical to", kSteps, moved, records);
  return bad ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int ranks = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int failed = 0;
  {
    const auto planes = std::make_shared<lbm::MpiPlaneExchange>(MPI_COMM_WORLD, std::array<int, 3>{1, 1, ranks},
                                                                std::array<bool, 3>{false, false, false});
    // The stirred bed: at least one stone per face. The sticking pairs: all four stones cross
    // every face, each with its partner's contact.
    failed += check("stirred bed", dem::test::stirredBed, 0.09, [](int) { return 0; }, planes);
    failed += check("sticking pairs", dem::test::stickingPairs, 0.09, [](int r) { return 4 * (r - 1); }, planes);
    failed = int(planes->maxOverBlocks(double(failed)));
  }
  MPI_Finalize();
  return failed ? 1 : 0;
}
