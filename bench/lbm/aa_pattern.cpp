// aa_pattern: does in-place streaming beat the two-lattice kernel on this machine (issue 7)?
//
// The AA pattern (Bailey, Myre, Walsh, Lilja & Saar 2009, "Accelerating lattice Boltzmann fluid
// flow simulations using graphics processors", ICPP; Wittmann et al. 2013, Comput. Math. Appl.
// 65) keeps one lattice and alternates two steps:
//   even: cell x reads its own slots, f_q = F[q](x), collides, and writes f*_q into F[opp q](x);
//   odd:  cell x reads f_q = F[opp q](x - c_q), collides, and writes f*_q into F[q](x + c_q).
// Every slot a cell reads is one it writes, so no second lattice and no write-allocate: a D3Q19
// double update moves 2 Q 8 = 304 B instead of the two-lattice kernel's 3 Q 8 + 1 = 457 B.
//
// Both kernels here run the same collision, StreamCollide::cell (lbm/kernel/StreamCollide.h), on
// a periodic box of Newtonian TRT D3Q19 double (the benchmark case), in one run: the
// two-lattice step as Fluid::step does it (periodic ghosts from lbm/grid/Halo.h, stream-collide,
// swap) and the AA pair with its periodic ghosts (before the odd step the slots it reads in the
// ghost layer come from their periodic images, after it the slots it wrote there go back to
// them). The streaming only copies, so after every even number of steps the two states must be
// equal bit for bit; the run checks that and fails otherwise.
// MLUPS are best of --reps repetitions; the roofline is the ordinary-store copy bandwidth
// measured in the same run (Bandwidth.h, shared with bench_lbm: 24 B per element with the
// write-allocate).
//
// Usage: aa_pattern [--size N] [--steps S] [--reps R] [--threads 1,2]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "Bandwidth.h"
#include "lbm/collision/TRT.h"
#include "lbm/grid/Halo.h"
#include "lbm/grid/PlaneExchange.h"
#include "lbm/kernel/StreamCollide.h"
#include "lbm/lattice/D3Q19.h"
#include "lbm/rheology/LocalRelaxation.h"
#include "lbm/rheology/NewtonianViscosity.h"
#include "lbm/turbulence/Smagorinsky.h"

using namespace ballast::lbm;

namespace {

using L = D3Q19;
using Field = PdfField<L, double>;
using Kernel = StreamCollide<L, double, TRT<L>, LocalRelaxation<NewtonianViscosity, NoTurbulence>, NoForce>;
using Clock = std::chrono::steady_clock;

// The box's periodic image of a cell of the padded block.
std::size_t wrap(const Block& b, int x, int y, int z) {
  auto w = [](int v, int n) { return (v % n + n) % n; };
  return b.index(w(x, b.size[0]), w(y, b.size[1]), w(z, b.size[2]));
}

// Every ghost cell once, planes in parallel (each ghost writes only itself or only its image).
template <class Fn>
void forEachGhostCell(const Block& b, Fn&& fn) {
  const int nx = b.size[0], ny = b.size[1], nz = b.size[2];
#pragma omp parallel for schedule(static)
  for (int z = -1; z <= nz; ++z)
    for (int y = -1; y <= ny; ++y) {
      const bool wholeRow = z < 0 || z == nz || y < 0 || y == ny;
      for (int x = -1; x <= nx; x += wholeRow ? 1 : nx + 1) fn(x, y, z);
    }
}

// One row of Fluid cells through per-direction pointers, as StreamCollide::run does.
[[gnu::flatten]] void collideRow(const Kernel& k, const double* const* in, double* const* out, std::size_t i, int n) {
  const double* src[L::Q];
  double* dst[L::Q];
#pragma GCC unroll 32
  for (int q = 0; q < L::Q; ++q) src[q] = in[q] + i, dst[q] = out[q] + i;
  const Kernel self = k;
#pragma GCC ivdep
  for (int c = 0; c < n; ++c) {
    double f[L::Q];
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) f[q] = src[q][c];
    self.cell(i + c, f, nullptr);
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) dst[q][c] = f[q];
  }
}

class AAPattern {
 public:
  AAPattern(const Block& b, const Kernel& k) : b_(b), k_(k), f_(b) {}
  Field& field() { return f_; }

  void evenStep() {  // local: F[q](x) in, F[opp q](x) out
    const double* in[L::Q];
    double* out[L::Q];
    for (int q = 0; q < L::Q; ++q) in[q] = f_.direction(q), out[q] = f_.direction(L::opp[q]);
    sweep(in, out);
  }
  void oddStep() {  // F[opp q](x - c_q) in, F[q](x + c_q) out
    const Offsets<L> off(b_);
    pullGhosts();
    const double* in[L::Q];
    double* out[L::Q];
    for (int q = 0; q < L::Q; ++q) in[q] = f_.direction(L::opp[q]) - off.d[q], out[q] = f_.direction(q) + off.d[q];
    sweep(in, out);
    pushGhosts();
  }

 private:
  void sweep(const double* const* in, double* const* out) {
    const int nx = b_.size[0], ny = b_.size[1], nz = b_.size[2];
#pragma omp parallel for collapse(2) schedule(static)
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y) collideRow(k_, in, out, b_.index(0, y, z), nx);
  }
  // The odd step reads F[opp q](g) at ghost g = x - c_q for interior x: from g's image.
  void pullGhosts() {
    forEachGhostCell(b_, [&](int x, int y, int z) {
      const std::size_t g = b_.index(x, y, z), w = wrap(b_, x, y, z);
      for (int q = 1; q < L::Q; ++q)
        if (b_.isInterior(x + L::c[q][0], y + L::c[q][1], z + L::c[q][2])) f_(L::opp[q], g) = f_(L::opp[q], w);
    });
  }
  // It wrote F[q](g) at ghost g = x + c_q for interior x: to g's image.
  void pushGhosts() {
    forEachGhostCell(b_, [&](int x, int y, int z) {
      const std::size_t g = b_.index(x, y, z), w = wrap(b_, x, y, z);
      for (int q = 1; q < L::Q; ++q)
        if (b_.isInterior(x - L::c[q][0], y - L::c[q][1], z - L::c[q][2])) f_(q, w) = f_(q, g);
    });
  }

  Block b_;
  Kernel k_;
  Field f_;
};

class TwoLattice {
 public:
  TwoLattice(const Block& b, const Kernel& k) : b_(b), k_(k), flags_(b, CellType::Ghost), src_(b), dst_(b), halo_({true, true, true}) {
    for (int z = 0; z < b.size[2]; ++z)
      for (int y = 0; y < b.size[1]; ++y)
        for (int x = 0; x < b.size[0]; ++x) flags_[b.index(x, y, z)] = CellType::Fluid;
  }
  Field& source() { return src_; }
  void fillGhosts() { exchangePopulations(b_, halo_, src_, buffers_); }
  void step() {
    fillGhosts();
    k_(b_, flags_, src_, dst_, nullptr);
    std::swap(src_, dst_);
  }

 private:
  Block b_;
  Kernel k_;
  CellFlags flags_;
  Field src_, dst_;
  PeriodicSelf halo_;
  HaloBuffers buffers_;
};

// A shear wave and a density wave, equilibrium populations (post-collision state of step 0).
void initialize(const Block& b, Field& f) {
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const double k = 2.0 * M_PI / b.size[1];
        const double u[3] = {0.05 * std::sin(k * y), 0.02 * std::cos(k * z), 0.0};
        double feq[L::Q];
        equilibria<L>(1.0 + 0.01 * std::sin(k * x), u, 1.0, feq);
        for (int q = 0; q < L::Q; ++q) f(q, b.index(x, y, z)) = feq[q];
      }
}

// The AA lattice at an even step holds the pre-collision populations in place: what the
// two-lattice kernel pulls, F[q](x) = src[q](x - c_q).
void pulledState(const Block& b, TwoLattice& tl, Field& out) {
  tl.fillGhosts();
  const Offsets<L> off(b);
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z);
        for (int q = 0; q < L::Q; ++q) out(q, i) = tl.source()(q, i - off.d[q]);
      }
}

long differingCells(const Block& b, TwoLattice& tl, AAPattern& aa) {
  Field pulled(b);
  pulledState(b, tl, pulled);
  long n = 0;
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z);
        bool same = true;
        for (int q = 0; q < L::Q; ++q) same = same && std::memcmp(&pulled(q, i), &aa.field()(q, i), sizeof(double)) == 0;
        n += !same;
      }
  return n;
}

template <class Step>
double bestMlups(long cells, int steps, int reps, Step&& step) {
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    for (int s = 0; s < steps; ++s) step();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return double(cells) * steps / best / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  int size = 128, steps = 10, reps = 3;
  std::vector<int> threads{1, 2};
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++a];
    };
    if (arg == "--size") size = std::stoi(value());
    else if (arg == "--steps") steps = std::stoi(value());
    else if (arg == "--reps") reps = std::stoi(value());
    else if (arg == "--threads") {
      threads.clear();
      std::stringstream s(value());
      for (std::string t; std::getline(s, t, ',');) threads.push_back(std::stoi(t));
    } else {
      std::fprintf(stderr, "unknown option %s (allowed: --size N, --steps S (even), --reps R, --threads 1,2)\n", arg.c_str());
      return 2;
    }
  }
  if (size < 4 || steps < 2 || steps % 2 != 0 || reps < 1) {
    std::fprintf(stderr, "--size %d (allowed >= 4), --steps %d (allowed even, >= 2), --reps %d (allowed >= 1)\n", size, steps, reps);
    return 2;
  }
  const Block b({size, size, size});
  const Kernel kernel{TRT<L>{3.0 / 16.0}, {NewtonianViscosity{0.02}, {}}, NoForce{}};
  const long cells = long(b.interiorCount());
  constexpr double bytesTwoLattice = 3.0 * L::Q * 8 + 1, bytesAA = 2.0 * L::Q * 8;
  std::printf("periodic %d^3, TRT D3Q19 double, Newtonian nu 0.02; best of %d x %d steps\n", size, reps, steps);
  std::printf("threads | copy GB/s (+WA) | two-lattice MLUPS | of roofline (457 B) | AA MLUPS | of roofline (304 B) | AA / two-lattice\n");
  int failures = 0;
  for (int t : threads) {
    omp_set_num_threads(t);
    const double bw = ballast::bench::measureBandwidth(t, std::size_t(256) << 20, reps + 2).roofline() * 1e9;
    TwoLattice tl(b, kernel);
    AAPattern aa(b, kernel);
    initialize(b, tl.source());
    pulledState(b, tl, aa.field());
    const double mTL = bestMlups(cells, steps, reps, [&] { tl.step(); });
    bool even = true;
    const double mAA = bestMlups(cells, steps, reps, [&] {
      if (even) aa.evenStep();
      else aa.oddStep();
      even = !even;
    });
    const long differ = differingCells(b, tl, aa);  // both ran reps * steps steps
    failures += differ != 0;
    std::printf("%7d | %15.1f | %17.1f | %18.1f %% | %8.1f | %18.1f %% | %.2f%s\n", t, bw / 1e9, mTL,
                100.0 * mTL * 1e6 * bytesTwoLattice / bw, mAA, 100.0 * mAA * 1e6 * bytesAA / bw, mAA / mTL,
                differ ? "   STATES DIFFER" : "");
    if (differ) std::printf("        %ld of %ld cells differ from the two-lattice state in some bit\n", differ, cells);
  }
  if (failures == 0) std::printf("AA and two-lattice states equal bit for bit after every run\n");
  return failures == 0 ? 0 : 1;
}
