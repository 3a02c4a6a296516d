#include "coupling/unresolved/UnresolvedCoupling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "coupling/unresolved/forces/Lift.h"
#include "coupling/unresolved/forces/SelfInducedVelocity.h"
#include "coupling/unresolved/forces/TurbulentDispersion.h"
#include "lbm/rheology/PowerLawViscosity.h"

namespace ballast::coupling {

namespace {
constexpr double cs2 = 1.0 / 3.0;

}  // namespace

UnresolvedCoupling::UnresolvedCoupling(lbm::Fluid& fluid, dem::World& world, UnresolvedParams params)
    : fluid_(fluid), world_(world), p_(std::move(params)), blocks_(fluid.halo()),
      eps_(fluid.block(), fluid.flags(), p_.voidFraction, blocks_.get()), sums_(blocks_.get()) {
  if (!fluid_.model().volumeAveraged)
    throw std::invalid_argument("unresolved coupling: the fluid model must be volume-averaged");
  if (p_.dx_m <= 0.0 || p_.dt_s <= 0.0) throw std::invalid_argument("unresolved coupling: dx and dt must be > 0");
  if (p_.forces.turbulentDispersion && !fluid_.rans())
    throw std::invalid_argument("unresolved coupling: turbulent dispersion needs the fluid's k-epsilon");
  if (p_.demSlabs && blocks_ && blocks_->blockCount() > 1)
    slabs_ = std::make_unique<DemSlabs>(world_, blocks_, fluid_.block().origin[2]);
  subcycles_ = p_.subcycles > 0 ? p_.subcycles : int(std::ceil(p_.dt_s / world_.stableTimeStep()));
  if (p_.dt_s / subcycles_ > world_.stableTimeStep())
    throw std::invalid_argument("unresolved coupling: dt_fluid / subcycles = " + std::to_string(p_.dt_s / subcycles_) +
                                " s exceeds the DEM's stable time step " + std::to_string(world_.stableTimeStep()) + " s");
}

// New eps from the stones; the change since the last step is the fluid they displaced, given to
// the lattice as a mass source -rho0 d(eps) (rho0 = 1) unless the stones are being placed.
void UnresolvedCoupling::mapVoidFraction(bool placing) {
  spheres_ = latticeSpheres(world_.particles(), p_.origin_m, p_.dx_m, p_.dt_s);
  eps_.map(spheres_);
  const auto& e = eps_.epsilon();
  double* eps = fluid_.volumeFraction();
  double* mass = fluid_.massSource();
  for (std::size_t i = 0; i < e.size(); ++i) {
    mass[i] = placing ? 0.0 : -(e[i] - eps[i]);
    eps[i] = e[i];
  }
}

void UnresolvedCoupling::initializeFluidAtRest() {
  fluid_.initialize([](std::array<int, 3>, double& rho, std::array<double, 3>& u) { rho = 1.0, u = {0.0, 0.0, 0.0}; });
  mapVoidFraction(true);
  pending_.assign(world_.particles().size(), Eigen::Vector3d::Zero());
  seen_.assign(world_.particles().size(), Eigen::Vector3d::Zero());
}

double UnresolvedCoupling::forceScale() const {
  return p_.fluidDensity_kg_m3 * std::pow(p_.dx_m, 4) / (p_.dt_s * p_.dt_s);
}

// The cells the stones need: need_ = 2 in footprints, 1 next to them and, when the ghosts are to
// be filled, in the face planes of linked faces (the neighbours of a footprint cell at a block
// face are the next block's cells); needed_ lists the Fluid ones in grid order.
void UnresolvedCoupling::markNeededCells(bool neighbours) {
  const auto& b = fluid_.block();
  const std::size_t cells = b.cellCount();
  need_.assign(cells, 0);
  for (std::size_t k = 0; k < spheres_.size(); ++k)
    for (std::size_t c : eps_.footprint(k).cell) need_[c] = 2;
  auto neighbour = [&](std::size_t i) { need_[i] = std::max<char>(need_[i], 1); };
  for (std::size_t k = 0; neighbours && k < spheres_.size(); ++k)
    for (std::size_t c : eps_.footprint(k).cell)
      for (int a = 0; a < 3; ++a) {
        int d[3] = {0, 0, 0};
        d[a] = 1;
        neighbour(c + b.offset(d)), neighbour(c - b.offset(d));
      }
  for (int axis = 0; neighbours && axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      if (blocks_->linked(axis, side))  // the face plane sent across `side`: paired with the other side's ghosts
        lbm::forEachGhost(b, axis, 1 - side, [&](std::size_t, std::size_t i) { neighbour(i); });
  // Listed, so that the threads share the needed cells (a bed at the bottom), not the grid.
  const auto& flags = fluid_.flags();
  needed_.clear();
  for (std::size_t i = 0; i < cells; ++i)
    if (need_[i] && flags[i] == lbm::CellType::Fluid) needed_.push_back(i);
}

// The fluid state of the needed cells, once per cell: a footprint of ~200 cells shared by many
// stones would otherwise be evaluated once per stone and neighbour. The velocity is the moments'
// (as the collision's), the shear rate the one the last collision settled on
// (lbm::Fluid::shearRate). With `neighbours`: also the density, the ghosts, and the per-cell table
// of the sampling.
void UnresolvedCoupling::snapshot(bool neighbours) {
  markNeededCells(neighbours);
  const auto& b = fluid_.block();
  const std::size_t cells = b.cellCount();
  for (auto& v : velocity_) v.resize(cells);
  rho_.resize(cells);
  gammaDot_.resize(cells);
  nu_.resize(cells);
  // The apparent (rheological) viscosity: the eddy viscosity of an LES closure is a property of
  // the resolved flow, not of the slurry around a stone.
  const auto& m = fluid_.model();
  const lbm::PowerLawViscosity law = lbm::powerLawOf(m);
#pragma omp parallel for schedule(static)
  for (std::size_t n = 0; n < needed_.size(); ++n) {
    const std::size_t i = needed_[n];
    const std::array<double, 3> u = fluid_.velocity(i);
    if (neighbours && need_[i] == 2) {  // the sampled viscosity: at the collision's shear rate
      gammaDot_[i] = fluid_.shearRate(i);
      nu_[i] = m.powerLaw ? law.nu(gammaDot_[i]) : m.nu;
    }
    for (std::size_t a = 0; a < 3; ++a) velocity_[a][i] = u[a] / eps_.epsilon()[i];
    if (neighbours) rho_[i] = fluid_.density(i);
  }
  if (neighbours) lbm::exchangeFields(b, *blocks_, {&velocity_[0], &velocity_[1], &velocity_[2], &rho_}, haloBuffers_);
  if (neighbours) localFluidOfCells();
}

// What each footprint cell adds to a stone's sums before its weight (fluidAt), once per cell:
// a cell in a bed lies in the footprints of tens of stones.
void UnresolvedCoupling::localFluidOfCells() {
  slot_.resize(need_.size());
  footprintCells_.clear();
  for (std::size_t i : needed_)
    if (need_[i] == 2) slot_[i] = std::uint32_t(footprintCells_.size()), footprintCells_.push_back(i);
  cellFluid_.resize(footprintCells_.size() * sampled());
#pragma omp parallel for schedule(static)
  for (std::size_t n = 0; n < footprintCells_.size(); ++n) fluidAt(footprintCells_[n], &cellFluid_[n * sampled()]);
}

// Whether a neighbour's snapshot holds the fluid there: a Fluid cell, or a ghost the exchange filled.
bool UnresolvedCoupling::known(const lbm::CellFlags& flags, std::size_t i) const {
  const lbm::CellType t = flags[i];
  return t == lbm::CellType::Fluid || t == lbm::CellType::Ghost;
}

Eigen::Vector3d UnresolvedCoupling::velocity(std::size_t i) const {
  return {velocity_[0][i], velocity_[1][i], velocity_[2][i]};
}

// The fluid of cell i as a stone samples it (sampled() values): velocity, vorticity, convective
// acceleration (3 each), viscosity, shear rate and eps, with turbulent dispersion also k and
// epsilon. Derivatives are central differences of the cell values; across a Wall neighbour the
// velocity is the wall's (zero), every other neighbour whose fluid is not known repeats the
// cell's own value.
void UnresolvedCoupling::fluidAt(std::size_t i, double* out) const {
  const auto& b = fluid_.block();
  const auto& flags = fluid_.flags();
  const Eigen::Vector3d ui = velocity(i);
  Eigen::Matrix3d grad;  // grad(a, b) = d u_b / d x_a
  for (int a = 0; a < 3; ++a) {
    int c[3] = {0, 0, 0};
    c[a] = 1;
    Eigen::Vector3d uu[2];
    const std::size_t nb[2] = {i + b.offset(c), i - b.offset(c)};
    for (int k = 0; k < 2; ++k) {
      if (known(flags, nb[k])) uu[k] = velocity(nb[k]);
      else uu[k] = flags[nb[k]] == lbm::CellType::Wall ? Eigen::Vector3d::Zero() : ui;
    }
    grad.row(a) = 0.5 * (uu[0] - uu[1]).transpose();
  }
  const Eigen::Vector3d w(grad(1, 2) - grad(2, 1), grad(2, 0) - grad(0, 2), grad(0, 1) - grad(1, 0));
  const Eigen::Vector3d conv = grad.transpose() * ui;
  for (int a = 0; a < 3; ++a) out[a] = ui[a], out[3 + a] = w[a], out[6 + a] = conv[a];
  out[9] = nu_[i];
  out[10] = gammaDot_[i];
  out[11] = eps_.epsilon()[i];
  if (p_.forces.turbulentDispersion) out[12] = fluid_.rans()->k()[i], out[13] = fluid_.rans()->epsilon()[i];
}

// The footprint's weighted sums of fluidAt, in SI units.
LocalFluid UnresolvedCoupling::localFluid(const double* s) const {
  const double u0 = p_.dx_m / p_.dt_s;            // m/s per lattice speed
  const double nu0 = p_.dx_m * p_.dx_m / p_.dt_s;  // m^2/s per lattice viscosity
  LocalFluid out;
  out.density_kg_m3 = p_.fluidDensity_kg_m3;
  out.velocity = Eigen::Vector3d(s[0], s[1], s[2]) * u0;
  out.vorticity = Eigen::Vector3d(s[3], s[4], s[5]) / p_.dt_s;
  out.convection = Eigen::Vector3d(s[6], s[7], s[8]) * u0 * u0 / p_.dx_m;
  out.viscosity_Pa_s = p_.fluidDensity_kg_m3 * s[9] * nu0;
  out.shearRate_1_s = s[10] / p_.dt_s;
  out.eps = s[11];
  if (p_.forces.turbulentDispersion) out.k_m2_s2 = s[12] * u0 * u0, out.dissipation_m2_s3 = s[13] * u0 * u0 / p_.dt_s;
  return out;
}

void UnresolvedCoupling::sampleFluid() {
  snapshot(true);
  const std::size_t width = sampled();
  all_.resize(spheres_.size());
  for (std::size_t k = 0; k < all_.size(); ++k) all_[k] = k;
  sums_.sum(all_, int(width), [&](std::size_t k) -> const Footprint& { return eps_.footprint(k); },
            [&](std::size_t k, std::size_t n, double* acc) {
              const Footprint& f = eps_.footprint(k);
              const double* v = &cellFluid_[slot_[f.cell[n]] * width];
              for (std::size_t a = 0; a < width; ++a) acc[a] += f.weight[n] * v[a];
            },
            summed_);
  local_.resize(spheres_.size());
  for (std::size_t k = 0; k < spheres_.size(); ++k) local_[k] = localFluid(&summed_[k * width]);
}

// The fluid state a drag law sees at relative velocity r: for a power-law slurry the viscosity
// at the stone's own shear rate (UnresolvedForces::particleShearRate).
LocalFluid UnresolvedCoupling::atSlip(const LocalFluid& f, const StoneKinematics& s, const Eigen::Vector3d& r) const {
  LocalFluid g = f;
  g.velocity = s.velocity + r;
  if (p_.rheology.powerLaw && p_.forces.particleShearRate) {
    const double gp = r.norm() / s.diameter_m;
    g.viscosity_Pa_s = p_.rheology.viscosity(std::sqrt(f.shearRate_1_s * f.shearRate_1_s + gp * gp));
  }
  return g;
}

// beta = |F_d| / |u_s - u_b| of the chosen law at the sampled slip (a zero slip takes the limit).
double UnresolvedCoupling::dragCoefficient(const LocalFluid& f, const StoneKinematics& s, double kernelRadius_m) const {
  Eigen::Vector3d sampled = f.velocity - s.velocity;
  if (!(sampled.norm() > 1e-12)) sampled = Eigen::Vector3d(0.0, 0.0, 1e-12);
  const DragLaw law = p_.forces.drag;
  if (law == DragLaw::Gidaspow) return gidaspowBeta(atSlip(f, s, sampled), s, p_.forces.shape);
  // A single-particle law (Eq. 7, Eq. 7 with shape factors, or the resolved table), with or without
  // the self-induced correction.
  auto single = [&](const LocalFluid& g) {
    return law == DragLaw::Table    ? p_.forces.table->beta(g, s)
           : law == DragLaw::Ganser ? ganserBeta(g, s, p_.forces.shape)
                                    : schillerNaumannBeta(g, s);
  };
  if (!p_.forces.selfInducedCorrection) return single(atSlip(f, s, sampled));
  auto beta = [&](const Eigen::Vector3d& r) { return single(atSlip(f, s, r)); };
  // The self-induced mobility sees the viscosity of the stone's surroundings at its shear rate.
  const Eigen::Vector3d r = undisturbedRelativeVelocity(sampled, atSlip(f, s, sampled), kernelRadius_m, beta);
  return beta(r) * r.norm() / sampled.norm();
}

Eigen::Vector3d UnresolvedCoupling::lifts(const LocalFluid& f, const StoneKinematics& s, Eigen::Vector3d* torque) const {
  Eigen::Vector3d F = Eigen::Vector3d::Zero();
  *torque = Eigen::Vector3d::Zero();
  if (p_.forces.saffman) F += saffmanLift(f, s);
  if (p_.forces.magnus) F += magnusLift(f, s), *torque = rotationalDragTorque(f, s);
  return F;
}

// Turbulent dispersion: stone k's seen fluctuation advances one fluid step.
void UnresolvedCoupling::disperse(std::size_t k, const StoneKinematics& s) {
  const LocalFluid& f = local_[k];
  const double slip = (f.velocity - s.velocity).norm();
  const Eigen::Vector3d xi = standardNormal3(p_.seed, world_.particles().id[k], fluid_.steps());
  seen_[k] = nextSeenFluctuation(seen_[k], f.k_m2_s2, f.dissipation_m2_s3, slip, p_.dt_s, xi);
}

// The fluid's force fields for the next step: the implicit drag (beta, u_b) and the explicit
// source (-lifts - deferred correction of each stone, spread with its weights, plus
// (1 - eps) grad p with grad p = cs2 grad rho by central differences; a non-Fluid neighbour
// counts as the cell itself).
void UnresolvedCoupling::writeFluidFields() {
  const auto& P = world_.particles();
  const auto& b = fluid_.block();
  const auto& flags = fluid_.flags();
  const auto& e = eps_.epsilon();
  const std::size_t cells = b.cellCount(), n = P.size();
  double* S[3] = {fluid_.momentumSource(0), fluid_.momentumSource(1), fluid_.momentumSource(2)};
  double* U[3] = {fluid_.dragVelocity(0), fluid_.dragVelocity(1), fluid_.dragVelocity(2)};
  double* B = fluid_.dragCoefficient();
  std::fill(B, B + cells, 0.0);
  for (int a = 0; a < 3; ++a) std::fill(S[a], S[a] + cells, 0.0), std::fill(U[a], U[a] + cells, 0.0);

  Eigen::Vector3d pressure = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < cells; ++i) {
    if (!(e[i] < 1.0) || flags[i] != lbm::CellType::Fluid) continue;
    const double here = rho_[i];
    for (int a = 0; a < 3; ++a) {
      int c[3] = {0, 0, 0};
      c[a] = 1;
      const std::size_t up = i + b.offset(c), down = i - b.offset(c);
      const double ru = known(flags, up) ? rho_[up] : here;
      const double rd = known(flags, down) ? rho_[down] : here;
      S[a][i] = (1.0 - e[i]) * cs2 * 0.5 * (ru - rd);
      pressure[a] += S[a][i];
    }
  }
  std::vector<double> p{pressure[0], pressure[1], pressure[2]};
  blocks_->sumOverBlocks(p);
  balance_.pressureCorrection = Eigen::Vector3d(p[0], p[1], p[2]) * forceScale();

  beta_.assign(n, 0.0);
  explicit_.assign(n, Eigen::Vector3d::Zero());
  pending_.resize(n, Eigen::Vector3d::Zero());  // stones added since the last step owe nothing
  seen_.resize(n, Eigen::Vector3d::Zero());
  liftsAtStart_.assign(n, Eigen::Vector3d::Zero());
  const double betaScale = p_.fluidDensity_kg_m3 * std::pow(p_.dx_m, 3) / p_.dt_s;  // kg/s per lattice beta
  const double velocityScale = p_.dt_s / p_.dx_m;
  // Per stone, independent (the drag's self-induced iteration and its pow are the costly part);
  // the spreading below stays serial, so the cell sums keep one order for every thread count.
#pragma omp parallel for schedule(dynamic, 4) if (n >= 16)
  for (std::size_t k = 0; k < n; ++k) {
    const StoneKinematics kin{P.velocity[k], P.angularVelocity[k], 2.0 * P.radius[k]};
    Eigen::Vector3d torque;
    liftsAtStart_[k] = lifts(local_[k], kin, &torque);
    const double kernelRadius = P.radius[k] * p_.voidFraction.smoothing;
    if (p_.forces.turbulentDispersion) {  // the drag law sees u + u'; the drag on u' is explicit
      disperse(k, kin);
      LocalFluid seen = local_[k];
      seen.velocity += seen_[k];
      beta_[k] = dragCoefficient(seen, kin, kernelRadius);
      liftsAtStart_[k] += beta_[k] * seen_[k];
    } else {
      beta_[k] = dragCoefficient(local_[k], kin, kernelRadius);
    }
    explicit_[k] = liftsAtStart_[k] + pending_[k];
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Footprint& f = eps_.footprint(k);
    const double bl = beta_[k] / betaScale;
    const Eigen::Vector3d vl = P.velocity[k] * velocityScale, Fl = -explicit_[k] / forceScale();
    for (std::size_t m = 0; m < f.cell.size(); ++m) {
      const std::size_t c = f.cell[m];
      const double w = f.weight[m];
      B[c] += w * bl;
      for (int a = 0; a < 3; ++a) U[a][c] += w * bl * vl[a], S[a][c] += w * Fl[a];
    }
  }
  for (std::size_t c = 0; c < cells; ++c)
    if (B[c] > 0.0)
      for (int a = 0; a < 3; ++a) U[a][c] /= B[c];
}

// The drag the fluid step applied, per stone: beta_i (sum_c w_ic u_c - u_b), u_c the new
// interstitial velocity of the stone's cells.
void UnresolvedCoupling::implicitDragOnStones() {
  const auto& P = world_.particles();
  const double u0 = p_.dx_m / p_.dt_s;
  uNew_.assign(P.size(), Eigen::Vector3d::Zero());
  implicit_.assign(P.size(), Eigen::Vector3d::Zero());
  snapshot(false);
  sums_.sum(all_, 3, [&](std::size_t k) -> const Footprint& { return eps_.footprint(k); },
            [&](std::size_t k, std::size_t n, double* acc) {
              const Footprint& f = eps_.footprint(k);
              for (int a = 0; a < 3; ++a) acc[a] += f.weight[n] * velocity_[std::size_t(a)][f.cell[n]];
            },
            summed_);
  for (std::size_t k = 0; k < P.size(); ++k) {
    uNew_[k] = Eigen::Vector3d(summed_[3 * k], summed_[3 * k + 1], summed_[3 * k + 2]) * u0;
    implicit_[k] = beta_[k] * (uNew_[k] - P.velocity[k]);
  }
}

// The loads of one DEM sub-step on the stones `dem` integrates (a slab's ghosts are its
// neighbours' business): drag re-evaluated from the stone's current velocity, lifts, and the
// step's constant part body_ (buoyancy, convection). k: the stone's index at the step's start.
void UnresolvedCoupling::setSubstepLoads(dem::World& dem, const std::vector<std::int64_t>& idsAtStart) const {
  const auto& P = dem.particles();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (dem.isGhost(i)) continue;
    const std::size_t k = dem::indexInAscendingIds(idsAtStart, P.id[i]);
    const StoneKinematics kin{P.velocity[i], P.angularVelocity[i], 2.0 * P.radius[i]};
    Eigen::Vector3d T;
    const Eigen::Vector3d F = beta_[k] * (uNew_[k] + seen_[k] - kin.velocity) + lifts(local_[k], kin, &T);
    dem.setExternalForce(i, F + body_[k], T);
  }
}

const dem::World& UnresolvedCoupling::wholeWorld() { return slabs_ ? slabs_->wholeWorld() : world_; }

// DEM sub-steps; the mean load of each over them (drag + lifts) is its impulse / dt_fluid less
// the constant part. Stones are followed by id: through the outlet's removals, and with slabs
// through their moves between blocks. With slabs each block integrates the stones of its slab
// and gets the others' state back after the sub-steps (dem/parallel/DistributedWorld.h).
void UnresolvedCoupling::subcycle() {
  const auto& P = world_.particles();
  const std::vector<std::int64_t> ids = P.id;
  if (!std::is_sorted(ids.begin(), ids.end()))
    throw std::logic_error("unresolved coupling: the stones are not in id order");
  body_.assign(ids.size(), Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const double V = M_PI / 6.0 * std::pow(2.0 * P.radius[k], 3);
    if (p_.forces.buoyancy) body_[k] -= V * local_[k].density_kg_m3 * p_.gravity_m_s2;
    if (p_.forces.convection) body_[k] += V * local_[k].density_kg_m3 * local_[k].convection;
  }
  const double dt = p_.dt_s / subcycles_;
  if (slabs_) {
    dem::World& part = slabs_->slabWorld();
    part.clearExternalImpulse();
    for (int s = 0; s < subcycles_; ++s) setSubstepLoads(part, ids), slabs_->step(dt);
    slabs_->mirror();
  } else {
    world_.clearExternalImpulse();
    for (int s = 0; s < subcycles_; ++s) setSubstepLoads(world_, ids), world_.step(dt);
  }
  // What each stone received beyond what the fluid gave (lifts at the step's start, implicit
  // drag); stones that left at the outlet during the sub-steps are in neither sum.
  balance_ = ExchangeBalance{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                             balance_.pressureCorrection};
  pending_.assign(P.size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> seen(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const std::size_t k = dem::indexInAscendingIds(ids, P.id[i]);
    const Eigen::Vector3d received = P.externalImpulse[i] / p_.dt_s - body_[k];
    balance_.toStones += received;
    balance_.fromFluid += explicit_[k] + implicit_[k];
    pending_[i] = received - liftsAtStart_[k] - implicit_[k];
    balance_.pending += pending_[i];
    seen[i] = seen_[k];
  }
  seen_ = std::move(seen);
}

// [anchor count, anchors (centre, radius), pending load of each stone, seen fluctuation of each
// stone]. The anchors are those of the last mapping, which still include a stone removed at the
// outlet during the step after it: a checkpoint written then has one anchor more than stones, and
// the restart must keep it so that the next mapping matches the uninterrupted run's (found by
// run_killed_at_random_moments).
std::vector<double> UnresolvedCoupling::exportState() const {
  std::vector<double> s{double(eps_.anchors().size())};
  for (const LatticeSphere& a : eps_.anchors())
    s.insert(s.end(), {a.centre[0], a.centre[1], a.centre[2], a.radius});
  for (const Eigen::Vector3d& p : pending_) s.insert(s.end(), {p[0], p[1], p[2]});
  for (const Eigen::Vector3d& u : seen_) s.insert(s.end(), {u[0], u[1], u[2]});
  return s;
}

void UnresolvedCoupling::importState(const std::vector<double>& s) {
  const std::size_t n = world_.particles().size();
  const std::size_t a = s.empty() ? 0 : std::size_t(s[0]);
  if (s.empty() || s.size() != 1 + 4 * a + 6 * n)
    throw std::runtime_error("unresolved coupling checkpoint holds " + std::to_string(s.size()) + " values, expected " +
                             std::to_string(1 + 4 * a + 6 * n) + " for " + std::to_string(a) + " anchors and " +
                             std::to_string(n) + " stones");
  std::vector<LatticeSphere> anchors(a);
  for (std::size_t k = 0; k < a; ++k) {
    anchors[k].centre = Eigen::Vector3d(s[1 + 4 * k], s[2 + 4 * k], s[3 + 4 * k]);
    anchors[k].radius = s[4 + 4 * k];
  }
  pending_.assign(n, Eigen::Vector3d::Zero());
  const double* p = s.data() + 1 + 4 * a;
  for (std::size_t k = 0; k < n; ++k) pending_[k] = Eigen::Vector3d(p[3 * k], p[3 * k + 1], p[3 * k + 2]);
  seen_.assign(n, Eigen::Vector3d::Zero());
  const double* u = p + 3 * n;
  for (std::size_t k = 0; k < n; ++k) seen_[k] = Eigen::Vector3d(u[3 * k], u[3 * k + 1], u[3 * k + 2]);
  eps_.restore(anchors);
}

void UnresolvedCoupling::step() {
  mapVoidFraction(false);
  sampleFluid();
  writeFluidFields();
  fluid_.observeNextStep();  // the implicit drag and the next step's sampling read its cells
  fluid_.step();
  implicitDragOnStones();
  subcycle();
}

}  // namespace ballast::coupling
