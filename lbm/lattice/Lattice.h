#pragma once
// Velocity sets used by every kernel. A lattice is a struct with constexpr members:
//   D (dimensions), Q (velocities), c[Q][3] (integer velocities), w[Q] (weights), opp[Q].
// Units are lattice units: dx = dt = 1, speed of sound cs^2 = 1/3 (Krueger et al. 2017, Ch. 3).
#include <array>
#include <cstddef>

namespace ballast::lbm {

inline constexpr double cs2 = 1.0 / 3.0;

template <class L>
constexpr int opposite(int q) {
  for (int p = 0; p < L::Q; ++p)
    if (L::c[p][0] == -L::c[q][0] && L::c[p][1] == -L::c[q][1] && L::c[p][2] == -L::c[q][2]) return p;
  return -1;
}

template <class L>
constexpr std::array<int, L::Q> oppositeTable() {
  std::array<int, L::Q> t{};
  for (int q = 0; q < L::Q; ++q) t[q] = opposite<L>(q);
  return t;
}

// The kernels below are written for fully unrolled q loops (q a compile-time constant), so every
// test on c_q folds away. Terms with a zero velocity component are left out explicitly: 0 * x is not
// 0 for a NaN x, and s + 0.0 is not s for s = -0.0, so the compiler may not drop them itself.

// A sum kept in two alternating partial sums (halves the dependency chain); the first terms
// replace the zeros they start from, and with no term it is 0.
struct Sum {
  double part[2] = {0.0, 0.0};
  int n = 0;
  void add(double t) {
    part[n % 2] = n < 2 ? t : part[n % 2] + t;
    ++n;
  }
  double value() const { return n < 2 ? part[0] : part[0] + part[1]; }
};

// c_q . v
template <class L>
inline double cDot(int q, const double v[3]) {
  Sum s;
#pragma GCC unroll 3
  for (int a = 0; a < 3; ++a)
    if (L::c[q][a] != 0) s.add(L::c[q][a] == 1 ? v[a] : -v[a]);
  return s.value();
}

// Density rho = sum_q f_q and momentum j = sum_q c_q f_q, over opposite pairs: each pair adds
// f_q + f_opp to rho and c_q (f_q - f_opp) to j.
template <class L>
inline void moments(const double f[], double& rho, double j[3]) {
  Sum r, m[3];
#pragma GCC unroll 32
  for (int q = 0; q < L::Q; ++q) {
    const int o = L::opp[q];
    if (o < q) continue;
    if (o == q) {
      r.add(f[q]);
      continue;
    }
    r.add(f[q] + f[o]);
    const double d = f[q] - f[o];
#pragma GCC unroll 3
    for (int a = 0; a < 3; ++a)
      if (L::c[q][a] != 0) m[a].add(L::c[q][a] == 1 ? d : -d);
  }
  rho = r.value();
  for (int a = 0; a < 3; ++a) j[a] = m[a].value();
}

// Second-order equilibrium f_eq = w rho (1 + c.u/cs2 + (c.u)^2/(2 cs2^2) - u.u/(2 cs2))  (Krueger Eq. 3.54),
// filled pairwise: f_eq(q) and f_eq(opp) share the even part w rho (1 + 4.5 cu^2 - 1.5 uu) and
// differ in the sign of the odd part 3 w rho cu.
// With a fluid volume fraction eps < 1 (the unresolved route) u is the superficial velocity and
// the quadratic terms carry 1/eps (Guo & Zhao 2002, Phys. Rev. E 66, 036304, Eq. 12), so the
// momentum flux is rho u u / eps.
template <class L>
inline void equilibria(double rho, const double u[3], double invEps, double feq[]) {
  const double base = 1.0 - invEps * 1.5 * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
#pragma GCC unroll 32
  for (int q = 0; q < L::Q; ++q) {
    const int o = L::opp[q];
    if (o < q) continue;
    const double wr = L::w[q] * rho;
    if (o == q) {
      feq[q] = wr * base;
      continue;
    }
    const double cu = cDot<L>(q, u);
    const double even = wr * (base + invEps * 4.5 * cu * cu), odd = wr * 3.0 * cu;
    feq[q] = even + odd;
    feq[o] = even - odd;
  }
}

}  // namespace ballast::lbm
