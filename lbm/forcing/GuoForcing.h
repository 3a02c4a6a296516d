#pragma once
// Body force on the fluid by Guo, Zheng & Shi (2002): the velocity is shifted by F/(2 rho) and each
// collision adds (1 - omega/2) S_q with S_q = w_q [ (c_q - u)/cs2 + (c_q.u) c_q / cs2^2 ] . F.
#include <cstddef>

namespace ballast::lbm {

struct NoForce {
  static constexpr bool enabled = false;
  void at(std::size_t, double F[3]) const { F[0] = F[1] = F[2] = 0.0; }
};

// The same force density in every cell (a pressure gradient driving a periodic channel, say).
struct UniformForce {
  static constexpr bool enabled = true;
  double value[3] = {0.0, 0.0, 0.0};
  void at(std::size_t, double F[3]) const { F[0] = value[0]; F[1] = value[1]; F[2] = value[2]; }
};

// A force density per cell, structure of arrays (the coupling's momentum source, Eq. 5), plus a
// uniform part.
struct FieldForce {
  static constexpr bool enabled = true;
  const double* fx = nullptr;
  const double* fy = nullptr;
  const double* fz = nullptr;
  double uniform[3] = {0.0, 0.0, 0.0};
  void at(std::size_t i, double F[3]) const {
    F[0] = uniform[0] + fx[i];
    F[1] = uniform[1] + fy[i];
    F[2] = uniform[2] + fz[i];
  }
};

template <class L>
inline double guoSource(int q, const double u[3], const double F[3]) {
  const double cu = L::c[q][0] * u[0] + L::c[q][1] * u[1] + L::c[q][2] * u[2];
  double s = 0.0;
  for (int a = 0; a < 3; ++a) s += (3.0 * (L::c[q][a] - u[a]) + 9.0 * cu * L::c[q][a]) * F[a];
  return L::w[q] * s;
}

}  // namespace ballast::lbm
