#include "coupling/resolved/ResolvedCoupling.h"

#include <cmath>
#include <limits>
#include <unordered_map>
#include <stdexcept>
#include <string>

namespace ballast::coupling {

ResolvedCoupling::ResolvedCoupling(lbm::Fluid& fluid, dem::World& world, ResolvedParams params)
    : fluid_(fluid), world_(world), p_(std::move(params)), mapping_(fluid), gaps_(fluid) {
  if (p_.dx_m <= 0.0 || p_.dt_s <= 0.0) throw std::invalid_argument("resolved coupling: dx and dt must be > 0");
  subcycles_ = p_.subcycles > 0 ? p_.subcycles : int(std::ceil(p_.dt_s / world_.stableTimeStep()));
  if (p_.dt_s / subcycles_ > world_.stableTimeStep())
    throw std::invalid_argument("resolved coupling: dt_fluid / subcycles = " + std::to_string(p_.dt_s / subcycles_) +
                                " s exceeds the DEM's stable time step " + std::to_string(world_.stableTimeStep()) + " s");
  fluid_.setBoundaryHook([this](lbm::Fluid& f) { load_ = exchange_.apply(f, spheres_, mapping_, p_.boundary); });
  // A stone's lubrication partners lie within 2 r_max + the near range, at most 3.1 cells (a
  // stone moves at most half a cell per fluid step, prepareLubrication).
  const auto& blocks = fluid_.halo();
  if (p_.demSlabs && blocks && blocks->blockCount() > 1)
    slabs_ = std::make_unique<DemSlabs>(world_, blocks, fluid_.block().origin[2], p_.lubrication ? 3.2 * p_.dx_m : 0.0,
                                        p_.lubrication);
}

std::vector<LatticeSphere> ResolvedCoupling::latticeSpheres() const {
  return coupling::latticeSpheres(world_.particles(), p_.origin_m, p_.dx_m, p_.dt_s);
}

double ResolvedCoupling::viscosityNear(const Eigen::Vector3d& x) {
  const Eigen::Vector3d g = (x - p_.origin_m) / p_.dx_m;
  const double around = gaps_.around({int(std::floor(g[0])), int(std::floor(g[1])), int(std::floor(g[2]))});
  const auto& m = fluid_.model();
  const double nuLattice = std::isnan(around) ? (m.powerLaw ? m.nuMin : m.nu) : around;  // closed gap: high shear, floor
  return p_.fluidDensity_kg_m3 * nuLattice * p_.dx_m * p_.dx_m / p_.dt_s;  // mu = rho nu, nu in dx^2/dt
}

// Calls gap(j, aStar, h, n, mid) for every neighbour of stone i of P closer than `cutoff` (m):
// stone j (or j = -1 for a wall) at surface gap h along the unit vector n from i, the gap's
// midpoint mid. The stones are those of `near` (i's near list, prepareLubrication), in its order
// (ascending id), then the walls.
template <class Gap>
void ResolvedCoupling::forEachGap(const dem::Particles& P, std::size_t i, const std::vector<int>& near, double cutoff,
                                  Gap gap) const {
  for (const int jj : near) {
    const std::size_t j = std::size_t(jj);
    const Eigen::Vector3d d = P.position[j] - P.position[i];
    const double dist = d.norm(), h = dist - P.radius[i] - P.radius[j];
    if (h >= cutoff || dist == 0.0) continue;
    const Eigen::Vector3d n = d / dist;
    gap(long(j), P.radius[i] * P.radius[j] / (P.radius[i] + P.radius[j]), h, n, P.position[i] + n * (P.radius[i] + 0.5 * h));
  }
  for (const dem::Wall& w : p_.walls) {
    const double h = w.distance(P.position[i]) - P.radius[i];
    if (h >= cutoff) continue;
    const Eigen::Vector3d n = -w.normalTowards(P.position[i]);  // from the stone to the wall
    gap(-1L, P.radius[i], h, n, P.position[i] + n * (P.radius[i] + 0.5 * h));
  }
}

// After a fluid step, for the coming sub-steps: each stone's near list, the stones within
// the lubrication cut-off plus reach (linked cells, dem/neighbor/LinkedCells.h), and the gap
// viscosities (lubrication/GapViscosity.h). Within a fluid step a stone moves by at most twice
// its speed now (a doubling allowed), so a gap's width and midpoint change by at most reach = 4
// vMax + 0.1 cells: the near lists hold every pair that can close below the cut-off, and across
// blocks the cells each gap can reach are gathered. A stone faster than half a cell per step (the
// health check's lattice limit) stops the run.
void ResolvedCoupling::prepareLubrication() {
  const auto& P = world_.particles();
  double vMax = 0.0;  // lattice units, cells per fluid step
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double v = P.velocity[i].norm() * p_.dt_s / p_.dx_m;
    if (!(v <= 0.5))
      throw std::runtime_error("stone " + std::to_string(i) + " moves " + std::to_string(v) +
                               " cells per fluid step (allowed <= 0.5): the coupling diverges");
    vMax = std::max(vMax, v);
  }
  const double reach = 4.0 * vMax + 0.1;
  nearRange_m_ = p_.dx_m * (1.0 + reach);
  findNearStones();
  midpoints_.clear();
  if (fluid_.halo()->blockCount() > 1)
    for (std::size_t i = 0; i < P.size(); ++i)
      forEachGap(P, i, nearStones_[i], nearRange_m_, [&](long, double, double, const Eigen::Vector3d&, const Eigen::Vector3d& mid) {
        midpoints_.push_back((mid - p_.origin_m) / p_.dx_m);
      });
  gaps_.update(midpoints_, reach);
}

// Each stone's near list: the stones closer than nearRange_m_ now, ascending.
void ResolvedCoupling::findNearStones() {
  const auto& P = world_.particles();
  nearStones_.assign(P.size(), {});
  for (const dem::ParticlePair& pair : dem::findCandidatePairs(P.position, P.radius, nearRange_m_))
    nearStones_[std::size_t(pair.i)].push_back(pair.j), nearStones_[std::size_t(pair.j)].push_back(pair.i);  // both ascending
}

Eigen::Vector3d ResolvedCoupling::lubricationOn(const dem::Particles& P, std::size_t i, const std::vector<int>& near) {
  Eigen::Vector3d F = Eigen::Vector3d::Zero();
  LubricationParams lp;
  lp.cutoffGap_m = p_.dx_m;  // the lattice resolves the squeeze flow down to about one cell
  forEachGap(P, i, near, lp.cutoffGap_m, [&](long j, double aStar, double h, const Eigen::Vector3d& n, const Eigen::Vector3d& mid) {
    lp.minimumGap_m = p_.lubricationMinGap * aStar;
    const Eigen::Vector3d vj = j >= 0 ? P.velocity[std::size_t(j)] : Eigen::Vector3d::Zero();
    F += lubricationForce(lp, viscosityNear(mid), aStar, h, (P.velocity[i] - vj).dot(n), n);
  });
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
  if (p_.lubrication) prepareLubrication();
  // The lubrication force is re-evaluated in every DEM sub-step from the current gap and
  // velocities: its damping time m / (6 pi mu a^2 / h) falls below the fluid step as h -> h_min
  // (6.6e-4 s against dt = 1.3e-3 s for the ten Cate sphere at h = 0.01 a), so held over the fluid
  // step it overshoots and pumps energy into a stone resting on a wall.
  // Stones leaving at the outlet during the sub-steps are followed by id.
  const double dt = p_.dt_s / subcycles_;
  if (slabs_) {
    subcycleInSlabs(torque, dt);
    return;
  }
  dem::IndexAtStart original(P);
  for (int s = 0; s < subcycles_; ++s) {
    for (std::size_t i = 0; i < P.size(); ++i)
      world_.setExternalForce(i, totalForce_[original[i]] + (p_.lubrication ? lubricationOn(P, i, nearStones_[i]) : Eigen::Vector3d::Zero()),
                              torque[original[i]]);
    world_.step(dt);
    if (original.follow(P) && p_.lubrication) findNearStones();  // the near lists hold indices
  }
}

// The sub-steps on this block's slab of the DEM (coupling/parallel/DemSlabs.h): the same loads on
// the slab's own stones, found by id (k: the index at the step's start, in id order). A stone's
// lubrication partners are those of its near list held here, in id order as in one World (a
// partner within the cut-off is within the halo; the slab refreshes its ghosts' velocities after
// every DEM step, DemSlabs' refreshGhosts).
void ResolvedCoupling::subcycleInSlabs(const std::vector<Eigen::Vector3d>& torque, double dt) {
  const std::vector<std::int64_t> ids = world_.particles().id;
  dem::World& part = slabs_->slabWorld();
  std::unordered_map<std::int64_t, int> held;
  std::vector<int> near;
  for (int s = 0; s < subcycles_; ++s) {
    const dem::Particles& Q = part.particles();
    held.clear();
    for (std::size_t i = 0; i < Q.size(); ++i) held.emplace(Q.id[i], int(i));
    for (std::size_t i = 0; i < Q.size(); ++i) {
      if (part.isGhost(i)) continue;
      const std::size_t k = dem::indexInAscendingIds(ids, Q.id[i]);
      Eigen::Vector3d F = totalForce_[k];
      if (p_.lubrication) {
        near.clear();
        for (const int j : nearStones_[k])
          if (const auto it = held.find(ids[std::size_t(j)]); it != held.end()) near.push_back(it->second);
        F += lubricationOn(Q, i, near);
      }
      part.setExternalForce(i, F, torque[k]);
    }
    slabs_->step(dt);
  }
  slabs_->mirror();
}

const dem::World& ResolvedCoupling::wholeWorld() { return slabs_ ? slabs_->wholeWorld() : world_; }

}  // namespace ballast::coupling
