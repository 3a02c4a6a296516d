#pragma once
// The fused stream-collide step, the hot loop of both routes. One pass over the block:
//   pull f_q(x) = src_q(x - c_q)   (walls, inlet, outlet and ghosts were filled beforehand)
//   moments rho, u (Guo-shifted), equilibrium, local relaxation time, collision, store in dst.
// Everything a scene does not enable is a template argument that compiles to nothing.
//
// Performance structure (measurements and the gain of each step: docs/performance.md):
//   - Each x-row is split into runs of consecutive Fluid cells (the flag is tested once per cell
//     while scanning, not inside the arithmetic); non-Fluid cells are never read or written.
//   - A run is processed by one loop over x (`GCC ivdep`, not `omp simd`: GCC 12 turns the per-cell
//     f[Q] into an "omp simd array" and then refuses to vectorise): the per-direction source
//     pointers are pre-shifted by -c_q, so every load and store is unit-stride, and the whole
//     collision (cell(), inlined by flatten, q loops fully unrolled) vectorises across cells.
//     Power law (Newton solve) and Smagorinsky (std::sqrt with errno) are control flow the
//     vectoriser refuses: they run the same loop scalar.
//   - Stores of whole 64-byte lines are non-temporal (streaming) stores when the destination
//     directions are line-aligned relative to each other (PdfField pads them so): this avoids the
//     write-allocate read, i.e. Q*sizeof(T) of the 3Q*sizeof(T) bytes an ordinary store moves per
//     cell. The collided values go through a small per-thread line buffer for that. The partial
//     lines at both ends of a run use ordinary stores.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "lbm/collision/Stress.h"
#include "lbm/forcing/GuoForcing.h"
#include "lbm/grid/Block.h"
#include "lbm/grid/CellFlags.h"
#include "lbm/grid/PdfField.h"
#include "lbm/lattice/Lattice.h"
#include "lbm/rheology/LocalRelaxation.h"

#ifndef BALLAST_LBM_NONTEMPORAL
#define BALLAST_LBM_NONTEMPORAL 1
#endif

namespace ballast::lbm {

template <class L>
struct Offsets {
  std::ptrdiff_t d[L::Q];
  explicit Offsets(const Block& b) {
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) d[q] = b.offset(L::c[q]);
  }
};

namespace detail {

// Copies one 64-byte line from src to dst with a non-temporal store; both 64-byte aligned.
inline void streamLine(void* dst, const void* src) {
#if defined(__AVX512F__)
  _mm512_stream_si512(static_cast<__m512i*>(dst), _mm512_load_si512(src));
#elif defined(__AVX__)
  auto* d = static_cast<__m256i*>(dst);
  const auto* s = static_cast<const __m256i*>(src);
  _mm256_stream_si256(d, _mm256_load_si256(s));
  _mm256_stream_si256(d + 1, _mm256_load_si256(s + 1));
#elif defined(__SSE2__)
  auto* d = static_cast<__m128i*>(dst);
  const auto* s = static_cast<const __m128i*>(src);
  for (int k = 0; k < 4; ++k) _mm_stream_si128(d + k, _mm_load_si128(s + k));
#else
  std::memcpy(dst, src, 64);
#endif
}

// Streaming stores are on unless the environment sets BALLAST_LBM_NO_NT=1 (read once per step, so
// bench_lbm can compare both in one run).
inline bool nonTemporalAllowed() {
  const char* e = std::getenv("BALLAST_LBM_NO_NT");
  return !(e && e[0] == '1');
}

inline void storeFence() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

}  // namespace detail

template <class L, class T, class Collision, class Relaxation, class Forcing>
struct StreamCollide {
  Collision collision;
  Relaxation relaxation;
  Forcing forcing;

  static constexpr bool nonTemporal = BALLAST_LBM_NONTEMPORAL != 0;
  static constexpr int lineCells = int(64 / sizeof(T));  // values of one direction per cache line
  static constexpr int chunk = 4 * lineCells;            // cells per buffered streaming chunk

  // Per-direction streams: in[q] already shifted by -c_q, so cell i pulls in[q][i].
  struct Streams {
    const T* in[L::Q];
    T* out[L::Q];
  };

  // shearRate: per-cell state (lattice units) when Relaxation::needsState, else unused (may be null).
  void operator()(const Block& b, const CellFlags& flags, const PdfField<L, T>& src, PdfField<L, T>& dst,
                  double* shearRate) const {
    const Offsets<L> off(b);
    Streams s;
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) {
      s.in[q] = src.direction(q) - off.d[q];
      s.out[q] = dst.direction(q);
    }
    // Streaming stores need every destination direction at the same offset within a line.
    bool stream = nonTemporal && detail::nonTemporalAllowed() && reinterpret_cast<std::uintptr_t>(s.out[0]) % 64 == 0;
    for (int q = 1; q < L::Q; ++q) stream = stream && (s.out[q] - s.out[0]) % lineCells == 0;
    const CellType* fl = flags.type.data();
    const int nx = b.size[0], ny = b.size[1], nz = b.size[2];
#pragma omp parallel
    {
#pragma omp for collapse(2) schedule(static) nowait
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
            if (stream) streamedRun(s, row + x, e - x, shearRate);
            else cells(s, row + x, e - x, shearRate);
            x = e;
          }
        }
      if (stream) detail::storeFence();
    }
  }

  // Collide the populations f of cell i in place.
  void cell(std::size_t i, double f[], double* shearRate) const {
    double rho = 0.0, j[3] = {0.0, 0.0, 0.0};
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) {
      rho += f[q];
      j[0] += L::c[q][0] * f[q];
      j[1] += L::c[q][1] * f[q];
      j[2] += L::c[q][2] * f[q];
    }
    double F[3], u[3];
    forcing.velocityAndForce(i, rho, j, u, F);
    const double ie = forcing.invEps(i);  // 1 (a constant) unless volume-averaged
    double feq[L::Q], S[L::Q];
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) {
      feq[q] = equilibrium<L>(q, rho, u[0], u[1], u[2], ie);
      S[q] = Forcing::enabled ? guoSource<L>(q, u, F, ie) : 0.0;
    }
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
    const Relaxed r = relaxation.solve(P, guess, i);
    if constexpr (Relaxation::needsState) shearRate[i] = r.gammaDot;
    if constexpr (Relaxation::TurbulenceModel::observesFlow) relaxation.turbulence.observe(i, u, ie, r.gammaDot, r.tau);
    collision.collide(f, feq, S, r.tau, Pi);
    if constexpr (Forcing::volumeAveraged) {
      const double m = forcing.massSource(i);
#pragma GCC unroll 32
      for (int q = 0; q < L::Q; ++q) f[q] += L::w[q] * m;
    }
  }

 private:
  // Cells [i, i + n) of one row, all Fluid, ordinary stores to dst[q][0 .. n). flatten: cell(),
  // the collision and the relaxation must be inlined into the simd loop for it to vectorise; the
  // q loops are fully unrolled (GCC unroll) so that the loop over cells is the vectorised one.
  [[gnu::flatten]] void collideInto(const Streams& s, std::size_t i, int n, T* const* dst,
                                    double* shearRate) const {
    const T* in[L::Q];  // local copies, invariant in the loop
    T* out[L::Q];
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) in[q] = s.in[q] + i, out[q] = dst[q];
#pragma GCC ivdep
    for (int k = 0; k < n; ++k) {
      double f[L::Q];
#pragma GCC unroll 32
      for (int q = 0; q < L::Q; ++q) f[q] = in[q][k];
      cell(i + k, f, shearRate);
#pragma GCC unroll 32
      for (int q = 0; q < L::Q; ++q) out[q][k] = T(f[q]);
    }
  }

  // Into the destination lattice itself.
  void cells(const Streams& s, std::size_t i, int n, double* shearRate) const {
    T* dst[L::Q];
    for (int q = 0; q < L::Q; ++q) dst[q] = s.out[q] + i;
    collideInto(s, i, n, dst, shearRate);
  }

  // Into the L1-resident buffer (m <= chunk).
  void collideToBuffer(const Streams& s, std::size_t i, int m, T (*buf)[chunk], double* shearRate) const {
    T* dst[L::Q];
    for (int q = 0; q < L::Q; ++q) dst[q] = buf[q];
    collideInto(s, i, m, dst, shearRate);
  }

  // The same as cells(), with the whole destination lines written by streaming stores.
  void streamedRun(const Streams& s, std::size_t i, int n, double* shearRate) const {
    const int mis = int((reinterpret_cast<std::uintptr_t>(s.out[0] + i) / sizeof(T)) % lineCells);
    const int head = mis == 0 ? 0 : (lineCells - mis < n ? lineCells - mis : n);
    cells(s, i, head, shearRate);
    i += head;
    n -= head;
    alignas(64) T buf[L::Q][chunk];
    while (n >= lineCells) {
      const int m = n >= chunk ? chunk : n / lineCells * lineCells;
      collideToBuffer(s, i, m, buf, shearRate);
      for (int q = 0; q < L::Q; ++q)
        for (int k = 0; k < m; k += lineCells) detail::streamLine(s.out[q] + i + k, &buf[q][k]);
      i += m;
      n -= m;
    }
    cells(s, i, n, shearRate);
  }
};

}  // namespace ballast::lbm
