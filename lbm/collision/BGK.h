#pragma once
// Single-relaxation-time collision (Bhatnagar, Gross & Krook 1954; Qian et al. 1992) with Guo forcing.
#include "lbm/collision/Stress.h"

namespace ballast::lbm {

template <class L>
struct BGK {
  static constexpr const char* name = "bgk";
  static constexpr bool needsStress = false;
  // S: the Guo source per direction, or null without a body force.
  void collide(double f[], const double feq[], const double S[], double tau, const Sym3&) const {
    const double omega = 1.0 / tau, keep = 1.0 - 0.5 * omega;
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) {
      double d = -omega * (f[q] - feq[q]);
      if (S) d += keep * S[q];
      f[q] += d;
    }
  }
};

}  // namespace ballast::lbm
