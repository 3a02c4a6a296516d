#include "coupling/run/Simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include "coupling/analysis/PickUp.h"
#include "coupling/analysis/PumpSizing.h"
#include "coupling/analysis/Stages.h"
#include "coupling/output/AtomicFile.h"
#include "coupling/output/Checkpoint.h"
#include "coupling/output/PieceSummary.h"
#include "coupling/output/StoneForceArrays.h"
#include "coupling/run/BuildInfo.h"
#include "dem/io/ParticleVtk.h"
#include "lbm/Health.h"
#include "lbm/io/FluidVtk.h"

namespace ballast::coupling {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
std::vector<std::string> seriesColumns(const Scene& s) {
  std::vector<std::string> c = {"step", "time_s", "inlet_velocity_m_s", "mass_flux_in_kg_s", "mass_flux_out_kg_s",
                                "fluid_mass_kg", "max_velocity_m_s", "cells_at_viscosity_floor", "cells_at_viscosity_cap"};
  if (s.stones.enabled)
    c.insert(c.end(), {"stones_in_pipe", "residual_mass_fraction", "stone_velocity_z_mean_m_s",
                       "stone_velocity_z_std_m_s", "stones_lifted", "stone_height_max_m", "collisions_total"});
  return c;
}

UnresolvedParams unresolvedParams(const Scene& s, const Derived& d) {
  UnresolvedParams p;
  p.dx_m = d.units.dx;
  p.dt_s = d.units.dt;
  p.fluidDensity_kg_m3 = s.fluid.density_kg_m3;
  p.gravity_m_s2 = Eigen::Vector3d(0.0, 0.0, -kGravity_m_s2);
  p.subcycles = s.coupling.demSubsteps;
  p.demSlabs = s.coupling.demSlabs;
  p.forces.drag = s.coupling.drag == "gidaspow" ? DragLaw::Gidaspow
                  : s.coupling.drag == "table"  ? DragLaw::Table
                  : s.coupling.drag == "ganser" ? DragLaw::Ganser
                                                : DragLaw::SchillerNaumann;
  p.forces.shape = ganserShapeFactors(s.stones.shapeFactor);
  if (p.forces.drag == DragLaw::Table)
    p.forces.table = std::make_shared<const DragTable>(
        DragTable::load(s.coupling.dragTablePath, s.fluid.powerLaw ? s.fluid.n : 1.0));
  p.forces.selfInducedCorrection = s.coupling.selfInducedCorrection;
  p.forces.buoyancy = s.coupling.buoyancy;
  p.forces.convection = s.coupling.convection;
  p.forces.saffman = s.coupling.saffman;
  p.forces.magnus = s.coupling.magnus;
  p.forces.turbulentDispersion = s.coupling.turbulentDispersion;
  p.seed = std::uint64_t(s.stones.seed);
  p.forces.particleShearRate = s.coupling.particleShearRate;
  p.rheology = stoneRheology(s.fluid);
  p.voidFraction.smoothing = s.coupling.kernelRadiusFactor;
  p.voidFraction.minimum = s.coupling.voidFractionMin;
  return p;
}

nlohmann::json tomlToJson(const std::string& toml) {
  std::ostringstream s;
  s << toml::json_formatter{toml::parse(toml)};
  return nlohmann::json::parse(s.str());
}
}  // namespace

Scene restartScene(const fs::path& dir, const std::vector<std::string>& overrides) {
  const auto cp = readCheckpoint(dir / "checkpoint.h5");
  auto reader = CaseReader::fromString(cp.sceneToml, overrides, (dir / "checkpoint.h5").string());
  return readScene(reader);
}

std::int64_t Simulation::interval(double every_s, double dt) {
  if (every_s <= 0.0) return 0;
  return std::max<std::int64_t>(1, std::llround(every_s / dt));
}

Simulation::Simulation(Scene scene, RunOptions options, const Decompose& decompose)
    : scene_(std::move(scene)), derived_(derive(scene_)), options_(std::move(options)), series_(seriesColumns(scene_)),
      pvd_(options_.out / "series.pvd") {
  prepareOutputDirectory(options_.out);
  if (scene_.output.vtkEvery_s > 0.0) prepareOutputDirectory(options_.out / "vtk");
  geometry_ = makeGeometry(scene_, derived_);
  const std::array<int, 3>& n = derived_.cells;
  if (decompose) halo_ = decompose(geometry_->periodic());
  if (blocks() > 1 && scene_.stones.enabled && scene_.coupling.resolved && geometry_->periodic()[2])
    throw CaseError("[stones] of the resolved route (coupling.route = \"resolved\") in a domain periodic along z on " +
                    std::to_string(blocks()) + " MPI ranks: the spheres are not wrapped across the periodic face "
                    "(docs/scaling.md); run it on one rank (plain `ballast run`), or with an inlet and an outlet");
  for (int r = 0; halo_ && r < blocks(); ++r)  // the flux series reads two planes of one block
    if (halo_->blockOf(r, n).size[2] < 2)
      throw CaseError("the pipe's " + std::to_string(n[2]) + " planes over " + std::to_string(blocks()) +
                      " MPI ranks leave a block with fewer than 2 (allowed: at most " + std::to_string(n[2] / 2) + " ranks)");
  fluid_ = lbm::makeFluid(derived_.model, *geometry_, halo_ ? halo_->blockOf(halo_->rank(), n) : lbm::Block(n), halo_);
  fluid_->initialize([](std::array<int, 3>, double& rho, std::array<double, 3>& u) {
    rho = 1.0;
    u = {0.0, 0.0, 0.0};
  });
  const auto& b = fluid_->block();
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) fluidCells_ += fluid_->flags()[b.index(x, y, z)] == lbm::CellType::Fluid;
  fluidCells_ = std::size_t(sumOverBlocks(double(fluidCells_)));
  const double dt = derived_.units.dt;
  seriesInterval_ = scene_.output.seriesEvery_s > 0.0 ? interval(scene_.output.seriesEvery_s, dt)
                                                      : std::max<std::int64_t>(1, derived_.steps / 200);
  vtkInterval_ = interval(scene_.output.vtkEvery_s, dt);
  checkpointInterval_ = interval(scene_.output.checkpointEvery_s, dt);
  std::optional<CheckpointData> checkpoint;
  if (options_.restart) {
    checkpoint = readCheckpoint(checkpointPath());
    if (checkpoint->blocks != blocks())
      throw OutputError(checkpointPath().string() + ": written by a run on " + std::to_string(checkpoint->blocks) +
                        " block(s) (MPI ranks), this one has " + std::to_string(blocks()) + ": restart with mpirun -np " +
                        std::to_string(checkpoint->blocks));
    if (maxOverBlocks(double(checkpoint->steps)) != -maxOverBlocks(-double(checkpoint->steps)))
      throw OutputError((options_.out / "checkpoint*.h5").string() + ": the blocks' checkpoint files hold different "
                        "steps (a run stopped while writing them): no consistent restart point");
    // The populations are in the lattice units of the checkpoint's dt. A dt taken from
    // lattice.target_mach moves when an override changes the peak inlet velocity (a longer
    // run.end_time_s under a ramp): refused, not silently reinterpreted.
    const double dtSaved = checkpoint->steps > 0 ? checkpoint->time_s / double(checkpoint->steps) : derived_.units.dt;
    if (std::abs(dtSaved - derived_.units.dt) > 1e-9 * dtSaved) {
      char dt[32];
      std::snprintf(dt, sizeof dt, "%.17g", dtSaved);
      throw CaseError("the restart would change dt from " + std::string(dt) + " s to " + std::to_string(derived_.units.dt) +
                      " s (lattice.target_mach follows the peak inlet velocity up to run.end_time_s): add --set "
                      "lattice.dt_s=" + dt + " to continue (it takes precedence over lattice.target_mach)");
    }
  }
  if (scene_.stones.enabled) buildStones(checkpoint ? &*checkpoint : nullptr);
  if (checkpoint) restartFromCheckpoint(*checkpoint);
}

// The stone group and the unresolved coupling; on a restart the stones come from the checkpoint
// (before the coupling counts its DEM sub-steps from them).
void Simulation::buildStones(const CheckpointData* restart) {
  stones_ = std::make_unique<StoneGroup>(scene_, derived_, restart != nullptr);
  if (restart) {
    if (!restart->world)
      throw OutputError((options_.out / "checkpoint.h5").string() + ": holds no stones, but the scene has [stones]");
    stones_->world().importState(*restart->world);
  }
  if (scene_.coupling.resolved) {
    ResolvedParams p;
    p.dx_m = derived_.units.dx;
    p.dt_s = derived_.units.dt;
    p.fluidDensity_kg_m3 = scene_.fluid.density_kg_m3;
    p.gravity_m_s2 = Eigen::Vector3d(0.0, 0.0, -kGravity_m_s2);
    p.boundary = scene_.coupling.bouzidi ? SphereBoundary::Bouzidi : SphereBoundary::Simple;
    p.subcycles = scene_.coupling.demSubsteps;
    p.averageTwoSteps = scene_.coupling.averageTwoSteps;
    p.lubrication = scene_.coupling.lubrication;
    p.walls = stones_->walls();
    p.demSlabs = scene_.coupling.demSlabs;
    resolved_ = std::make_unique<ResolvedCoupling>(*fluid_, stones_->world(), p);
    return;
  }
  // Every block holds every stone (a replicated DEM, UnresolvedCoupling.h).
  coupling_ = std::make_unique<UnresolvedCoupling>(*fluid_, stones_->world(), unresolvedParams(scene_, derived_));
  coupling_->initializeFluidAtRest();
}

void Simulation::applyInlet() {
  const double u = derived_.units.velocity(scene_.inlet(time()));
  fluid_->setInletVelocity({0.0, 0.0, u});
}

// The mass the next streaming moves across the face between the first two interior planes and
// across the face between the last two (global z, z + 1; summed from the block that holds both).
std::array<double, 2> Simulation::faceFluxes() const {
  const auto& units = derived_.units;
  const auto& b = fluid_->block();
  const double toKgS = units.rho * units.dx * units.dx * units.dx / units.dt;  // lattice mass flux -> kg/s
  auto fluxZ = [&](int zGlobal) {
    const int z = zGlobal - b.origin[2];
    return sumOverBlocks(z >= 0 && z + 1 < b.size[2] ? fluid_->massFluxZ(z) : 0.0) * toKgS;
  };
  return {fluxZ(0), fluxZ(derived_.cells[2] - 2)};
}

void Simulation::sample() {
  const auto& units = derived_.units;
  const auto stats = lbm::fluidStatistics(*fluid_);
  // The flux columns are the mean of two consecutive steps. Where tau is close to 1/2 one step's
  // face flux carries the lattice's odd-even mode, alternating in sign from step to step and from
  // face to face: in the clear 2 m water pipe (k-epsilon, 15 mm cells, tau 0.500012) the last face
  // read 30.73 and 32.10 kg/s on two consecutive steps for 31.42 kg/s in, and their mean 31.415
  // (tests/lbm/test_inlet_flux.cpp). One step alone had mass_flux_mismatch read 3.4 % at steady state.
  const std::array<double, 2> now = faceFluxes();
  const double in = 0.5 * (fluxBeforeSample_[0] + now[0]), out = 0.5 * (fluxBeforeSample_[1] + now[1]);
  std::vector<double> row = {double(fluid_->steps()), time(), scene_.inlet(time()), in, out,
                             sumOverBlocks(fluid_->totalMass()) * units.rho * std::pow(units.dx, 3),
                             units.velocityToSI(maxOverBlocks(stats.maxSpeed)), sumOverBlocks(double(stats.atFloor)),
                             sumOverBlocks(double(stats.atCap))};
  if (stones_) {
    const StoneSample s = stones_->sample();
    row.insert(row.end(), {s.inPipe, s.residualMassFraction, s.meanVz_m_s, s.stdVz_m_s, s.lifted, s.maxHeight_m,
                           s.collisions});
  }
  series_.add(row);
}

// One .vti, or on several blocks one .vti piece per block and the .pvti that joins them
// (coupling/output/PieceSummary.h), written by block 0 once every piece exists.
void Simulation::writeVtk() {
  char name[64];
  std::snprintf(name, sizeof name, "vtk/fluid_%08lld", (long long)fluid_->steps());
  const std::string base = name;
  if (blocks() == 1) {
    vtkNew<vtkXMLImageDataWriter> writer;
    writeVtkAtomically(options_.out / (base + ".vti"), *writer, lbm::fluidToVtk(*fluid_, derived_.units));
    pvd_.add(time(), 0, base + ".vti");
  } else {
    const std::array<int, 3>& whole = derived_.cells;
    auto piece = lbm::fluidToVtk(*fluid_, derived_.units, halo_.get(), whole);  // collective: shared planes
    auto pieceFile = [&](int r) { return base + "_b" + std::to_string(r) + ".vti"; };
    vtkNew<vtkXMLImageDataWriter> writer;
    writeVtkAtomically(options_.out / pieceFile(halo_->rank()), *writer, piece);
    sumOverBlocks(0.0);  // every piece exists before the summary names it
    if (root()) {
      std::vector<ImagePiece> pieces;
      for (int r = 0; r < blocks(); ++r)
        pieces.push_back({halo_->blockOf(r, whole), fs::path(pieceFile(r)).filename().string()});
      writePieceSummary(options_.out / (base + ".pvti"), *piece, pieces, whole);
      pvd_.add(time(), 0, base + ".pvti");
    }
  }
  if (stones_ && root()) {  // every block holds the same stones
    std::snprintf(name, sizeof name, "vtk/stones_%08lld.vtp", (long long)fluid_->steps());
    vtkNew<vtkXMLPolyDataWriter> stoneWriter;
    const auto poly = dem::particlePolyData(stones_->world().particles());
    if (coupling_) addUnresolvedStoneArrays(*poly, *coupling_, stones_->world().particles());
    writeVtkAtomically(options_.out / name, *stoneWriter, poly);
    pvd_.add(time(), 1, name);
  }
}

fs::path Simulation::checkpointPath() const {
  return options_.out / (root() ? std::string("checkpoint.h5") : "checkpoint.b" + std::to_string(halo_->rank()) + ".h5");
}

void Simulation::writeCheckpoint() {
  if (root()) series_.flush(options_.out / "series.csv");
  CheckpointData d;
  d.steps = fluid_->steps();
  d.time_s = time();
  d.seriesRows = std::int64_t(series_.rows());
  d.blocks = blocks();
  d.sceneToml = scene_.resolvedToml;
  d.fluid = fluid_->saveState();
  if (stones_) {
    d.world = (coupling_ ? coupling_->wholeWorld() : resolved_->wholeWorld()).exportState();  // collective with DEM slabs
    d.coupling = {stones_->bedTopCentre_m()};
    const auto c = coupling_ ? coupling_->exportState() : resolved_->exportState();
    d.coupling.insert(d.coupling.end(), c.begin(), c.end());
  }
  coupling::writeCheckpoint(checkpointPath(), d);
  lastCheckpointStep_ = d.steps;
}

void Simulation::restartFromCheckpoint(const CheckpointData& d) {
  fluid_->loadState(d.fluid, d.steps);
  if (stones_) {
    if (d.coupling.empty()) throw OutputError((options_.out / "checkpoint.h5").string() + ": no coupling state");
    stones_->setBedTopCentre(d.coupling[0]);
    const std::vector<double> state(d.coupling.begin() + 1, d.coupling.end());
    if (coupling_) coupling_->importState(state);
    else resolved_->importState(state);
  }
  series_.load(options_.out / "series.csv", std::size_t(d.seriesRows));
  if (root()) {
    pvd_.load();
    pvd_.truncateAfter(d.time_s);
  }
  lastCheckpointStep_ = d.steps;
}

// A stone faster than the fluid's limit (|u| <= 0.5 dx/dt) or not finite, as "stone ... " text.
std::optional<std::string> Simulation::stoneInstability(double uMax_m_s) const {
  if (!stones_) return std::nullopt;
  const auto& P = stones_->world().particles();
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double v = P.velocity[i].norm();
    if (P.position[i].allFinite() && std::isfinite(v) && v <= uMax_m_s) continue;
    std::ostringstream s;
    s << "stone " << P.id[i] << ": speed " << v << " m/s (allowed <= " << uMax_m_s << " m/s, the fluid's 0.5 dx/dt) at ("
      << P.position[i][0] << ", " << P.position[i][1] << ", " << P.position[i][2] << ") m";
    return s.str();
  }
  return std::nullopt;
}

std::optional<std::string> Simulation::checkHealth() {
  const lbm::HealthLimits limits;
  const auto bad = lbm::findInstability(*fluid_, limits);
  const auto stone = bad ? std::nullopt : stoneInstability(limits.uMax * derived_.units.dx / derived_.units.dt);
  if (blocks() > 1) {  // every block stops with the message of the first block that found a problem
    const int none = blocks();
    const int first = int(-maxOverBlocks(-double(bad || stone ? halo_->rank() : none)));
    if (first == none) return std::nullopt;
    const auto local = halo_->rank() == first ? healthMessage(bad, stone) : std::string();
    return halo_->broadcast(local, first);
  }
  if (!bad && !stone) return std::nullopt;
  return healthMessage(bad, stone);
}

std::string Simulation::healthMessage(const std::optional<lbm::Instability>& bad,
                                      const std::optional<std::string>& stone) const {
  const double dx = derived_.units.dx;
  std::ostringstream s;
  s << "unstable at step " << fluid_->steps() << " (t = " << time() << " s): ";
  if (bad) {
    const auto& c = bad->cell;
    s << lbm::describe(*bad) << " at (" << (c[0] + 0.5) * dx << ", " << (c[1] + 0.5) * dx << ", " << (c[2] + 0.5) * dx << ") m";
  } else {
    s << *stone;
  }
  if (blocks() > 1) s << " (block " << halo_->rank() << " of " << blocks() << ")";
  if (lastCheckpointStep_ >= 0)
    s << "; the last good checkpoint (step " << lastCheckpointStep_ << ") is " << (options_.out / "checkpoint.h5").string()
      << (blocks() > 1 ? " with one checkpoint.bN.h5 per further block" : "");
  return s.str();
}

void Simulation::progress(bool final) {
  if (options_.quiet || !root()) return;
  const auto now = Clock::now();
  if (!final && now - lastProgress_ < std::chrono::seconds(2)) return;
  lastProgress_ = now;
  const double frac = double(fluid_->steps()) / double(std::max<std::int64_t>(1, derived_.steps));
  const double mlups = stepSeconds_ > 0 ? double(fluidCells_) * double(stepsThisRun_) / stepSeconds_ / 1e6 : 0.0;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double done = double(stepsThisRun_), left = double(derived_.steps - fluid_->steps());
  const double eta = done > 0 ? elapsed / done * left : 0.0;
  std::fprintf(stderr, "\r[%5.1f%%] t = %.4g / %.4g s  %.1f MLUPS  ETA %.0f s   %s", 100 * frac, time(),
               scene_.endTime_s, mlups, eta, final ? "\n" : "");
  std::fflush(stderr);
}

void Simulation::writeSummary(const RunResult& r) {
  using nlohmann::json;
  json rans(nullptr);  // reduced over the blocks, so every block takes part before block 0 writes
  if (const lbm::KEpsilonTransport* t = fluid_->rans()) {
    const lbm::RansStatistics& st = t->statistics();
    const double wallCells = sumOverBlocks(double(st.wallCells));
    rans = {{"eddy_viscosity_max_m2_s", derived_.units.viscosityToSI(maxOverBlocks(st.nuTMax))},
            {"cells_at_eddy_viscosity_cap", sumOverBlocks(double(st.cellsAtCap))},
            {"wall_y_star_mean", wallCells > 0 ? sumOverBlocks(st.yPlusMean * double(st.wallCells)) / wallCells : 0.0},
            {"transport_substeps", st.subSteps}};
  }
  const double clamped = coupling_ ? sumOverBlocks(double(coupling_->voidFraction().clampedCells())) : 0.0;
  // Stones that changed rank in the DEM sub-steps (coupling.dem_decomposition = "slabs").
  const double slabMoves = coupling_ ? sumOverBlocks(double(coupling_->stonesMoved()))
                           : resolved_ ? sumOverBlocks(double(resolved_->stonesMoved())) : 0.0;
  if (!root()) return;
  const auto& d = derived_;
  const auto& n = d.cells;
  json j;
  j["scene"] = scene_.name;
  j["status"] = r.status;
  const BuildInfo build = buildInfo();
  j["build"] = {{"commit", build.commit}, {"build_type", build.buildType}, {"compiler", build.compiler}};
  if (!r.message.empty()) j["message"] = r.message;
  j["inputs"] = tomlToJson(scene_.resolvedToml);
  j["derived"] = {{"model", d.model.describe()},
                  {"dx_m", d.units.dx},
                  {"dt_s", d.units.dt},
                  {"cells", {n[0], n[1], n[2]}},
                  {"fluid_cells", fluidCells_},
                  {"blocks", blocks()},
                  {"steps", d.steps},
                  {"max_inlet_lattice_velocity", d.uMaxLattice},
                  {"max_mach", d.mach},
                  {"tau_min", d.tauMin},
                  {"tau_max", d.tauMax},
                  {"tau_stability_limit", d.tauLimit},
                  {"mach_stability_limit", d.machLimit},
                  {"stones_volume_fraction", d.solidFraction},
                  {"memory_MiB", d.memoryBytes / 1048576.0},
                  {"warnings", d.warnings}};
  if (d.model.powerLaw) {
    j["derived"]["nu_floor_lattice"] = d.model.nuMin;
    j["derived"]["nu_cap_lattice"] = d.model.nuMax;
    j["derived"]["tau_at_floor"] = d.tauFloor;
    j["derived"]["tau_at_cap"] = d.tauCap;
    j["derived"]["shear_rate_floor_1_s"] = d.gammaFloor_1_s;
    j["derived"]["shear_rate_cap_1_s"] = d.gammaCap_1_s;
  }
  json results;
  results["steps_done"] = fluid_->steps();
  results["time_s"] = time();
  if (series_.rows() > 0) {
    const auto& last = series_.row(series_.rows() - 1);
    for (std::size_t c = 0; c < series_.columns().size(); ++c) results["last_" + series_.columns()[c]] = last[c];
    const double in = last[3], out = last[4];
    if (std::abs(in) > 0) results["mass_flux_mismatch"] = std::abs(out - in) / std::abs(in);
  }
  if (stones_) {
    const auto& st = scene_.stones;
    const double d = st.diameter_m;
    j["derived"]["stones"] = {{"diameter_m", d},
                              {"diameter_cells", d / derived_.units.dx},
                              {"kernel_radius_cells", 0.5 * d * scene_.coupling.kernelRadiusFactor / derived_.units.dx},
                              {"inserted_mass_kg", stones_->world().removal().inserted_mass_kg},
                              {"route", resolved_ ? "resolved" : "unresolved"},
                              {"dem_substeps", resolved_ ? resolved_->subcycles() : coupling_->subcycles()},
                              {"dem_decomposition", scene_.coupling.demSlabs && blocks() > 1 ? "slabs" : "replicated"},
                              {"dem_dt_s", derived_.units.dt / (resolved_ ? resolved_->subcycles() : coupling_->subcycles())},
                              {"dem_stable_dt_s", stones_->world().stableTimeStep()},
                              {"settle_time_s", stones_->settleTime_s()},
                              {"bed_top_centre_m", stones_->bedTopCentre_m()}};
    const StoneSample s = stones_->sample();
    results["stones_in_pipe"] = s.inPipe;
    results["residual_mass_fraction"] = s.residualMassFraction;
    results["collisions_total"] = s.collisions;
    if (coupling_) results["cells_at_void_fraction_minimum"] = std::llround(clamped);
    if (scene_.coupling.demSlabs && blocks() > 1) results["dem_slab_moves"] = std::llround(slabMoves);
    results["pickup"] = pickUpJson();
  }
  if (!rans.is_null()) results["rans"] = rans;
  j["results"] = results;
  const double mlups = stepSeconds_ > 0 ? double(fluidCells_) * double(stepsThisRun_) / stepSeconds_ / 1e6 : 0.0;
  j["performance"] = {{"wall_time_s", std::chrono::duration<double>(Clock::now() - start_).count()},
                      {"stepping_time_s", stepSeconds_},
                      {"steps_this_run", stepsThisRun_},
                      {"mlups", mlups}};
  writeTextAtomically(options_.out / "summary.json", j.dump(2) + "\n");
}

// The columns of the series so far that the pick-up rules read (coupling/analysis/PickUp.h).
StoneSeries Simulation::stoneSeries() const {
  StoneSeries s;
  s.time_s = series_.column("time_s");
  s.inlet_m_s = series_.column("inlet_velocity_m_s");
  s.residualMassFraction = series_.column("residual_mass_fraction");
  s.meanVz_m_s = series_.column("stone_velocity_z_mean_m_s");
  s.lifted = series_.column("stones_lifted");
  return s;
}

// analysis.stop_at_pickup: why the run ends now, once the scene's pick-up (one stone: lifted;
// a group: 80 % of the mass out) is analysis.stop_delay_s behind; empty while it goes on.
std::optional<std::string> Simulation::pickUpStop() const {
  if (!stones_) return std::nullopt;
  const PickUp p = detectPickUp(stoneSeries());
  const std::optional<PickUpEvent>& e = pickUpOf(p, scene_.stones.single());
  if (!e || time() < e->time_s + scene_.stopDelay_s - 0.5 * derived_.units.dt) return std::nullopt;
  char buf[200];
  std::snprintf(buf, sizeof buf, "stopped at t = %.4g s, %g s after the %s at t = %.4g s (analysis.stop_at_pickup)",
                time(), scene_.stopDelay_s, pickUpName(scene_.stones.single()), e->time_s);
  return std::string(buf);
}

// The pick-up events of the series so far (coupling/analysis/PickUp.h); null where not reached.
nlohmann::json Simulation::pickUpJson() const {
  const StoneSeries s = stoneSeries();
  const PickUp p = detectPickUp(s);
  nlohmann::json stages = nlohmann::json::array();
  if (scene_.inlet.kind == lbm::InletLaw::Kind::Staircase)
    for (const StageRange& r : classifyStages(s, series_.column("stones_in_pipe")))
      stages.push_back({{"stage", r.stage}, {"from_inlet_m_s", r.fromInlet_m_s}, {"to_inlet_m_s", r.toInlet_m_s}});
  auto event = [](const std::optional<PickUpEvent>& e) {
    return e ? nlohmann::json{{"time_s", e->time_s}, {"inlet_velocity_m_s", e->inlet_m_s}} : nlohmann::json(nullptr);
  };
  nlohmann::json pump(nullptr);
  if (p.lifted) {
    const PumpSizing ps = sizePump(p.lifted->inlet_m_s, scene_.pumpMargin, scene_.domain.diameter_m);
    pump = {{"margin", scene_.pumpMargin}, {"min_slurry_velocity_m_s", ps.minVelocity_m_s}, {"pump_flow_m3_h", ps.flow_m3_h},
            {"rule", "u_min = (1 + analysis.pump_margin) x single-stone pick-up; Q = u_min pi D^2 / 4"}};
  }
  return {{"onset", event(p.onset)}, {"single_stone_lifted", event(p.lifted)}, {"pump", pump},
          {"group_80_percent_out", event(p.transported)},
          {"stages", stages},
          {"rules", "coupling/analysis/PickUp.h: onset = mean v_z > 0.02 m/s for 0.1 s; single = a stone one lift "
                    "height above the bed top moving up; group = residual mass < 20 %"}};
}

std::string Simulation::pickUpReport() const {
  const nlohmann::json p = pickUpJson();
  std::string out;
  auto line = [&](const char* label, const nlohmann::json& e) {
    char buf[160];
    if (e.is_null()) std::snprintf(buf, sizeof buf, "%-22s not reached by t = %.4g s\n", label, time());
    else std::snprintf(buf, sizeof buf, "%-22s %.3f m/s (inlet, at t = %.4g s)\n", label, e["inlet_velocity_m_s"].get<double>(),
                       e["time_s"].get<double>());
    out += buf;
  };
  line("pick-up onset", p["onset"]);
  line("pick-up (single)", p["single_stone_lifted"]);
  line("pick-up (group, 80 %)", p["group_80_percent_out"]);
  if (!p["pump"].is_null()) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "pump                   >= %.2f m/s (margin %.0f %%), >= %.0f m^3/h in D = %g m\n",
                  p["pump"]["min_slurry_velocity_m_s"].get<double>(), 100.0 * scene_.pumpMargin,
                  p["pump"]["pump_flow_m3_h"].get<double>(), scene_.domain.diameter_m);
    out += buf;
  }
  return out;
}

RunResult Simulation::run() {
  start_ = lastProgress_ = lastFlush_ = Clock::now();
  RunResult result{0, "completed", ""};
  if (fluid_->steps() == 0) {
    if (vtkInterval_ > 0) writeVtk();
  }
  const auto sampled = [&](std::int64_t s) { return s % seriesInterval_ == 0 || s == derived_.steps; };
  const auto framed = [&](std::int64_t s) { return vtkInterval_ > 0 && s % vtkInterval_ == 0; };
  try {
    while (fluid_->steps() < derived_.steps) {
      applyInlet();
      // Steps whose end is sampled or written keep the populations they collide (Fluid::cell).
      const std::int64_t next = fluid_->steps() + 1;
      if (sampled(next) || framed(next)) fluid_->observeNextStep();
      if (sampled(next)) fluxBeforeSample_ = faceFluxes();  // from the populations, so a restart has it too
      const auto t0 = Clock::now();
      if (coupling_) coupling_->step();
      else if (resolved_) resolved_->step();
      else fluid_->step();
      stepSeconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
      ++stepsThisRun_;
      const std::int64_t s = fluid_->steps();
      if (s % scene_.output.healthEvery == 0 || s == derived_.steps) {
        if (auto problem = checkHealth()) {
          result = {3, "unstable", *problem};
          break;
        }
      }
      if (sampled(s)) sample();
      if (framed(s)) writeVtk();
      if (sampled(s) && scene_.stopAtPickUp) {
        // Every block decides from the same series; the reduction keeps them together regardless.
        const std::optional<std::string> why = pickUpStop();
        if (maxOverBlocks(why ? 1.0 : 0.0) > 0.0) {
          result.message = why ? *why : "stopped with the other blocks at the pick-up (analysis.stop_at_pickup)";
          break;
        }
      }
      if (checkpointInterval_ > 0 && s % checkpointInterval_ == 0) writeCheckpoint();
      if (root() && Clock::now() - lastFlush_ > std::chrono::seconds(10)) {
        series_.flush(options_.out / "series.csv");
        lastFlush_ = Clock::now();
      }
      progress(false);
    }
    progress(true);
    if (root()) series_.flush(options_.out / "series.csv");
  } catch (const OutputError& e) {
    if (blocks() > 1) throw;  // met by this block alone: the caller ends every block (app/main.cpp)
    result = {4, "output_error", e.what()};
  } catch (const std::runtime_error& e) {  // a stone left the grid, a DEM step was refused, ...
    result = {3, "unstable", "at step " + std::to_string(fluid_->steps()) + " (t = " + std::to_string(time()) +
                                 " s): " + e.what() +
                                 (lastCheckpointStep_ >= 0 ? "; the last good checkpoint is " +
                                                                 (options_.out / "checkpoint.h5").string()
                                                           : std::string())};
  }
  writeSummary(result);
  return result;
}

}  // namespace ballast::coupling
