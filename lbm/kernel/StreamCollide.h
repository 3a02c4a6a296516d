#pragma once
// The fused stream-collide step, the hot loop of both routes. One pass over the block:
//   pull f_q(x) = src_q(x - c_q)   (walls, inlet, outlet and ghosts were filled beforehand)
//   moments rho, u (Guo-shifted), equilibrium, local relaxation time, collision, store in dst.
// Everything a scene does not enable is a template argument that compiles to nothing.
#include <cstddef>

#include "lbm/collision/Stress.h"
#include "lbm/forcing/GuoForcing.h"
#include "lbm/grid/Block.h"
#include "lbm/grid/CellFlags.h"
#include "lbm/grid/PdfField.h"
#include "lbm/lattice/Lattice.h"
#include "lbm/rheology/LocalRelaxation.h"

namespace ballast::lbm {

template <class L>
struct Offsets {
  std::ptrdiff_t d[L::Q];
  explicit Offsets(const Block& b) {
    for (int q = 0; q < L::Q; ++q) d[q] = b.offset(L::c[q]);
  }
};

template <class L, class T, class Collision, class Relaxation, class Forcing>
struct StreamCollide {
  Collision collision;
  Relaxation relaxation;
  Forcing forcing;

  // shearRate: per-cell state (lattice units) when Relaxation::needsState, else unused (may be null).
  void operator()(const Block& b, const CellFlags& flags, const PdfField<L, T>& src, PdfField<L, T>& dst,
                  double* shearRate) const {
    const Offsets<L> off(b);
    const T* in[L::Q];
    T* out[L::Q];
    for (int q = 0; q < L::Q; ++q) {
      in[q] = src.direction(q);
      out[q] = dst.direction(q);
    }
#pragma omp parallel for collapse(2) schedule(static)
    for (int z = 0; z < b.size[2]; ++z)
      for (int y = 0; y < b.size[1]; ++y) {
        const std::size_t row = b.index(0, y, z);
        for (int x = 0; x < b.size[0]; ++x) {
          const std::size_t i = row + x;
          if (flags[i] != CellType::Fluid) continue;
          double f[L::Q];
          for (int q = 0; q < L::Q; ++q) f[q] = in[q][i - off.d[q]];
          cell(i, f, shearRate);
          for (int q = 0; q < L::Q; ++q) out[q][i] = T(f[q]);
        }
      }
  }

  // Collide the populations f of cell i in place.
  void cell(std::size_t i, double f[], double* shearRate) const {
    double rho = 0.0, j[3] = {0.0, 0.0, 0.0};
    for (int q = 0; q < L::Q; ++q) {
      rho += f[q];
      j[0] += L::c[q][0] * f[q];
      j[1] += L::c[q][1] * f[q];
      j[2] += L::c[q][2] * f[q];
    }
    double F[3];
    forcing.at(i, F);
    const double inv = 1.0 / rho;
    const double u[3] = {(j[0] + 0.5 * F[0]) * inv, (j[1] + 0.5 * F[1]) * inv, (j[2] + 0.5 * F[2]) * inv};
    double feq[L::Q], S[L::Q];
    for (int q = 0; q < L::Q; ++q) {
      feq[q] = equilibrium<L>(q, rho, u[0], u[1], u[2]);
      S[q] = Forcing::enabled ? guoSource<L>(q, u, F) : 0.0;
    }
    Sym3 Pi;  // first-order stress, corrected for the Guo shift
    if constexpr (Collision::needsStress || Relaxation::shearDependent) {
      Pi = nonEquilibriumStress<L>(f, feq);
      if constexpr (Forcing::enabled) Pi = withForcingCorrection(Pi, u, F);
    }
    double guess = 0.0;
    if constexpr (Relaxation::needsState) guess = shearRate[i];
    double P = 0.0;
    if constexpr (Relaxation::shearDependent) P = shearMeasure(Pi, rho);
    const Relaxed r = relaxation.solve(P, guess);
    if constexpr (Relaxation::needsState) shearRate[i] = r.gammaDot;
    collision.collide(f, feq, S, r.tau, Pi);
  }
};

}  // namespace ballast::lbm
