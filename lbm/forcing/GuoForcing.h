#pragma once
// Body force on the fluid by Guo, Zheng & Shi (2002): the velocity is shifted by F/(2 rho) and each
// collision adds (1 - omega/2) S_q with S_q = w_q [ (c_q - u)/cs2 + (c_q.u) c_q / cs2^2 ] . F.
#include <cstddef>

#include "lbm/lattice/Lattice.h"

namespace ballast::lbm {

// Each policy gives, for cell i with density rho and momentum j (sum c f), the velocity u the
// collision uses (Guo: u = (j + F/2) / rho) and the force density F of the Guo source. Policies
// for the volume-averaged fluid also give 1/eps and a mass source per cell; the others have
// eps = 1 and no source, as compile-time constants.
struct NoForce {
  static constexpr bool enabled = false;
  static constexpr bool volumeAveraged = false;
  void velocityAndForce(std::size_t, double rho, const double j[3], double u[3], double F[3]) const {
    const double inv = 1.0 / rho;  // one division per cell, not three
    for (int a = 0; a < 3; ++a) u[a] = j[a] * inv, F[a] = 0.0;
  }
  static constexpr double invEps(std::size_t) { return 1.0; }
  static constexpr double massSource(std::size_t) { return 0.0; }
};

// The same force density in every cell (a pressure gradient driving a periodic channel, say).
struct UniformForce {
  static constexpr bool enabled = true;
  static constexpr bool volumeAveraged = false;
  double value[3] = {0.0, 0.0, 0.0};
  void velocityAndForce(std::size_t, double rho, const double j[3], double u[3], double F[3]) const {
    const double inv = 1.0 / rho;
    for (int a = 0; a < 3; ++a) F[a] = value[a], u[a] = (j[a] + 0.5 * F[a]) * inv;
  }
  static constexpr double invEps(std::size_t) { return 1.0; }
  static constexpr double massSource(std::size_t) { return 0.0; }
};

// The volume-averaged fluid of the unresolved route (paper Eqs. 3-4), after Guo & Zhao (2002):
// the populations carry the density rho (pressure p = cs2 rho) and the superficial momentum
// rho v, v = eps u; the equilibrium and the Guo source carry 1/eps in their quadratic terms, so
// the lattice solves d(rho v)/dt + div(rho v v / eps) = -grad p + viscous + F. The coupling
// writes per cell
//   eps       the fluid volume fraction;
//   source    explicit force density: the stones' lifts and the deferred drag correction
//             (Eq. 5), and (1 - eps) grad p, the part of -grad p that Eq. 4's -eps grad p lacks;
//   beta, ub  the stones' drag -beta (u - ub) on the interstitial velocity u = v / eps, with
//             beta = sum of the stones' drag coefficients spread over the cell and ub their
//             beta-weighted velocity. It is implicit through the Guo half-force shift (Guo &
//             Zhao's treatment of the Darcy term): v = (j + F/2 + beta ub/2) / (rho + beta/(2 eps)),
//             which stays stable when the fluid's drag response time eps rho / beta is shorter
//             than a step (dense beds in viscous slurry);
//   mass      -rho0 d(eps)/dt per step: the fluid a moving stone displaces (Eq. 3 with rho
//             constant: d(eps)/dt + div v = 0), added as w_q * mass after the collision.
struct VolumeAveragedForce {
  static constexpr bool enabled = true;
  static constexpr bool volumeAveraged = true;
  const double* source[3] = {nullptr, nullptr, nullptr};
  const double* beta = nullptr;
  const double* ub[3] = {nullptr, nullptr, nullptr};
  const double* eps = nullptr;
  const double* mass = nullptr;
  double uniform[3] = {0.0, 0.0, 0.0};
  void velocityAndForce(std::size_t i, double rho, const double j[3], double u[3], double F[3]) const {
    const double b = beta[i], ie = 1.0 / eps[i];
    const double inv = 1.0 / (rho + 0.5 * b * ie);
    for (int a = 0; a < 3; ++a) {
      const double explicitF = uniform[a] + source[a][i];
      u[a] = (j[a] + 0.5 * (explicitF + b * ub[a][i])) * inv;
      F[a] = explicitF - b * (u[a] * ie - ub[a][i]);
    }
  }
  double invEps(std::size_t i) const { return 1.0 / eps[i]; }
  double massSource(std::size_t i) const { return mass[i]; }
};

// S_q = w_q [3 c_q.F + (9 (c_q.u)(c_q.F) - 3 u.F) / eps] for every q, filled pairwise: the
// bracket's second part is even in c_q, the first odd.
template <class L>
inline void guoSources(const double u[3], const double F[3], double invEps, double S[]) {
  const double uF = u[0] * F[0] + u[1] * F[1] + u[2] * F[2];
#pragma GCC unroll 32
  for (int q = 0; q < L::Q; ++q) {
    const int o = L::opp[q];
    if (o < q) continue;
    if (o == q) {
      S[q] = L::w[q] * invEps * -3.0 * uF;
      continue;
    }
    const double cF = cDot<L>(q, F);
    const double even = L::w[q] * invEps * (9.0 * cDot<L>(q, u) * cF - 3.0 * uF), odd = L::w[q] * 3.0 * cF;
    S[q] = even + odd;
    S[o] = even - odd;
  }
}

}  // namespace ballast::lbm
