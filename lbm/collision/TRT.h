#pragma once
// Two-relaxation-time collision (Ginzburg, Verhaeghe & d'Humieres 2008). The symmetric part relaxes
// with tau+ (viscosity), the antisymmetric part with tau- fixed by the magic parameter
// Lambda = (tau+ - 1/2)(tau- - 1/2); Lambda = 3/16 puts the bounce-back wall exactly half-way.
#include "lbm/collision/Stress.h"

namespace ballast::lbm {

template <class L>
struct TRT {
  static constexpr const char* name = "trt";
  static constexpr bool needsStress = false;
  double magic = 3.0 / 16.0;

  // S: the Guo source per direction, or null without a body force. Works on opposite pairs: the
  // even part (f_q + f_opp)/2 relaxes with tau+, the odd part (f_q - f_opp)/2 with tau-.
  void collide(double f[], const double feq[], const double S[], double tau, const Sym3&) const {
    const double wp = 1.0 / tau;
    const double wm = 1.0 / (0.5 + magic / (tau - 0.5));
    const double kp = 1.0 - 0.5 * wp, km = 1.0 - 0.5 * wm;
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) {
      const int o = L::opp[q];
      if (o < q) continue;
      if (o == q) {  // the rest population is even
        double d = -wp * (f[q] - feq[q]);
        if (S) d += kp * S[q];
        f[q] += d;
        continue;
      }
      double dp = -wp * 0.5 * ((f[q] + f[o]) - (feq[q] + feq[o]));
      double dm = -wm * 0.5 * ((f[q] - f[o]) - (feq[q] - feq[o]));
      if (S) {
        dp += kp * 0.5 * (S[q] + S[o]);
        dm += km * 0.5 * (S[q] - S[o]);
      }
      f[q] += dp + dm;
      f[o] += dp - dm;
    }
  }
};

}  // namespace ballast::lbm
