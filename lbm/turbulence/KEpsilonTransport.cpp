#include "lbm/turbulence/KEpsilonTransport.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "lbm/grid/Halo.h"

namespace ballast::lbm {

namespace {
constexpr double kFloor = 1e-14, epsFloor = 1e-20;
constexpr int maxSubSteps = 1000;

int axisSlot(const int c[3]) {
  for (int s = 0; s < 6; ++s)
    if (c[0] == Block::axisSteps[s][0] && c[1] == Block::axisSteps[s][1] && c[2] == Block::axisSteps[s][2]) return s;
  return -1;
}

}  // namespace

KEpsilonTransport::KEpsilonTransport(const Block& b, const BoundaryLinks& links, const int (*c)[3], const double* wq,
                                     const Geometry& g, const RansSettings& s, WallScheme scheme)
    : block_(b), settings_(s) {
  const std::size_t n = b.cellCount();
  for (auto* f : {&k_, &eps_, &nuT_, &kNew_, &epsNew_, &g_, &nuMol_, &wallY_}) f->assign(n, 0.0);
  for (auto& f : u_) f.assign(n, 0.0);
  wallCellOf_.assign(n, -1);
  auto centre = [&](std::size_t i) {
    const auto x = b.coords(i);
    return std::array<double, 3>{x[0] + b.origin[0] + 0.5, x[1] + b.origin[1] + 0.5, x[2] + b.origin[2] + 0.5};
  };
  for (std::size_t i = 0; i < n; ++i) wallY_[i] = g.wallDistance(centre(i));
  // Wall cells: cells with a wall link along an axis (a wall face). A cell whose only wall links
  // are diagonal touches the wall at an edge: it is transported as an interior cell, and its
  // diagonal links keep no slip. Each wall cell: distance, normal (the distance's gradient), the
  // axis links' wall deltas.
  for (const WallLink& l : links.wall) {
    const int slot = axisSlot(c[l.q]);
    if (slot < 0) continue;
    if (wallCellOf_[l.cell] < 0) {
      const auto p = centre(l.cell);
      const double y = std::max(wallY_[l.cell], 1e-3);
      WallCell w{l.cell, y, std::max(y, minimumLawDistance), {0, 0, 0}, {0, 0, 0}, {0, 0, 0, 0, 0, 0}, 0.0};
      double norm = 0.0;
      for (int a = 0; a < 3; ++a) {
        auto lo = p, hi = p;
        lo[a] -= 0.01, hi[a] += 0.01;
        w.n[a] = (g.wallDistance(hi) - g.wallDistance(lo)) / 0.02;
        norm += w.n[a] * w.n[a];
      }
      for (double& x : w.n) x = norm > 0 ? x / std::sqrt(norm) : 0.0;
      w.slipDistance = scheme == WallScheme::Bouzidi ? w.y : halfLink / (std::abs(w.n[0]) + std::abs(w.n[1]) + std::abs(w.n[2]));
      wallCellOf_[l.cell] = std::int32_t(wallCells_.size());
      wallCells_.push_back(w);
    }
    wallCells_[std::size_t(wallCellOf_[l.cell])].axisDelta[std::size_t(slot)] = l.delta;
  }
  linkCell_.reserve(links.wall.size());
  for (const WallLink& l : links.wall) {
    linkCell_.push_back(wallCellOf_[l.cell]);
    if (wallCellOf_[l.cell] >= 0)
      for (int a = 0; a < 3; ++a) wallCells_[std::size_t(wallCellOf_[l.cell])].m[a] += wq[l.q] * c[l.q][a];
  }
  for (WallCell& w : wallCells_) {
    const double norm = std::sqrt(w.m[0] * w.m[0] + w.m[1] * w.m[1] + w.m[2] * w.m[2]);
    for (double& x : w.m) x = norm > 0 ? x / norm : 0.0;
  }
  linkSlip_.assign(3 * links.wall.size(), 0.0);
  nuWall_.assign(wallCells_.size(), 0.0);
}

void KEpsilonTransport::setInletVelocity(double u) {
  const KEpsilonConstants& c = settings_.c;
  const double U = std::max(std::abs(u), 1e-6);
  kIn_ = 1.5 * (settings_.inletIntensity * U) * (settings_.inletIntensity * U);
  epsIn_ = std::pow(c.cMu, 0.75) * std::pow(kIn_, 1.5) / settings_.inletLengthScale;
}

void KEpsilonTransport::initialize(double u) {
  setInletVelocity(u);
  std::fill(k_.begin(), k_.end(), kIn_);
  std::fill(eps_.begin(), eps_.end(), epsIn_);
  std::fill(linkSlip_.begin(), linkSlip_.end(), 0.0);
  std::fill(nuWall_.begin(), nuWall_.end(), 0.0);
  eddyViscosityFromKEpsilon();
}

void KEpsilonTransport::fillGhosts(PlaneExchange& halo) {
  std::vector<std::vector<double>*> fields{&k_, &eps_, &nuT_, &nuMol_, &u_[0], &u_[1], &u_[2]};
  if (voidFraction_) fields.push_back(&e_);
  exchangeFields(block_, halo, fields, haloBuffers_);
}

// The largest explicit coefficient of any cell's own k in subStep: the diffusion and the outflow
// of its faces, each weighted with the face's fluid fraction, over the cell's fraction. Walls
// carry no flux (standard model) or an implicit one (Lam-Bremhorst). Needs the ghosts filled.
double KEpsilonTransport::maxCoefficient(const CellFlags& flags) const {
  const double sigma = std::min(settings_.c.sigmaK, settings_.c.sigmaEps);
  const Block& b = block_;
  const std::array<std::ptrdiff_t, 6> off = b.axisOffsets();
  double most = 0.0;
#pragma omp parallel for collapse(2) reduction(max : most) schedule(static)
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z);
        if (flags[i] != CellType::Fluid) continue;
        const double eI = fraction(i);
        double sum = 0.0;
        for (int s = 0; s < 6; ++s) {
          const std::size_t j = std::size_t(std::ptrdiff_t(i) + off[s]);
          const CellType t = flags[j];
          if (!flowing(t) && t != CellType::Inlet && t != CellType::Outlet) continue;
          const std::size_t o = flowing(t) ? j : i;  // inlet, outlet: the cell's own values
          const int a = s / 2;
          const double sign = (s % 2) ? 1.0 : -1.0;
          const double gamma = 0.5 * (nuMol_[i] + nuMol_[o]) + 0.5 * (nuT_[i] + nuT_[o]) / sigma;
          const double F = 0.5 * (eI * u_[a][i] + fraction(o) * u_[a][o]) * sign;
          sum += 0.5 * (eI + fraction(o)) * gamma + std::max(F, 0.0);
        }
        most = std::max(most, sum / eI);
      }
  return most;
}

void KEpsilonTransport::update(const CellFlags& flags, PlaneExchange& halo) {
  if (voidFraction_) e_.assign(voidFraction_, voidFraction_ + block_.cellCount());
  fillGhosts(halo);
  // Every block takes the same number of sub-steps (the largest any block needs).
  const double coefficient = halo.maxOverBlocks(maxCoefficient(flags));
  // A blown-up flow (NaN, or a coefficient asking for more sub-steps than a run could take) stops
  // here; Simulation reports it as unstable with its last checkpoint.
  if (!(coefficient <= 0.9 * maxSubSteps))
    throw std::runtime_error("k-epsilon transport: explicit coefficient " + std::to_string(coefficient) +
                             " (allowed <= " + std::to_string(0.9 * maxSubSteps) +
                             ", i.e. " + std::to_string(maxSubSteps) + " sub-steps): the flow has blown up");
  const int n = std::max(1, int(std::ceil(coefficient / 0.9)));
  for (int s = 0; s < n; ++s) {
    if (s > 0) fillGhosts(halo);
    subStep(flags, 1.0 / n);
  }
  stats_.subSteps = n;
  eddyViscosityFromKEpsilon();
  if (settings_.model == RansModel::KEpsilon) wallFunction();
}

void KEpsilonTransport::subStep(const CellFlags& flags, double dt) {
  const KEpsilonConstants& c = settings_.c;
  const bool lowRe = settings_.model == RansModel::LamBremhorst;
  const Block& b = block_;
  const std::array<std::ptrdiff_t, 6> off = b.axisOffsets();
#pragma omp parallel for collapse(2) schedule(static)
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z);
        kNew_[i] = k_[i], epsNew_[i] = eps_[i];
        if (flags[i] != CellType::Fluid) continue;
        const double kP = std::max(k_[i], kFloor), eP = std::max(eps_[i], epsFloor);
        const double nuP = nuMol_[i], tP = nuT_[i];
        const WallCell* wall = wallCellOf_[i] >= 0 ? &wallCells_[std::size_t(wallCellOf_[i])] : nullptr;
        // Fluxes through the faces, per unit of cell volume; with a fluid fraction e (volume-averaged
        // fluid) each carries the face's e: superficial advective flux, diffusion e Gamma grad k.
        const double eI = fraction(i);
        double dk = 0.0, de = 0.0, kWallSink = 0.0;
        for (int s = 0; s < 6; ++s) {
          const std::size_t j = std::size_t(std::ptrdiff_t(i) + off[s]);
          const CellType t = flags[j];
          const int a = s / 2;
          const double sign = (s % 2) ? 1.0 : -1.0;
          if (flowing(t)) {
            const double eJ = fraction(j), eF = 0.5 * (eI + eJ);
            const double F = 0.5 * (eI * u_[a][i] + eJ * u_[a][j]) * sign;  // outward superficial face velocity
            const double nuF = 0.5 * (nuP + nuMol_[j]), tF = 0.5 * (tP + nuT_[j]);
            dk += eF * (nuF + tF / c.sigmaK) * (k_[j] - kP) - (F > 0 ? F * kP : F * k_[j]);
            de += eF * (nuF + tF / c.sigmaEps) * (eps_[j] - eP) - (F > 0 ? F * eP : F * eps_[j]);
          } else if (t == CellType::Inlet || t == CellType::Outlet) {
            const double F = eI * u_[a][i] * sign;
            const bool in = t == CellType::Inlet;
            const double kN = in ? kIn_ : kP, eN = in ? epsIn_ : eP;  // outlet: zero gradient
            dk += eI * (nuP + tP / c.sigmaK) * (kN - kP) - (F > 0 ? F * kP : F * kN);
            de += eI * (nuP + tP / c.sigmaEps) * (eN - eP) - (F > 0 ? F * eP : F * eN);
          } else if (lowRe) {
            // k = 0 on the wall at the link's distance; implicit (no stability limit)
            const double d = wall && wall->axisDelta[std::size_t(s)] > 0 ? wall->axisDelta[std::size_t(s)] : 0.5;
            kWallSink += (nuP + tP / c.sigmaK) / d;
          }
        }
        dk /= eI, de /= eI;  // d(e k)/dt = fluxes + e (P - eps) (header), with e frozen over the step
        double Pk = tP * g_[i] * g_[i];
        Damping d;
        if (lowRe) d = lamBremhorst(kP, eP, wallY_[i], nuP);
        const bool wallCell = wall && !lowRe;
        if (wallCell) {
          double ut = 0.0;
          tangentialVelocity(*wall, &ut);
          const double nuWall = nuWall_[std::size_t(wallCellOf_[i])];
          const double nuW = nuWall > 0.0 ? nuWall : nuP;
          Pk = wallProduction(wallShear(ut, kP, wall->yLaw, nuW, c), wall->yLaw, c);
        }
        const double kN = (kP + dt * (dk + Pk)) / (1.0 + dt * (eP / kP + kWallSink));
        kNew_[i] = std::max(kN, kFloor);
        if (wallCell) {
          epsNew_[i] = std::max(wallDissipation(kNew_[i], wall->yLaw, c), epsFloor);
        } else {
          const double eN = (eP + dt * (de + c.c1 * d.f1 * eP / kP * Pk)) / (1.0 + dt * c.c2 * d.f2 * eP / kP);
          epsNew_[i] = std::max(eN, epsFloor);
        }
      }
  std::swap(k_, kNew_);
  std::swap(eps_, epsNew_);
}

void KEpsilonTransport::eddyViscosityFromKEpsilon() {
  const KEpsilonConstants& c = settings_.c;
  const bool lowRe = settings_.model == RansModel::LamBremhorst;
  double maxNu = 0.0;
  long capped = 0;
  const long n = long(k_.size());
#pragma omp parallel for reduction(max : maxNu) reduction(+ : capped) schedule(static)
  for (long i = 0; i < n; ++i) {
    const double k = std::max(k_[i], kFloor), e = std::max(eps_[i], epsFloor);
    const double fMu = lowRe && nuMol_[i] > 0 ? lamBremhorst(k, e, wallY_[i], nuMol_[i]).fMu : 1.0;
    double nu = c.cMu * fMu * k * k / e;
    if (nu >= settings_.nuTMax) nu = settings_.nuTMax, ++capped;
    nuT_[i] = nu;
    maxNu = std::max(maxNu, nu);
  }
  stats_.nuTMax = maxNu;
  stats_.cellsAtCap = capped;
}

// The wall's molecular viscosity: nu_w = nu(at the stress tau_w(nu_w)), by fixed-point iteration
// from the cell's viscosity (three sweeps; tau_w depends on nu_w only through ln(E y*)).
double KEpsilonTransport::wallViscosity(const WallCell& w, double uTangential) const {
  double nu = std::max(nuMol_[w.cell], 1e-12);
  if (!nuAtStress_) return nu;
  for (int it = 0; it < 3; ++it) nu = nuAtStress_(wallShear(uTangential, k_[w.cell], w.yLaw, nu, settings_.c).tauOverRho);
  return nu;
}

// The wall cell's velocity tangential to its lattice normal m, and its magnitude. Tangential to m,
// sum_q w_q c_q . u_s = 0 over the cell's wall links: the moving-wall term adds no mass (it would,
// with the geometric normal, on a staircase).
std::array<double, 3> KEpsilonTransport::tangentialVelocity(const WallCell& w, double* magnitude) const {
  std::array<double, 3> ut{u_[0][w.cell], u_[1][w.cell], u_[2][w.cell]};
  const double un = ut[0] * w.m[0] + ut[1] * w.m[1] + ut[2] * w.m[2];
  double m2 = 0.0;
  for (int a = 0; a < 3; ++a) ut[a] -= un * w.m[a], m2 += ut[a] * ut[a];
  *magnitude = std::sqrt(m2);
  return ut;
}

// Slip velocity of the standard model's wall links: the wall moves tangentially at
// u_s = u_t - tau_w d / (nu + nu_t), so that the shear (nu + nu_t)(u_t - u_s) / d the lattice
// carries between the wall and the cell centre is the log-law wall shear tau_w at yLaw
// (docs/turbulence.md). d: the distance over which the links see that velocity difference.
//   Bouzidi links put the wall where it is: d = y, the cell centre's true wall distance.
//   Halfway links put it half a link out on every staircase face: d = (1/2) / |n|_1, as a
//   staircase has |n|_1 faces per unit of true wall area.
// Checked: plane channel, pipe, both schemes (tests/lbm/turbulence/test_turbulent_pipe.cpp).
void KEpsilonTransport::wallFunction() {
  const KEpsilonConstants& c = settings_.c;
  std::vector<std::array<double, 3>> slip(wallCells_.size(), {0.0, 0.0, 0.0});
  double yStarSum = 0.0;
  for (std::size_t w = 0; w < wallCells_.size(); ++w) {
    const WallCell& wc = wallCells_[w];
    const std::size_t i = wc.cell;
    double mag = 0.0;
    const std::array<double, 3> ut = tangentialVelocity(wc, &mag);
    const double nu = nuWall_[w] = wallViscosity(wc, mag);
    const WallShear ws = wallShear(mag, k_[i], wc.yLaw, nu, c);
    yStarSum += ws.yStar;
    if (mag <= 1e-14) continue;
    const double us = std::clamp(mag - ws.tauOverRho * wc.slipDistance / (nuMol_[i] + nuT_[i]), 0.0, mag);
    // u_t, u_s and the log law are interstitial; the lattice carries the superficial velocity eps u
    // (Guo & Zhao 2002), so its wall moves at eps u_s. Moved at u_s, a cell with stones was driven
    // towards u / eps, then u / eps^2, ...: the water groups blew up at the wall (docs/unresolved.md).
    const double e = voidFraction_ ? voidFraction_[i] : 1.0;
    for (int a = 0; a < 3; ++a) slip[w][a] = e * ut[a] * (us / mag);
  }
  for (std::size_t l = 0; l < linkCell_.size(); ++l)
    for (int a = 0; a < 3; ++a) linkSlip_[3 * l + std::size_t(a)] = linkCell_[l] >= 0 ? slip[std::size_t(linkCell_[l])][a] : 0.0;
  stats_.yPlusMean = wallCells_.empty() ? 0.0 : yStarSum / double(wallCells_.size());
  stats_.wallCells = long(wallCells_.size());
}

}  // namespace ballast::lbm
