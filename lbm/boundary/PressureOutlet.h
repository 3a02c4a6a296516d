#pragma once
// Pressure outlet by anti-bounce-back (Ginzburg et al. 2008; Krueger et al. 2017, Eq. 5.53):
//   f_opp(x, t+1) = -f*_q(x) + 2 w_q rho_w [1 + (c_q.u_w)^2/(2 cs2^2) - u_w^2/(2 cs2)],
// with the wall velocity u_w taken from the boundary cell x itself (first-order extrapolation).
//
// Held at a fixed rho_w, the outlet reflects pressure waves (an open pipe end, reflection -1), and
// with the velocity inlet (a closed end) the column is a quarter-wave resonator: a 2 m pipe at the
// lattice's sound speed c_s = dx / (sqrt(3) dt), ~8 m/s at Mach 0.1, rings at c_s / 4h ~ 1 Hz,
// barely damped at tau - 1/2 ~ 1e-5. The absorbing variant matches the outlet's impedance for the
// plane mode (a first-order characteristic condition, Engquist & Majda 1977; for LBM Izquierdo &
// Fueyo 2008, Phys. Rev. E 78, 046707): a plane wave leaving the column carries p' = rho0 c_s u',
// so the outlet density follows the flux imbalance,
//   rho_w = rho_out + (Q_out(rho_w) - Q_in) / (c_s A_out),
// Q_in = rho0 u_in A_in the inlet's mass per step, A_out the outlet's cells (lattice units), and
// Q_out the mass the outlet links let out this step, sum (f*_q - f_opp) = a - b rho_w by the rule
// above: linear in rho_w, so rho_w is solved for, not iterated. A steady flow has Q_out = Q_in and
// sees rho_out itself; the column's ringing leaves through the top instead of being reflected.
// Its reference is the inlet's flux (the incompressible through-flow), so a change of the inflow
// is answered at once from both ends.
#include <cmath>
#include <vector>

#include "lbm/boundary/BoundaryLinks.h"
#include "lbm/grid/PopulationView.h"

namespace ballast::lbm {

// The bracket of the rule above for link l, with u_w the cell's velocity: f_opp = -f*_q + 2 w_q rho_w phi.
template <class L, class T>
double outletEquilibriumFactor(const OutletLink& l, const PopulationView<L, T>& f) {
  double rho = 0.0, j[3] = {0.0, 0.0, 0.0};
  for (int p = 0; p < L::Q; ++p) {
    const double v = f.post(p, l.cell);
    rho += v;
    for (int a = 0; a < 3; ++a) j[a] += L::c[p][a] * v;
  }
  const double u[3] = {j[0] / rho, j[1] / rho, j[2] / rho};
  const double cu = L::c[l.q][0] * u[0] + L::c[l.q][1] * u[1] + L::c[l.q][2] * u[2];
  return 1.0 + 4.5 * cu * cu - 1.5 * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
}

template <class L, class T>
void applyPressureOutlet(const std::vector<OutletLink>& links, double rhoOut, const PopulationView<L, T>& f) {
  const long n = long(links.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < n; ++k) {
    const OutletLink& l = links[k];
    f.incoming(L::opp[l.q], l.cell) = T(-f.post(l.q, l.cell) + 2.0 * L::w[l.q] * rhoOut * outletEquilibriumFactor(l, f));
  }
}

// The mass the outlet links of this block let out in the coming step as a - b rho_w: {a, b}.
template <class L, class T>
std::vector<double> outletOutflowLaw(const std::vector<OutletLink>& links, const PopulationView<L, T>& f) {
  double a = 0.0, b = 0.0;  // serial: a fixed order, so the sums do not depend on the thread count
  for (const OutletLink& l : links) {
    a += 2.0 * f.post(l.q, l.cell);
    b += 2.0 * L::w[l.q] * outletEquilibriumFactor(l, f);
  }
  return {a, b};
}

// rho_w of the absorbing outlet: rho_w = rho_out + sqrt(3) (a - b rho_w - Q_in) / A_out solved for rho_w.
inline double absorbingOutletDensity(double rhoOut, const std::vector<double>& outflowLaw, double fluxIn,
                                     double outletArea) {
  if (!(outletArea > 0.0)) return rhoOut;
  const double k = std::sqrt(3.0) / outletArea;
  return (rhoOut + k * (outflowLaw[0] - fluxIn)) / (1.0 + k * outflowLaw[1]);
}

}  // namespace ballast::lbm
