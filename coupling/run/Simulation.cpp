#include "coupling/run/Simulation.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <vtkXMLImageDataWriter.h>

#include "coupling/output/AtomicFile.h"
#include "coupling/output/Checkpoint.h"
#include "lbm/io/FluidVtk.h"

namespace ballast::coupling {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
const std::vector<std::string> kSeriesColumns = {
    "step", "time_s", "inlet_velocity_m_s", "mass_flux_in_kg_s", "mass_flux_out_kg_s",
    "fluid_mass_kg", "max_velocity_m_s", "cells_at_viscosity_floor", "cells_at_viscosity_cap"};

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

Simulation::Simulation(Scene scene, RunOptions options)
    : scene_(std::move(scene)), derived_(derive(scene_)), options_(std::move(options)), series_(kSeriesColumns),
      pvd_(options_.out / "series.pvd") {
  prepareOutputDirectory(options_.out);
  if (scene_.output.vtkEvery_s > 0.0) prepareOutputDirectory(options_.out / "vtk");
  geometry_ = makeGeometry(scene_, derived_);
  const auto& n = derived_.cells;
  fluid_ = lbm::makeFluid(derived_.model, *geometry_, lbm::Block({n[0], n[1], n[2]}));
  fluid_->initialize([](std::array<int, 3>, double& rho, std::array<double, 3>& u) {
    rho = 1.0;
    u = {0.0, 0.0, 0.0};
  });
  const auto& b = fluid_->block();
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) fluidCells_ += fluid_->flags()[b.index(x, y, z)] == lbm::CellType::Fluid;
  const double dt = derived_.units.dt;
  seriesInterval_ = scene_.output.seriesEvery_s > 0.0 ? interval(scene_.output.seriesEvery_s, dt)
                                                      : std::max<std::int64_t>(1, derived_.steps / 200);
  vtkInterval_ = interval(scene_.output.vtkEvery_s, dt);
  checkpointInterval_ = interval(scene_.output.checkpointEvery_s, dt);
  if (options_.restart) restartFromCheckpoint();
}

void Simulation::applyInlet() {
  const double u = derived_.units.velocity(scene_.inlet(time()));
  fluid_->setInletVelocity({0.0, 0.0, u});
}

void Simulation::sample() {
  const auto& units = derived_.units;
  const auto& b = fluid_->block();
  const double toKgS = units.rho * units.dx * units.dx * units.dx / units.dt;  // lattice mass flux -> kg/s
  const auto stats = lbm::fluidStatistics(*fluid_);
  series_.add({double(fluid_->steps()), time(), scene_.inlet(time()), fluid_->massFluxZ(0) * toKgS,
               fluid_->massFluxZ(b.size[2] - 1) * toKgS, fluid_->totalMass() * units.rho * std::pow(units.dx, 3),
               units.velocityToSI(stats.maxSpeed), double(stats.atFloor), double(stats.atCap)});
}

void Simulation::writeVtk() {
  char name[64];
  std::snprintf(name, sizeof name, "vtk/fluid_%08lld.vti", (long long)fluid_->steps());
  auto image = lbm::fluidToVtk(*fluid_, derived_.units);
  vtkNew<vtkXMLImageDataWriter> writer;
  writeVtkAtomically(options_.out / name, *writer, image);
  pvd_.add(time(), 0, name);
}

void Simulation::writeCheckpoint() {
  series_.flush(options_.out / "series.csv");
  CheckpointData d;
  d.steps = fluid_->steps();
  d.time_s = time();
  d.seriesRows = std::int64_t(series_.rows());
  d.sceneToml = scene_.resolvedToml;
  d.fluid = fluid_->saveState();
  coupling::writeCheckpoint(options_.out / "checkpoint.h5", d);
  lastCheckpointStep_ = d.steps;
}

void Simulation::restartFromCheckpoint() {
  const CheckpointData d = readCheckpoint(options_.out / "checkpoint.h5");
  fluid_->loadState(d.fluid, d.steps);
  series_.load(options_.out / "series.csv", std::size_t(d.seriesRows));
  pvd_.load();
  pvd_.truncateAfter(d.time_s);
  lastCheckpointStep_ = d.steps;
}

std::optional<std::string> Simulation::checkHealth() {
  const double uMax = 0.5;  // lattice units: |u| > 0.5 (Mach 0.87) means the run is lost
  const auto bad = fluid_->findInstability(0.5, 2.0, uMax);
  if (!bad) return std::nullopt;
  const auto& c = bad->cell;
  const double dx = derived_.units.dx;
  std::ostringstream s;
  s << "unstable at step " << fluid_->steps() << " (t = " << time() << " s): " << bad->quantity << " = "
    << bad->value << " (lattice units; allowed " << (bad->quantity == "density" ? "[0.5, 2]" : "<= 0.5")
    << ") in cell (" << c[0] << ", " << c[1] << ", " << c[2] << ") at (" << (c[0] + 0.5) * dx << ", "
    << (c[1] + 0.5) * dx << ", " << (c[2] + 0.5) * dx << ") m";
  if (lastCheckpointStep_ >= 0)
    s << "; the last good checkpoint (step " << lastCheckpointStep_ << ") is " << (options_.out / "checkpoint.h5").string();
  return s.str();
}

void Simulation::progress(bool final) {
  if (options_.quiet) return;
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
  const auto& d = derived_;
  const auto& n = d.cells;
  json j;
  j["scene"] = scene_.name;
  j["status"] = r.status;
  if (!r.message.empty()) j["message"] = r.message;
  j["inputs"] = tomlToJson(scene_.resolvedToml);
  j["derived"] = {{"model", d.model.describe()},
                  {"dx_m", d.units.dx},
                  {"dt_s", d.units.dt},
                  {"cells", {n[0], n[1], n[2]}},
                  {"fluid_cells", fluidCells_},
                  {"steps", d.steps},
                  {"max_inlet_lattice_velocity", d.uMaxLattice},
                  {"max_mach", d.mach},
                  {"tau_min", d.tauMin},
                  {"tau_max", d.tauMax},
                  {"tau_stability_limit", d.tauLimit},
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
  j["results"] = results;
  const double mlups = stepSeconds_ > 0 ? double(fluidCells_) * double(stepsThisRun_) / stepSeconds_ / 1e6 : 0.0;
  j["performance"] = {{"wall_time_s", std::chrono::duration<double>(Clock::now() - start_).count()},
                      {"stepping_time_s", stepSeconds_},
                      {"steps_this_run", stepsThisRun_},
                      {"mlups", mlups}};
  writeTextAtomically(options_.out / "summary.json", j.dump(2) + "\n");
}

RunResult Simulation::run() {
  start_ = lastProgress_ = lastFlush_ = Clock::now();
  RunResult result{0, "completed", ""};
  if (fluid_->steps() == 0) {
    if (vtkInterval_ > 0) writeVtk();
  }
  try {
    while (fluid_->steps() < derived_.steps) {
      applyInlet();
      const auto t0 = Clock::now();
      fluid_->step();
      stepSeconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
      ++stepsThisRun_;
      const std::int64_t s = fluid_->steps();
      if (s % scene_.output.healthEvery == 0 || s == derived_.steps) {
        if (auto problem = checkHealth()) {
          result = {3, "unstable", *problem};
          break;
        }
      }
      if (s % seriesInterval_ == 0 || s == derived_.steps) sample();
      if (vtkInterval_ > 0 && s % vtkInterval_ == 0) writeVtk();
      if (checkpointInterval_ > 0 && s % checkpointInterval_ == 0) writeCheckpoint();
      if (Clock::now() - lastFlush_ > std::chrono::seconds(10)) {
        series_.flush(options_.out / "series.csv");
        lastFlush_ = Clock::now();
      }
      progress(false);
    }
    progress(true);
    series_.flush(options_.out / "series.csv");
  } catch (const OutputError& e) {
    result = {4, "output_error", e.what()};
  }
  writeSummary(result);
  return result;
}

}  // namespace ballast::coupling
