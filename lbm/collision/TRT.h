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

  void collide(double f[], const double feq[], const double S[], double tau, const Sym3&) const {
    const double wp = 1.0 / tau;
    const double wm = 1.0 / (0.5 + magic / (tau - 0.5));
    const double kp = 1.0 - 0.5 * wp, km = 1.0 - 0.5 * wm;
    double out[L::Q];
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) {
      const int o = L::opp[q];
      const double fp = 0.5 * (f[q] + f[o]), fm = 0.5 * (f[q] - f[o]);
      const double ep = 0.5 * (feq[q] + feq[o]), em = 0.5 * (feq[q] - feq[o]);
      const double sp = 0.5 * (S[q] + S[o]), sm = 0.5 * (S[q] - S[o]);
      out[q] = f[q] - wp * (fp - ep) - wm * (fm - em) + kp * sp + km * sm;
    }
#pragma GCC unroll 32
    for (int q = 0; q < L::Q; ++q) f[q] = out[q];
  }
};

}  // namespace ballast::lbm
