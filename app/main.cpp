// ballast: command-line front end. `ballast run CASE.toml`, `ballast check CASE.toml`,
// `ballast drag --re 1,10,100 --cells-per-diameter 8,16 --n 1,0.5 --out DIR` (resolved drag table),
// `ballast sweep CASE.toml --vary key=v1,v2 [--vary ...] --out DIR` (a family of scenes, resumable),
// `ballast report DIR` (Markdown + PNG report of the runs under DIR, tools/report/report.py).
// Built a second time as `ballast-mpi` (BALLAST_WITH_MPI, where OpenMPI is found): under
// `mpirun -np N ballast-mpi run CASE` the fluid is split along the pipe axis into N blocks.
#include <CLI/CLI.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "coupling/analysis/PickUpEstimate.h"
#include "coupling/output/AtomicFile.h"
#include "coupling/resolved/drag/FixedSphereDrag.h"
#include "coupling/run/BuildInfo.h"
#include "coupling/run/Simulation.h"
#include "coupling/run/Sweep.h"
#include "coupling/scene/CaseReader.h"
#include "coupling/scene/Derived.h"
#include "coupling/scene/Scene.h"
#include "lbm/io/FluidVtk.h"
#ifdef BALLAST_WITH_MPI
#include <mpi.h>

#include "lbm/parallel/MpiPlaneExchange.h"
#endif

using namespace ballast;
namespace fs = std::filesystem;

namespace {

// Run-time estimate: the scene itself, run here for its first steps (boundaries, stones,
// coupling, series and output included) in a scratch folder. A probe of 10 steps and a longer one
// (2 s more) separate the cost per step from the cost per run (the first and the final output):
// total = set-up + per run + steps x per step.
struct RunTimeEstimate {
  double setupSeconds = 0.0, perRunSeconds = 0.0, stepSeconds = 0.0;
  std::int64_t probeSteps = 0;
  std::size_t fluidCells = 0;
  double seconds(double steps) const { return setupSeconds + perRunSeconds + stepSeconds * steps; }
};

RunTimeEstimate estimateRunTime(const coupling::Scene& s, const coupling::Derived& d) {
  const fs::path scratch = fs::temp_directory_path() / ("ballast-check-" + std::to_string(::getpid()));
  RunTimeEstimate e;
  auto probe = [&](std::int64_t steps) {  // seconds of run() for `steps` steps
    coupling::Scene p = s;
    p.endTime_s = double(steps) * d.units.dt;
    p.dt_s = d.units.dt;  // the whole run's dt (a target Mach would see only the probe's inlet speeds)
    const auto t0 = std::chrono::steady_clock::now();
    coupling::Simulation sim(p, {scratch, /*quiet=*/true, /*restart=*/false});
    const auto t1 = std::chrono::steady_clock::now();
    sim.run();
    const auto t2 = std::chrono::steady_clock::now();
    e.setupSeconds = std::chrono::duration<double>(t1 - t0).count();
    e.fluidCells = lbm::fluidStatistics(sim.fluid()).fluidCells;
    e.probeSteps = steps;
    return std::chrono::duration<double>(t2 - t1).count();
  };
  const std::int64_t n1 = std::min<std::int64_t>(10, d.steps);
  const double t1 = probe(n1);
  e.stepSeconds = t1 / double(n1);
  // Longer probes (x4 each) until the steps beyond the first probe took 2 s, or the whole run.
  for (std::int64_t n = 4 * n1; n1 < d.steps; n *= 4) {
    n = std::min<std::int64_t>(n, d.steps);
    const double t = probe(n);
    e.stepSeconds = std::max(0.0, (t - t1) / double(n - n1));
    e.perRunSeconds = std::max(0.0, t1 - e.stepSeconds * double(n1));
    if (t - t1 >= 2.0 || n == d.steps) break;
  }
  fs::remove_all(scratch);
  return e;
}

int check(const coupling::Scene& s) {
  const coupling::Derived d = coupling::derive(s);
  const auto& n = d.cells;
  std::printf("scene            %s\n", s.name.c_str());
  std::printf("model            %s\n", d.model.describe().c_str());
  std::printf("dx               %.6g m\n", d.units.dx);
  std::printf("dt               %.6g s%s\n", d.units.dt, s.dt_s > 0 ? "" : " (from lattice.target_mach)");
  std::printf("grid             %d x %d x %d = %.4g cells\n", n[0], n[1], n[2], double(n[0]) * n[1] * n[2]);
  std::printf("steps            %lld to t = %.6g s\n", d.steps, s.endTime_s);
  std::printf("inlet            %s\n", s.inlet.describe().c_str());
  std::printf("max Mach         %.4f (lattice velocity %.4f; limit %.3f)\n", d.mach, d.uMaxLattice, s.maxMach);
  if (d.model.powerLaw) {
    std::printf("viscosity        power law K = %g Pa s^n, n = %g, floor %g Pa s (above %.4g 1/s), cap %g Pa s (below %.4g 1/s)\n",
                s.fluid.K_Pa_sn, s.fluid.n, s.fluid.floor_Pa_s, d.gammaFloor_1_s, s.fluid.cap_Pa_s, d.gammaCap_1_s);
    std::printf("lattice nu       %.6g (floor) .. %.6g (cap)\n", d.model.nuMin, d.model.nuMax);
    std::printf("tau              %.6f (floor) .. %.6f (cap)\n", d.tauFloor, d.tauCap);
  } else {
    std::printf("lattice nu       %.6g\n", d.model.nu);
    std::printf("tau              %.6f\n", d.tauNewtonian);
  }
  if (d.model.les && d.model.lesModel == lbm::LesModel::Smagorinsky)
    std::printf("LES              Smagorinsky Cs = %.3g (adds to tau where sheared)\n", d.model.smagorinsky);
  if (d.model.les && d.model.lesModel == lbm::LesModel::Wale)
    std::printf("LES              WALE Cw = %.3g (nu_t from the last step's velocity gradient; 0 in pure shear, "
                "no margin at the viscosity floor)\n", d.model.wale);
  if (d.model.rans.model != lbm::RansModel::None)
    std::printf("RANS             %s: inlet intensity %.3g, length scale %.3g cells, nu_t <= %.3g (tau <= %.3f); "
                "k, eps, nu_t per cell at run time (docs/turbulence.md)\n",
                d.model.rans.model == lbm::RansModel::KEpsilon ? "k-epsilon with log-law wall functions"
                                                              : "low-Re k-epsilon (Lam-Bremhorst)",
                d.model.rans.inletIntensity, d.model.rans.inletLengthScale, d.model.rans.nuTMax,
                0.5 + 3.0 * d.model.rans.nuTMax);
  std::printf("stability map    tau >= %.7f, Mach <= %.2f for this operator%s (docs/stability.md); this scene: tau %.7f "
              "(margin %.3g x in tau - 1/2), Mach %.3f (margin %.3g x)\n",
              d.tauLimit, d.machLimit, d.model.les || d.model.rans.model != lbm::RansModel::None ? " with an eddy viscosity" : "",
              d.tauMin, (d.tauMin - 0.5) / (d.tauLimit - 0.5), d.mach, d.machLimit / d.mach);
  std::printf("memory           %.1f MiB (%.0f B per cell)\n", d.memoryBytes / 1048576.0, d.bytesPerCell);
  const RunTimeEstimate e = estimateRunTime(s, d);
  std::printf("run time         ~%.3g s (set-up %.3g s + per run %.3g s + %lld steps x %.3g ms, probed here on the "
              "scene's first 10 and %lld steps; %.2f MLUPS over the fluid cells)\n",
              e.seconds(double(d.steps)), e.setupSeconds, e.perRunSeconds, (long long)d.steps, e.stepSeconds * 1e3,
              (long long)e.probeSteps, double(e.fluidCells) / e.stepSeconds / 1e6);
  if (s.stones.enabled) {
    std::printf("stones           %.0f of d = %g m (%.3g cells), rho %g kg/m^3, on a screen at %g m\n", d.stoneCount,
                s.stones.diameter_m, d.stoneDiameterCells, s.stones.density_kg_m3, s.stones.screenHeight_m);
    const coupling::PickUpEstimate pe = coupling::estimatePickUp(s);
    const coupling::Settling& st = pe.settling;
    std::printf("settling         u_t = %.3g m/s (one stone in the still fluid, Eqs. 6-8: mu %.3g Pa s at u_t/d, Re %.3g); "
                "expected %s ", st.velocity_m_s, st.viscosity_Pa_s, st.reynolds, coupling::pickUpName(s.stones.single()));
    if (pe.pickUp_s)
      std::printf("near t = %.4g s (coupling/analysis/PickUpEstimate.h)\n", *pe.pickUp_s);
    else
      std::printf("after t = %g s: not in this run\n", s.endTime_s);
    if (s.stopAtPickUp) {
      std::printf("stop             %g s after the %s (analysis.stop_at_pickup): the run time above, to t = %g s, is "
                  "an upper bound", s.stopDelay_s, coupling::pickUpName(s.stones.single()), s.endTime_s);
      if (pe.stop_s)
        std::printf("; expected end near t = %.4g s, ~%.3g s of run time", *pe.stop_s,
                    e.seconds(std::ceil(*pe.stop_s / d.units.dt)));
      std::printf("\n");
    }
    if (s.coupling.resolved) {
      std::printf("coupling         resolved: %s bounce-back with momentum exchange%s\n",
                  s.coupling.bouzidi ? "Bouzidi" : "simple", s.coupling.lubrication ? ", lubrication below one cell" : "");
    } else {
      std::printf("coupling         unresolved: drag %s%s%s, kernel radius %.3g cells (~%.0f cells per stone)\n",
                  s.coupling.drag.c_str(), s.coupling.selfInducedCorrection ? " + self-induced velocity correction" : "",
                  s.coupling.turbulentDispersion ? " + turbulent dispersion (k-epsilon random walk)" : "",
                  d.kernelRadiusCells, d.kernelCells);
      // Measured: a 30 kg group of 30 mm stones lifting, 57 ms per step for 801 x 243 kernel cells.
      std::printf("coupling cost    ~%.3g s per fluid step while all stones move (0.3 us per kernel cell on 2 cores)\n",
                  d.stoneCount * d.kernelCells * 0.3e-6);
    }
  }
  for (const auto& w : d.warnings) std::printf("warning          %s\n", w.c_str());
  return 0;
}

// The MPI ranks of this process: size 1 without MPI. `decompose` splits the pipe axis over them.
struct Ranks {
  int rank = 0, size = 1;
  coupling::Decompose decompose;
};

Ranks mpiRanks() {
  Ranks r;
#ifdef BALLAST_WITH_MPI
  MPI_Comm_rank(MPI_COMM_WORLD, &r.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &r.size);
  if (r.size > 1)
    r.decompose = [n = r.size](std::array<bool, 3> periodic) -> lbm::HaloPtr {
      return std::make_shared<lbm::MpiPlaneExchange>(MPI_COMM_WORLD, std::array<int, 3>{1, 1, n}, periodic);
    };
#endif
  return r;
}

// An error one rank met alone (a piece it could not write) would leave the others waiting in the
// next exchange: on several ranks it ends the whole job.
int stopAll(const Ranks& ranks, int code) {
#ifdef BALLAST_WITH_MPI
  if (ranks.size > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  (void)ranks;
  return code;
}

// Measured (docs/speed-vs-error.md, Re 300): TRT and BGK drag runs without LES diverged in the inlet
// plane at tau <= 0.519 (Re 100 at 8 cells, Re 300 at 8 and 16, lattice speeds 0.04-0.08) and ran at
// tau >= 0.538; the regularized operator ran them all.
void warnIfDragLatticeDiverges(const coupling::DragCase& c) {
  const double tau = 0.5 + 3.0 * coupling::dragLattice(c).model.nu;
  if (c.n != 1.0 || c.les || c.collision == lbm::CollisionKind::Regularized || tau >= 0.53) return;
  std::fprintf(stderr,
               "ballast: warning: drag Re %g at %g cells per diameter relaxes at tau = %.4f: below 0.53 the %s "
               "runs measured so far diverged at the inlet (docs/speed-vs-error.md); --collision regularized "
               "ran them (TRT: --trt-magic 0.1 ran Re 100 at tau 0.519, not Re 300 at 0.506)\n",
               c.re, c.cellsPerDiameter, tau, c.collision == lbm::CollisionKind::TRT ? "TRT" : "BGK");
}

int cli(int argc, char** argv, const Ranks& ranks) {
  CLI::App app{"ballast: pick-up velocity of coarse ballast in vertical slurry pipes (LBM + DEM)"};
  const coupling::BuildInfo build = coupling::buildInfo();
  app.set_version_flag("--version", std::string("ballast ") + build.commit + " (" + build.buildType + ", " + build.compiler + ")");
  app.require_subcommand(1);
  std::string casePath, outDir = "out", restartDir;
  std::vector<std::string> overrides;
  bool quiet = false;

  auto* run = app.add_subcommand("run", "run a scene");
  run->add_option("case", casePath, "case file (TOML)");
  run->add_option("--set", overrides, "override a key: section.key=value (repeatable)");
  run->add_option("--out", outDir, "output folder (default: out)");
  run->add_option("--restart", restartDir, "continue the run in this folder from its checkpoint.h5");
  run->add_flag("-q,--quiet", quiet, "no progress line");

  auto* chk = app.add_subcommand("check", "validate a scene and print what it derives");
  chk->add_option("case", casePath, "case file (TOML)")->required();
  chk->add_option("--set", overrides, "override a key: section.key=value (repeatable)");

  // Drag calibration of the resolved route: one fixed sphere per (Re, n, D) -> DIR/drag.csv.
  std::vector<double> dragRe{1, 10, 100}, dragD{8, 16}, dragN{1};
  coupling::DragCase dragBase;
  bool dragSimple = false;
  long dragVtkEvery = 0;
  auto* drag = app.add_subcommand("drag", "fixed-sphere drag table (resolved route) -> OUT/drag.csv");
  drag->add_option("--re", dragRe, "particle Reynolds numbers (Re_PL for n < 1)")->delimiter(',');
  drag->add_option("--cells-per-diameter", dragD, "resolutions")->delimiter(',');
  drag->add_option("--n", dragN, "power-law indices (1: Newtonian)")->delimiter(',');
  drag->add_option("--width", dragBase.widthDiameters, "periodic box width W / D");
  drag->add_option("--length", dragBase.lengthDiameters, "inlet-outlet length L / D");
  drag->add_option("--vtk-every", dragVtkEvery, "write the flow every N steps (OUT/re<Re>_n<n>_d<D>/series.pvd; units D, U)")
      ->check(CLI::NonNegativeNumber);
  drag->add_option("--offset", dragBase.offsetCells, "sphere centre off the axis along x, in cells (seeds shedding)")
      ->check(CLI::Range(-0.5, 0.5));
  drag->add_option("--tolerance", dragBase.tolerance, "relative tolerance of both stopping rules (default 2e-3)")
      ->check(CLI::Range(1e-12, 0.5));
  drag->add_option("--max-steps", dragBase.maxSteps, "stop a case after N steps (default 200000)")->check(CLI::PositiveNumber);
  drag->add_option("--max-velocity", dragBase.maxVelocity, "lattice inlet speed cap U (Mach sqrt(3) U; default 0.08)")
      ->check(CLI::Range(0.001, 0.2));
  drag->add_flag("--les", dragBase.les, "LES closure (Re ~ 1000): Smagorinsky, or --les-model wale");
  drag->add_option("--les-model", dragBase.lesModel, "with --les: smagorinsky (default) or wale")
      ->transform(CLI::CheckedTransformer(std::map<std::string, lbm::LesModel>{
          {"smagorinsky", lbm::LesModel::Smagorinsky}, {"wale", lbm::LesModel::Wale}}, CLI::ignore_case));
  drag->add_flag("--absorbing-outlet", dragBase.absorbingOutlet, "outlet that lets plane pressure waves out instead of reflecting them");
  drag->add_flag("--simple", dragSimple, "simple bounce-back instead of Bouzidi");
  drag->add_option("--trt-magic", dragBase.trtMagic, "TRT's Lambda = (tau+ - 1/2)(tau- - 1/2) (default 3/16)")
      ->check(CLI::Range(1e-3, 1.0));
  drag->add_option("--collision", dragBase.collision, "collision operator: bgk, trt (default) or regularized")
      ->transform(CLI::CheckedTransformer(std::map<std::string, lbm::CollisionKind>{
          {"bgk", lbm::CollisionKind::BGK}, {"trt", lbm::CollisionKind::TRT},
          {"regularized", lbm::CollisionKind::Regularized}}, CLI::ignore_case));
  drag->add_option("--precision", dragBase.precision, "population storage: double (default) or single")
      ->transform(CLI::CheckedTransformer(std::map<std::string, lbm::Precision>{
          {"double", lbm::Precision::Double}, {"single", lbm::Precision::Single}}, CLI::ignore_case));
  drag->add_option("--out", outDir, "output folder (default: out)");

  std::vector<std::string> varyArgs;
  auto* sweep = app.add_subcommand("sweep", "run a family of scenes -> OUT/runs/*, OUT/sweep.csv (resumes)");
  sweep->add_option("case", casePath, "case file (TOML)")->required();
  sweep->add_option("--vary", varyArgs, "section.key=v1,v2,... (repeatable: the cartesian product)")->required();
  sweep->add_option("--set", overrides, "override a key in every run: section.key=value (repeatable)");
  sweep->add_option("--out", outDir, "output folder (default: out)");
  sweep->add_flag("-q,--quiet", quiet, "no per-run lines");

  std::string reportDir, paperToml;
  auto* report = app.add_subcommand("report", "Markdown report with plots of the runs under DIR (python3 + matplotlib)");
  report->add_option("dir", reportDir, "a sweep folder or any folder of run folders")->required();
  report->add_option("--paper", paperToml, "paper reference values (default: ../shared/reference/paper.toml)");

  CLI11_PARSE(app, argc, argv);
  if (ranks.size > 1 && !run->parsed()) {
    if (ranks.rank == 0) std::fprintf(stderr, "ballast: error: only `run` uses several MPI ranks (%d here); run the "
                                              "other subcommands with plain `ballast`\n", ranks.size);
    return 2;
  }
  try {
    if (sweep->parsed()) {
      coupling::SweepOptions o;
      o.casePath = casePath;
      o.overrides = overrides;
      for (const auto& a : varyArgs) o.vary.push_back(coupling::parseSweepAxis(a));
      o.out = outDir;
      o.quiet = quiet;
      return coupling::runSweep(o);
    }
    if (report->parsed()) {
      // The report is a Python script (matplotlib); Debian's /usr/bin/python3 has it.
      const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
      auto quote = [](const std::string& x) {
        std::string q = "'";
        for (char c : x) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return q + "'";
      };
      std::string cmd = python + " " + quote(std::string(BALLAST_SOURCE_DIR) + "/tools/report/report.py") + " " + quote(reportDir);
      if (!paperToml.empty()) cmd += " --paper " + quote(paperToml);
      const int rc = std::system(cmd.c_str());
      return rc == 0 ? 0 : (WIFEXITED(rc) ? WEXITSTATUS(rc) : 1);
    }
    if (drag->parsed()) {
      coupling::prepareOutputDirectory(outDir);
      if (dragSimple) dragBase.boundary = coupling::SphereBoundary::Simple;
      std::vector<coupling::DragCase> cases;
      std::vector<coupling::DragResult> results;
      bool unstable = false;  // exit 3 after the table, as for `ballast run`
      for (double n : dragN)
        for (double d : dragD)
          for (double re : dragRe) {
            coupling::DragCase c = dragBase;
            c.re = re, c.n = n, c.cellsPerDiameter = d;
            cases.push_back(c);
            warnIfDragLatticeDiverges(c);
            char folder[96];
            std::snprintf(folder, sizeof folder, "re%g_n%g_d%g", re, n, d);
            const coupling::DragOutput output{(fs::path(outDir) / folder).string(), dragVtkEvery};
            results.push_back(coupling::runFixedSphereDrag(
                c,
                [&](long step, double cd) {
                  std::printf("  Re %g n %g D %g, step %ld: Cd of the last batch %.4f\n", re, n, d, step, cd);
                  std::fflush(stdout);
                },
                output));
            const auto& r = results.back();
            if (!r.instability.empty()) {
              std::fprintf(stderr, "ballast: drag Re %g n %g D %g: %s (%.0f s)\n", re, n, d, r.instability.c_str(),
                           r.wallSeconds);
              unstable = true;
            }
            std::printf("Re %g n %g D %g: Cd %.4f +- %.2f %% ref %.4f error %+.2f %% (%ld steps, %s, %.0f s)\n", re, n, d,
                        r.cd, 100 * r.uncertainty, r.referenceCd, 100 * r.error, r.steps,
                        r.converged() ? coupling::dragRuleName(r.rule) : "NOT converged", r.wallSeconds);
            coupling::writeDragTable((fs::path(outDir) / "drag.csv").string(), cases, results);  // after each row
          }
      return unstable ? 3 : 0;
    }
    if (chk->parsed()) {
      auto reader = coupling::CaseReader::fromFile(casePath, overrides);
      return check(coupling::readScene(reader));
    }
    coupling::RunOptions opt;
    opt.quiet = quiet || ranks.rank != 0;
    coupling::Scene scene;
    if (!restartDir.empty()) {
      opt.out = restartDir;
      opt.restart = true;
      scene = coupling::restartScene(restartDir, overrides);
    } else {
      if (casePath.empty()) throw coupling::CaseError("run needs a case file (or --restart DIR)");
      opt.out = outDir;
      auto reader = coupling::CaseReader::fromFile(casePath, overrides);
      scene = coupling::readScene(reader);
    }
    coupling::Simulation sim(std::move(scene), opt, ranks.decompose);
    const auto r = sim.run();
    if (r.exitCode != 0) {
      if (ranks.rank == 0) std::fprintf(stderr, "ballast: %s\n", r.message.c_str());
    } else if (!opt.quiet) {
      std::printf("done: %s/summary.json, VTK series %s/series.pvd (report: ballast report %s)\n", opt.out.string().c_str(),
                  opt.out.string().c_str(), opt.out.string().c_str());
      if (sim.stones()) std::printf("%s", sim.pickUpReport().c_str());
      if (!r.message.empty()) std::printf("%s\n", r.message.c_str());  // e.g. analysis.stop_at_pickup
    }
    return r.exitCode;
  } catch (const coupling::CaseError& e) {  // every rank reads the same case: all of them stop here
    if (ranks.rank == 0) std::fprintf(stderr, "ballast: error: %s\n", e.what());
    return 2;
  } catch (const coupling::OutputError& e) {
    std::fprintf(stderr, "ballast: output error: %s\n", e.what());
    return stopAll(ranks, 4);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ballast: error: %s\n", e.what());
    return stopAll(ranks, 1);
  }
}

}  // namespace

int main(int argc, char** argv) {
#ifdef BALLAST_WITH_MPI
  MPI_Init(&argc, &argv);
  const Ranks ranks = mpiRanks();
  const int rc = cli(argc, argv, ranks);
  MPI_Finalize();
  return rc;
#else
  return cli(argc, argv, mpiRanks());
#endif
}
