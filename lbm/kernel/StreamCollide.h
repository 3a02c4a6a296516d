#pragma once
// The fused stream-collide step, the hot loop of both routes. One pass over the block:
//   pull f_q(x) from in.incoming(q, x)   (walls, inlet, outlet and ghosts were filled beforehand)
//   moments rho, u (Guo-shifted), equilibrium, local relaxation time, collision, store f*_q(x)
//   in out.post(q, x). in and out are two layouts of one lattice (in place, the AA pattern) or
//   of two (a step that keeps its input); lbm/grid/PopulationView.h.
// Everything a scene does not enable is a template argument that compiles to nothing.
//
// Performance structure (measurements and the gain of each step: docs/performance.md):
//   - Each x-row is split into runs of consecutive Fluid cells (the flag is tested once per cell
//     while scanning, not inside the arithmetic); non-Fluid cells are never read or written.
//   - A run is processed by one loop over x (`GCC ivdep`, not `omp simd`: GCC 12 turns the per-cell
//     f[Q] into an "omp simd array" and then refuses to vectorise): the per-direction stream
//     pointers are pre-shifted by the layouts, so every load and store is unit-stride, and the whole
//     collision (cell(), inlined by flatten, q loops fully unrolled) vectorises across cells.
//     A power law vectorises too: closed forms on its cap and floor, a fixed number of branch-free
//     Newton steps with libmvec's pow between them (LocalRelaxation::attempt); the cells that did
//     not converge are collided again, scalar, after the loop, from a copy of their inputs (in
//     place, the loop has overwritten them). This needs the kernels compiled with
//     -fno-math-errno -fno-trapping-math (BALLAST_KERNEL_FLAGS).
//   - Each run is split where its cells start a cache line (a scalar head of at most a line, then
//     the vector loop); with the rows padded to whole lines (lbm/grid/Block.h) a step from the
//     Streamed layout then loads and stores whole lines in every direction, a step from Collided
//     in those without an x component.
//   - In place, cell x reads and writes the same Q slots and no other cell touches them
//     (PopulationView.h), so the iterations are independent, as ivdep promises.
//   - The moments, equilibria and collisions work on opposite pairs and leave out the terms of
//     zero velocity components at compile time (lbm/lattice/Lattice.h): about 300 instead of 560
//     AVX-512 instructions per 8 D3Q19 cells.
//   - Ordinary stores. Non-temporal stores through a line buffer were tried and were slower here
//     at every size and thread count (docs/performance.md).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lbm/collision/Stress.h"
#include "lbm/forcing/GuoForcing.h"
#include "lbm/grid/Block.h"
#include "lbm/grid/CellFlags.h"
#include "lbm/grid/PopulationView.h"
#include "lbm/lattice/Lattice.h"
#include "lbm/rheology/LocalRelaxation.h"

namespace ballast::lbm {

template <class L, class T, class Collision, class Relaxation, class Forcing>
struct StreamCollide {
  Collision collision;
  Relaxation relaxation;
  Forcing forcing;

  // Per-direction streams: cell i pulls in[q][i] and stores out[q][i].
  struct Streams {
    const T* in[L::Q];
    T* out[L::Q];
  };

  // shearRate: per-cell state (lattice units) when Relaxation::needsState, else unused (may be null).
  void operator()(const Block& b, const CellFlags& flags, const PopulationView<L, T>& in, const PopulationView<L, T>& out,
                  double* shearRate) const {
    Streams s;
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) {
      s.in[q] = in.incomingBase(q);
      s.out[q] = out.postBase(q);
    }
    const CellType* fl = flags.type.data();
    const int nx = b.size[0], ny = b.size[1], nz = b.size[2];
#pragma omp parallel
    {
      // Per thread: which cells of the current run a deferring relaxation has settled, and their
      // inputs (direction q of run cell k at q * nx + k).
      std::vector<std::int64_t> settled(Relaxation::needsState ? nx : 0);  // as wide as a double: the vector loop keeps one width
      std::vector<double> inputs(Relaxation::needsState ? std::size_t(L::Q) * nx : 0);
#pragma omp for collapse(2) schedule(static)
      for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y) {
          const std::size_t row = b.index(0, y, z);
          int x = 0;
          while (x < nx) {
            if (fl[row + x] != CellType::Fluid) {
              ++x;
              continue;
            }
            int e = x + 1;
            while (e < nx && fl[row + e] == CellType::Fluid) ++e;
            // Split the run where its cells start a cache line (a multiple of the rows' padding:
            // a line of doubles, half a line of floats; a whole row is never split). From there on
            // a step that reads and writes its own cell's slots (from Streamed) moves whole lines.
            constexpr int pad = Block::rowPad;
            const int head = std::min(e - x, int((pad - (row + x) % pad) % pad));
            if (head > 0) run(s, row + x, head, shearRate, settled.data(), inputs.data(), nx);
            if (x + head < e) run(s, row + x + head, e - x - head, shearRate, settled.data(), inputs.data(), nx);
            x = e;
          }
        }
    }
  }

  // Collide the populations f of cell i in place. With Deferring, a cell whose relaxation needs
  // iterations (a power law off its constant branches, LocalRelaxation::attempt) is collided with
  // a provisional tau and left for the caller to collide again without Deferring: the return value
  // says whether it is done, and its shear-rate state is left as it was.
  template <bool Deferring = false>
  bool cell(std::size_t i, double f[], double* shearRate) const {
    double rho, j[3];
    moments<L>(f, rho, j);
    double F[3], u[3];
    forcing.velocityAndForce(i, rho, j, u, F);
    const double ie = forcing.invEps(i);  // 1 (a constant) unless volume-averaged
    double feq[L::Q], S[L::Q];
    equilibria<L>(rho, u, ie, feq);
    if constexpr (Forcing::enabled) guoSources<L>(u, F, ie, S);
    Sym3 Pi;  // first-order stress, corrected for the Guo shift
    if constexpr (Collision::needsStress || Relaxation::shearDependent) {
      Pi = nonEquilibriumStress<L>(f, feq);
      if constexpr (Forcing::enabled) Pi = withForcingCorrection(Pi, u, F, ie);
    }
    double guess = 0.0;
    if constexpr (Relaxation::needsState) guess = shearRate[i];
    double P = 0.0;
    // The strain of the interstitial velocity u / eps sets the viscosity (ie = 1: plain fluid).
    if constexpr (Relaxation::shearDependent) P = shearMeasure(Pi, rho) * ie;
    Relaxed r;
    bool settled = true;
    if constexpr (Deferring) {
      const auto a = relaxation.attempt(P, guess, i);
      r = a.r, settled = a.settled;
    } else {
      r = relaxation.solve(P, guess, i);
    }
    if constexpr (Relaxation::needsState) shearRate[i] = settled ? r.gammaDot : guess;
    if constexpr (Relaxation::TurbulenceModel::observesFlow) relaxation.turbulence.observe(i, u, ie, r.gammaDot, r.tau);
    collision.collide(f, feq, Forcing::enabled ? S : nullptr, r.tau, Pi);
    if constexpr (Forcing::volumeAveraged) {
      const double m = forcing.massSource(i);
#pragma GCC unroll 32
      for (int q = 0; q < L::Q; ++q) f[q] += L::w[q] * m;
    }
    return settled;
  }

 private:
  // Cells [i, i + n) of one row, all Fluid. flatten: cell(), the collision and the relaxation must
  // be inlined into the loop for it to vectorise; the q loops are fully unrolled (GCC unroll) so
  // that the loop over cells is the vectorised one. A relaxation with an iterative solve (the
  // power law) is vectorised the same way: its loop has no branches (LocalRelaxation::attempt),
  // and the cells it defers (settled[k] = 0) are collided again one by one after it, from the
  // inputs the loop kept (inputs[q * stride + k]).
  [[gnu::flatten]] void run(const Streams& s, std::size_t i, int n, double* shearRate, std::int64_t* settled,
                            double* inputs, int stride) const {
    const T* in[L::Q];  // local copies, invariant in the loop
    T* out[L::Q];
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) in[q] = s.in[q] + i, out[q] = s.out[q] + i;
    // A local copy of the policies: the stores through out[] cannot alias it, so their parameters
    // (and the rates derived from a constant tau) stay in registers instead of being reloaded.
    const StreamCollide self = *this;
    constexpr bool deferring = Relaxation::needsState;
#pragma GCC ivdep
    for (int k = 0; k < n; ++k) {
      double f[L::Q];
#pragma GCC unroll 32
      for (int q = 0; q < L::Q; ++q) f[q] = in[q][k];
      if constexpr (deferring) {
#pragma GCC unroll 32
        for (int q = 0; q < L::Q; ++q) inputs[std::size_t(q) * stride + k] = f[q];
      }
      const bool done = self.template cell<deferring>(i + k, f, shearRate);
      if constexpr (deferring) settled[k] = done;
#pragma GCC unroll 32
      for (int q = 0; q < L::Q; ++q) out[q][k] = T(f[q]);
    }
    if constexpr (deferring) {
      for (int k = 0; k < n; ++k) {
        if (settled[k]) continue;
        double f[L::Q];
        for (int q = 0; q < L::Q; ++q) f[q] = inputs[std::size_t(q) * stride + k];
        self.cell(i + k, f, shearRate);
        for (int q = 0; q < L::Q; ++q) out[q][k] = T(f[q]);
      }
    }
  }
};

}  // namespace ballast::lbm
