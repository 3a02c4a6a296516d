#pragma once
// Turbulent dispersion of the stones by the k-epsilon field: the fluid velocity a stone sees is
// the resolved one plus a fluctuation u' that the mean-flow closure does not carry. u' follows an
// Ornstein-Uhlenbeck process per stone and component (a continuous random walk; Thomson 1987,
// J. Fluid Mech. 180; for heavy particles Sommerfeld 2001, Int. J. Multiphase Flow 27, and
// Minier & Peirano 2001, Phys. Rep. 352), updated once per fluid step dt exactly:
//   u'_{n+1} = a u'_n + sqrt(1 - a^2) sigma xi,   a = exp(-dt / T),   sigma^2 = 2k/3 (isotropic),
// xi standard normal. T is the integral time of the fluid a stone sees: the eddies' Lagrangian
// time T_L = 0.15 k/eps (the eddy-interaction model's constant, Gosman & Ioannides 1983, AIAA
// 81-0323, as in FLUENT's discrete random walk), shortened when the stone's slip u_r carries it
// through an eddy of size L_e = C_mu^(3/4) k^(3/2) / eps faster (crossing trajectories, Csanady
// 1963, J. Atmos. Sci. 20): 1/T = 1/T_L + |u_r| / L_e. The drag law then sees u + u' (its
// nonlinearity raises the mean drag by ~2 sigma^2 / u_r^2 at high Re). Isotropic k overstates the
// wall-normal fluctuation next to a wall.
//
// The normal deviates come from a counter-based generator keyed by (seed, stone id, fluid step),
// so they do not depend on the thread count or the order of the stones, and a restart that
// restores u' continues the run bit for bit.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace ballast::coupling {

// SplitMix64's finaliser (Steele, Lea & Flood 2014, OOPSLA): a bijective mix of 64 bits.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Three independent standard normal deviates for (seed, id, step), by Box-Muller on uniforms in (0, 1).
inline Eigen::Vector3d standardNormal3(std::uint64_t seed, std::int64_t id, std::int64_t step) {
  const std::uint64_t key = mix64(seed ^ mix64(std::uint64_t(id) ^ mix64(std::uint64_t(step))));
  double u[4];
  for (int i = 0; i < 4; ++i) u[i] = (double(mix64(key + std::uint64_t(i)) >> 11) + 0.5) * 0x1.0p-53;
  const double r0 = std::sqrt(-2.0 * std::log(u[0])), r1 = std::sqrt(-2.0 * std::log(u[2]));
  return {r0 * std::cos(2.0 * M_PI * u[1]), r0 * std::sin(2.0 * M_PI * u[1]), r1 * std::cos(2.0 * M_PI * u[3])};
}

struct DispersionConstants {
  double lagrangianTime = 0.15;  // T_L = c k / eps
  double cmu = 0.09;             // L_e = cmu^(3/4) k^(3/2) / eps
};

// Integral time of the fluid velocity a stone sees, s (SI units throughout).
inline double seenIntegralTime(double k_m2_s2, double eps_m2_s3, double slip_m_s, const DispersionConstants& c = {}) {
  const double tl = c.lagrangianTime * k_m2_s2 / eps_m2_s3;
  const double le = std::pow(c.cmu, 0.75) * std::pow(k_m2_s2, 1.5) / eps_m2_s3;
  return 1.0 / (1.0 / tl + slip_m_s / le);
}

// One step of the seen fluctuation; no turbulence (k or eps not positive) leaves none.
inline Eigen::Vector3d nextSeenFluctuation(const Eigen::Vector3d& previous, double k_m2_s2, double eps_m2_s3,
                                           double slip_m_s, double dt_s, const Eigen::Vector3d& xi,
                                           const DispersionConstants& c = {}) {
  if (!(k_m2_s2 > 0.0) || !(eps_m2_s3 > 0.0)) return Eigen::Vector3d::Zero();
  const double a = std::exp(-dt_s / seenIntegralTime(k_m2_s2, eps_m2_s3, slip_m_s, c));
  return a * previous + std::sqrt((1.0 - a * a) * 2.0 * k_m2_s2 / 3.0) * xi;
}

}  // namespace ballast::coupling
