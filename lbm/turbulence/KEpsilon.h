#pragma once
// The standard k-epsilon closure, pointwise parts (lattice units; the transport on the grid is
// lbm/turbulence/KEpsilonTransport.h, the account of both in docs/turbulence.md).
//   nu_t = C_mu f_mu k^2 / eps                                  (Launder & Spalding 1974)
//   Dk/Dt   = div((nu + nu_t/sigma_k) grad k) + P_k - eps
//   Deps/Dt = div((nu + nu_t/sigma_e) grad eps) + (C_1 f_1 P_k - C_2 f_2 eps) eps / k
//   P_k = nu_t gammaDot^2, gammaDot = sqrt(2 S:S) (the kernel's local strain rate)
// Standard model: f_mu = f_1 = f_2 = 1 with the log-law wall function below; low-Reynolds variant:
// the Lam & Bremhorst (1981) damping functions, here with the local apparent viscosity of the
// power-law fluid in R_y and R_t (as Malin 1997 did for power-law pipe flow).
#include <algorithm>
#include <cmath>

namespace ballast::lbm {

enum class RansModel { None, KEpsilon, LamBremhorst };

// Launder & Spalding (1974) constants; kappa and E of the smooth-wall log law.
struct KEpsilonConstants {
  double cMu = 0.09, c1 = 1.44, c2 = 1.92, sigmaK = 1.0, sigmaEps = 1.3;
  double kappa = 0.41, E = 9.793;
  double yStarLaminar = 11.53;  // where u+ = y+ meets u+ = ln(E y+) / kappa
};

// Wall shear from the k-based log law (Launder & Spalding 1974): u* = C_mu^(1/4) sqrt(k_P),
// y* = u* y_P / nu, tau_w / rho = kappa u* u_P / ln(E y*) above y*_lam, nu u_P / y_P below.
struct WallShear {
  double tauOverRho;   // wall shear stress / density
  double uStar;        // the k-based friction velocity
  double yStar;
  bool logLayer;       // y* above the laminar sublayer
};

inline WallShear wallShear(double uTangential, double k, double y, double nu, const KEpsilonConstants& c) {
  const double uStar = std::pow(c.cMu, 0.25) * std::sqrt(std::max(k, 0.0));
  const double yStar = uStar * y / nu;
  if (yStar > c.yStarLaminar)
    return {c.kappa * uStar * uTangential / std::log(c.E * yStar), uStar, yStar, true};
  return {nu * uTangential / y, uStar, yStar, false};
}

// The near-wall cell's dissipation, eps_P = C_mu^(3/4) k^(3/2) / (kappa y_P), and its production
// tau_w du/dy with the log-law du/dy = tau_w / (kappa u* y_P) (Launder & Spalding 1974), in both
// branches: switching production off below y*_lam lets a low k starve itself (k falls, y* falls).
inline double wallDissipation(double k, double y, const KEpsilonConstants& c) {
  return std::pow(c.cMu, 0.75) * std::pow(std::max(k, 0.0), 1.5) / (c.kappa * y);
}
inline double wallProduction(const WallShear& w, double y, const KEpsilonConstants& c) {
  return w.uStar > 0.0 ? w.tauOverRho * w.tauOverRho / (c.kappa * w.uStar * y) : 0.0;
}

// Lam & Bremhorst (1981): f_mu = (1 - exp(-0.0165 R_y))^2 (1 + 20.5 / R_t), f_1 = 1 + (0.05 / f_mu)^3,
// f_2 = 1 - exp(-R_t^2), with R_y = sqrt(k) y / nu and R_t = k^2 / (nu eps). f_mu is held in
// [1e-4, 1]: above 1 only where R_t is small (free stream, start-up), and f_1 is finite at the wall.
struct Damping {
  double fMu = 1.0, f1 = 1.0, f2 = 1.0;
};

inline Damping lamBremhorst(double k, double eps, double y, double nu) {
  const double Ry = std::sqrt(std::max(k, 0.0)) * y / nu;
  const double Rt = std::max(k, 0.0) * std::max(k, 0.0) / (nu * std::max(eps, 1e-300));
  const double a = 1.0 - std::exp(-0.0165 * Ry);
  const double fMu = std::clamp(a * a * (1.0 + 20.5 / std::max(Rt, 1e-12)), 1e-4, 1.0);
  return {fMu, 1.0 + std::pow(0.05 / fMu, 3.0), 1.0 - std::exp(-Rt * Rt)};
}

}  // namespace ballast::lbm
