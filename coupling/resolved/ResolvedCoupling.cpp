#include "coupling/resolved/ResolvedCoupling.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ballast::coupling {

ResolvedCoupling::ResolvedCoupling(lbm::Fluid& fluid, dem::World& world, ResolvedParams params)
    : fluid_(fluid), world_(world), p_(std::move(params)), mapping_(fluid),
      cellNu_(fluid.block().cellCount(), std::numeric_limits<double>::quiet_NaN()),
      nearNu_(cellNu_) {
  if (p_.dx_m <= 0.0 || p_.dt_s <= 0.0) throw std::invalid_argument("resolved coupling: dx and dt must be > 0");
  subcycles_ = p_.subcycles > 0 ? p_.subcycles : int(std::ceil(p_.dt_s / world_.stableTimeStep()));
  if (p_.dt_s / subcycles_ > world_.stableTimeStep())
    throw std::invalid_argument("resolved coupling: dt_fluid / subcycles = " + std::to_string(p_.dt_s / subcycles_) +
                                " s exceeds the DEM's stable time step " + std::to_string(world_.stableTimeStep()) + " s");
  fluid_.setBoundaryHook([this](lbm::Fluid& f) { load_ = exchange_.apply(f, spheres_, mapping_, p_.boundary); });
}

std::vector<LatticeSphere> ResolvedCoupling::latticeSpheres() const {
  return coupling::latticeSpheres(world_.particles(), p_.origin_m, p_.dx_m, p_.dt_s);
}

// The apparent viscosity of a cell after the last fluid step (Fluid::viscosity), kept until the
// next fluid step: the sub-steps ask for the same few gap cells again and again.
double ResolvedCoupling::cellViscosity(std::size_t i) {
  if (std::isnan(cellNu_[i])) cellNu_[i] = fluid_.viscosity(i), cellNuSet_.push_back(i);
  return cellNu_[i];
}

void ResolvedCoupling::forgetCellViscosities() {
  for (std::size_t i : cellNuSet_) cellNu_[i] = nearNu_[i] = std::numeric_limits<double>::quiet_NaN();
  cellNuSet_.clear();
}

// Lattice viscosity near the local cell l: its own if it is fluid, else the mean over its fluid
// neighbours (one cell around), else NaN (a closed gap). A function of the cell and of the last
// fluid step alone, so it is kept per cell with cellViscosity's values until the next fluid step.
double ResolvedCoupling::viscosityAround(const int l[3]) {
  const auto& b = fluid_.block();
  const auto& flags = fluid_.flags();
  const bool kept = b.isInterior(l[0], l[1], l[2]);
  const std::size_t c = kept ? b.index(l[0], l[1], l[2]) : 0;
  if (kept && !std::isnan(nearNu_[c])) return nearNu_[c];
  double sum = 0.0;
  int count = 0;
  for (int r = 0; r <= 1 && count == 0; ++r)
    for (int dz = -r; dz <= r; ++dz)
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int x = l[0] + dx, y = l[1] + dy, z = l[2] + dz;
          if (!b.isInterior(x, y, z)) continue;
          const std::size_t i = b.index(x, y, z);
          if (flags[i] != lbm::CellType::Fluid) continue;
          sum += cellViscosity(i);
          ++count;
        }
  const double nu = count ? sum / count : std::numeric_limits<double>::quiet_NaN();
  if (kept && count) {
    if (std::isnan(cellNu_[c])) cellNuSet_.push_back(c);  // forgotten with the cell's own value
    nearNu_[c] = nu;
  }
  return nu;
}

double ResolvedCoupling::viscosityNear(const Eigen::Vector3d& x) {
  const auto& b = fluid_.block();
  const Eigen::Vector3d g = (x - p_.origin_m) / p_.dx_m;
  const int l[3] = {int(std::floor(g[0])) - b.origin[0], int(std::floor(g[1])) - b.origin[1],
                    int(std::floor(g[2])) - b.origin[2]};
  const auto& m = fluid_.model();
  const double around = viscosityAround(l);
  const double nuLattice = std::isnan(around) ? (m.powerLaw ? m.nuMin : m.nu) : around;  // closed gap: high shear, floor
  return p_.fluidDensity_kg_m3 * nuLattice * p_.dx_m * p_.dx_m / p_.dt_s;  // mu = rho nu, nu in dx^2/dt
}

Eigen::Vector3d ResolvedCoupling::lubricationOn(std::size_t i) {
  const auto& P = world_.particles();
  Eigen::Vector3d F = Eigen::Vector3d::Zero();
  LubricationParams lp;
  lp.cutoffGap_m = p_.dx_m;  // the lattice resolves the squeeze flow down to about one cell
  // Stone-stone: all pairs (the resolved route has few stones; a neighbour list replaces this).
  for (std::size_t j = 0; j < P.size(); ++j) {
    if (j == i) continue;
    const Eigen::Vector3d d = P.position[j] - P.position[i];
    const double dist = d.norm(), h = dist - P.radius[i] - P.radius[j];
    if (h >= lp.cutoffGap_m || dist == 0.0) continue;
    const Eigen::Vector3d n = d / dist;
    const double aStar = P.radius[i] * P.radius[j] / (P.radius[i] + P.radius[j]);
    lp.minimumGap_m = p_.lubricationMinGap * aStar;
    const Eigen::Vector3d mid = P.position[i] + n * (P.radius[i] + 0.5 * h);
    F += lubricationForce(lp, viscosityNear(mid), aStar, h, (P.velocity[i] - P.velocity[j]).dot(n), n);
  }
  for (const dem::Wall& w : p_.walls) {
    const double h = w.distance(P.position[i]) - P.radius[i];
    if (h >= lp.cutoffGap_m) continue;
    const Eigen::Vector3d n = -w.normalTowards(P.position[i]);  // from the stone to the wall
    lp.minimumGap_m = p_.lubricationMinGap * P.radius[i];
    const Eigen::Vector3d mid = P.position[i] + n * (P.radius[i] + 0.5 * h);
    F += lubricationForce(lp, viscosityNear(mid), P.radius[i], h, P.velocity[i].dot(n), n);
  }
  return F;
}

std::vector<double> ResolvedCoupling::exportState() const {
  std::vector<double> s{mapped_ ? 1.0 : 0.0, double(mass_.covered), double(mass_.uncovered), mass_.massRemoved,
                        mass_.massAdded, mass_.initialSolidMass, double(previousLoad_.size())};
  for (const HydroLoad& h : previousLoad_) s.insert(s.end(), {h.force[0], h.force[1], h.force[2], h.torque[0], h.torque[1], h.torque[2]});
  for (std::int32_t o : mapping_.owners()) s.push_back(double(o));
  return s;
}

void ResolvedCoupling::importState(const std::vector<double>& s) {
  const std::size_t cells = fluid_.block().cellCount();
  const std::size_t loads = s.size() >= 7 ? std::size_t(s[6]) : 0;
  if (s.size() != 7 + 6 * loads + cells)
    throw std::runtime_error("resolved coupling checkpoint holds " + std::to_string(s.size()) + " values, expected " +
                             std::to_string(7 + 6 * loads + cells));
  mapped_ = s[0] != 0.0;
  mass_.covered = std::size_t(s[1]), mass_.uncovered = std::size_t(s[2]);
  mass_.massRemoved = s[3], mass_.massAdded = s[4], mass_.initialSolidMass = s[5];
  previousLoad_.assign(loads, HydroLoad{});
  for (std::size_t k = 0; k < loads; ++k) {
    const double* v = &s[7 + 6 * k];
    previousLoad_[k].force = Eigen::Vector3d(v[0], v[1], v[2]);
    previousLoad_[k].torque = Eigen::Vector3d(v[3], v[4], v[5]);
  }
  std::vector<std::int32_t> owners(cells);
  for (std::size_t i = 0; i < cells; ++i) owners[i] = std::int32_t(s[7 + 6 * loads + i]);
  mapping_.restore(fluid_, std::move(owners));
}

void ResolvedCoupling::step() {
  spheres_ = latticeSpheres();
  const MappingChange c = mapping_.map(fluid_, spheres_);
  if (!mapped_) {  // the first mapping places the stones: not a change caused by motion
    mapped_ = true;
    mass_.initialSolidMass = c.massRemoved;
  } else {
    mass_.covered += c.covered;
    mass_.uncovered += c.uncovered;
    mass_.massRemoved += c.massRemoved;
    mass_.massAdded += c.massAdded;
  }

  load_.assign(spheres_.size(), HydroLoad{});
  // The lubrication reads the gap cells' viscosity during the sub-steps; only Newtonian + LES
  // needs the step's input for it (Fluid::viscosityNeedsObservation), else the step runs in place.
  if (p_.lubrication && !spheres_.empty() && fluid_.viscosityNeedsObservation()) fluid_.observeNextStep();
  fluid_.step();

  const auto& P = world_.particles();
  const double forceScale = p_.fluidDensity_kg_m3 * std::pow(p_.dx_m, 4) / (p_.dt_s * p_.dt_s);  // rho dx^4 / dt^2
  const double torqueScale = forceScale * p_.dx_m;
  const bool average = p_.averageTwoSteps && previousLoad_.size() == load_.size();
  hydroForce_.assign(P.size(), Eigen::Vector3d::Zero());
  totalForce_.assign(P.size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> torque(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    HydroLoad h = load_[i];
    if (average) h.force = 0.5 * (h.force + previousLoad_[i].force), h.torque = 0.5 * (h.torque + previousLoad_[i].torque);
    hydroForce_[i] = h.force * forceScale;
    const double V = 4.0 / 3.0 * M_PI * std::pow(P.radius[i], 3);
    const Eigen::Vector3d buoyancy = -p_.fluidDensity_kg_m3 * V * p_.gravity_m_s2;  // F_b = -rho_f V g
    totalForce_[i] = hydroForce_[i] + buoyancy;
    torque[i] = h.torque * torqueScale;
  }
  previousLoad_ = load_;
  forgetCellViscosities();
  // The lubrication force is re-evaluated in every DEM sub-step from the current gap and
  // velocities: its damping time m / (6 pi mu a^2 / h) falls below the fluid step as h -> h_min
  // (6.6e-4 s against dt = 1.3e-3 s for the ten Cate sphere at h = 0.01 a), so held over the fluid
  // step it overshoots and pumps energy into a stone resting on a wall.
  for (int s = 0; s < subcycles_; ++s) {
    for (std::size_t i = 0; i < P.size(); ++i)
      world_.setExternalForce(i, totalForce_[i] + (p_.lubrication ? lubricationOn(i) : Eigen::Vector3d::Zero()), torque[i]);
    world_.step(p_.dt_s / subcycles_);
  }
}

}  // namespace ballast::coupling
