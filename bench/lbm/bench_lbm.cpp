// bench_lbm: how fast the fluid core runs on this machine, against the memory-bandwidth roofline.
//
// In one run:
//   (a) memory bandwidth, STREAM-like copy and triad over three arrays far larger than any cache,
//       with ordinary stores and with non-temporal (streaming) stores, 1 and 2 threads, best of
//       several repetitions;
//   (b) MLUPS (million fluid-cell updates per second, whole Fluid::step) of a periodic box for
//       every collision operator x lattice x precision x rheology, 1 and 2 threads;
//   (c) each MLUPS as a fraction of the roofline MLUPS = roofline bandwidth / bytesPerCellUpdate();
//   (d) a size sweep of TRT D3Q19 double (64^3 .. 256^3);
//   (e) the in-place (AA) step against a step that keeps its input in a second lattice (what
//       two-lattice streaming costs; Fluid::observeNextStep), same Fluid, same collision.
//
// Byte-counting convention (the same for the bandwidth and for the kernel):
//   bytes are what actually crosses the memory bus. An ordinary store to a line not in cache first
//   reads the line (write-allocate), so the ordinary-store copy c[i] = a[i] moves 24 B per element
//   (8 read a + 8 read c for the allocate + 8 written c) and triad a = b + s c moves 32 B. STREAM's
//   own convention (16 B and 24 B) is printed too. Non-temporal stores bypass the allocate, so the
//   streaming-store copy moves 16 B and triad 24 B (printed to show that they are slower here).
//   The kernel uses ordinary stores, so its roofline bandwidth is the ordinary-store copy in actual
//   bytes, and its bytes are Fluid::bytesPerCellUpdate() = 2 Q sizeof(T) + 1 for the in-place AA
//   step (read, written back to the same lines, flag; +24 B with a shear-rate state). A step into
//   the second lattice moves Q sizeof(T) more (its write-allocate), counted in (e).
#include <immintrin.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "Bandwidth.h"

#include "lbm/Fluid.h"
#include "lbm/grid/Halo.h"
#include "lbm/geometry/Box.h"
#include "lbm/grid/PdfField.h"
#include "lbm/lattice/D3Q19.h"

using namespace ballast::lbm;
using namespace ballast::bench;
using nlohmann::json;

namespace {

struct Options {
  bool quick = false;
  bool stream = true;
  bool models = true;
  bool sweep = true;
  bool inPlace = true;
  std::string json;
  std::string filter;  // substring of FluidModel::describe()
  std::vector<int> threads{1, 2};
  int size = 128;
  std::vector<int> sweepSizes{64, 96, 128, 192, 256};
  double minSeconds = 0.4;  // per timed repetition
  int reps = 3;
  std::string peer;  // bench/peer/run_rrze.sh (or another runner printing "MLUPS=")
};

std::vector<int> parseList(const char* s) {
  std::vector<int> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::stoi(item));
  return v;
}

void usage() {
  std::puts(
      "bench_lbm [--quick] [--json FILE] [--size N] [--threads 1,2] [--sweep 64,128,...]\n"
      "          [--filter TEXT] [--reps R] [--seconds S] [--no-stream] [--no-models] [--no-sweep]\n"
      "          [--no-in-place] [--peer bench/peer/run_rrze.sh]\n"
      "  --no-in-place  skip (e), the in-place step against one that keeps its input\n"
      "  MLUPS/cpu: updates per CPU-second per thread (std::clock), less sensitive to other load\n"
      "  --quick    64^3 box, 32..64^3 sweep, smaller arrays and fewer repetitions (CI smoke test)\n"
      "  --filter   only models whose description contains TEXT, e.g. \"D3Q19 TRT double, Newtonian\"\n"
      "  --peer     after each thread count of TRT D3Q19 double, run this peer runner on the same box\n"
      "             (SIZE, THREADS, REPS in its environment) and print ours / peer");
}

// ---------------------------------------------------------------- (a) memory bandwidth: Bandwidth.h

// ---------------------------------------------------------------- (b) MLUPS

struct ModelCase {
  LatticeKind lattice;
  CollisionKind collision;
  Precision precision;
  bool nonNewtonian;  // power-law + Smagorinsky
};

FluidModel modelFor(const ModelCase& c) {
  FluidModel m;
  m.lattice = c.lattice;
  m.collision = c.collision;
  m.precision = c.precision;
  m.nu = 0.02;
  if (c.nonNewtonian) {
    m.powerLaw = true;
    m.powerLawK = 0.01;
    m.powerLawN = 0.6;
    m.nuMin = 1e-3;
    m.nuMax = 0.3;
    m.les = true;
    m.smagorinsky = 0.17;
  }
  return m;
}

struct RunResult {
  std::string name;
  int n, threads;
  double mlups, bytesPerCell, cpuMlups;
  bool stable;
};

// A decaying shear wave plus a transverse perturbation, so the shear-dependent models see a
// non-trivial, space-varying shear rate (and the Newton solver does real iterations).
void initShearWave(Fluid& f, int n) {
  const double k = 2.0 * M_PI / n;
  f.initialize([k](std::array<int, 3> g, double& rho, std::array<double, 3>& u) {
    rho = 1.0;
    u = {0.03 * std::sin(k * g[2]), 0.01 * std::cos(k * g[0]), 0.005 * std::sin(k * g[1])};
  });
}

// keep: every step keeps its input (Fluid::observeNextStep), as two-lattice streaming does.
RunResult runModel(const FluidModel& m, int n, int threads, const Options& o, bool keep = false) {
  omp_set_num_threads(threads);
  const Block block({n, n, n});
  const Box box({n, n, n}, {true, true, true});
  auto fluid = makeFluid(m, box, block);
  initShearWave(*fluid, n);
  auto step = [&] {
    if (keep) fluid->observeNextStep();
    fluid->step();
  };
  // Warm-up: the page faults of both lattices, the caches, and the start from equilibrium. A
  // power law's Newton solve starts from each cell's last shear rate; in the first ~6 steps the
  // non-equilibrium stress is still building up and most cells need the scalar solve (64^3, 2
  // threads, 2026-12-25: 94 % of the cells deferred in steps 0-3, 52 % in step 4, 5 % in step 5,
  // under 0.4 % from step 6 on), which a run leaves behind at its start.
  for (int w = 0; w < 10; ++w) step();
  double t = omp_get_wtime();
  step();
  const double t1 = std::max(omp_get_wtime() - t, 1e-6);
  const int steps = std::max(2, int(o.minSeconds / t1));
  double best = 1e30, bestCpu = 1e30;
  for (int r = 0; r < o.reps; ++r) {
    t = omp_get_wtime();
    const std::clock_t c0 = std::clock();
    for (int s = 0; s < steps; ++s) step();
    best = std::min(best, (omp_get_wtime() - t) / steps);
    bestCpu = std::min(bestCpu, double(std::clock() - c0) / CLOCKS_PER_SEC / steps / threads);
  }
  const double cells = double(block.interiorCount());
  // A kept input adds the write-allocate of the second lattice, Q sizeof(T).
  const double keptBytes = double(fluid->lattice().Q) * (m.precision == Precision::Double ? 8 : 4);
  const double bytes = fluid->bytesPerCellUpdate() + (keep ? keptBytes : 0.0);
  RunResult res{m.describe() + (keep ? ", input kept" : ""), n, threads, cells / best / 1e6, bytes,
                cells / bestCpu / 1e6, true};
  res.stable = !fluid->findInstability(0.5, 1.5, 0.5).has_value();
  return res;
}

// Share of a TRT D3Q19 double step spent in the periodic halo (pack, self-exchange, unpack), for the notes.
double periodicCopySeconds(int n) {
  const Block block({n, n, n});
  PdfField<D3Q19, double> f(block);
  const PopulationView<D3Q19, double> v(f, Layout::Collided, block);
  PeriodicSelf periodic({true, true, true});
  HaloBuffers buffers;
  exchangePopulations(block, periodic, v, buffers);
  double best = 1e30;
  for (int r = 0; r < 5; ++r) {
    const double t = omp_get_wtime();
    exchangePopulations(block, periodic, v, buffers);
    best = std::min(best, omp_get_wtime() - t);
  }
  return best;
}

// The peer's MLUPS on an n^3 box with the given threads: runs the runner script, which prints a
// line "... MLUPS=X" (bench/peer/run_rrze.sh: RRZE lbm-benchmark-kernels aa-vec-soa, D3Q19 TRT).
double peerMlups(const std::string& runner, int n, int threads, int reps) {
  const std::string cmd = "SIZE=" + std::to_string(n) + " THREADS=" + std::to_string(threads) +
                          " REPS=" + std::to_string(reps) + " " + runner + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return 0.0;
  char line[512];
  double mlups = 0.0;
  while (std::fgets(line, sizeof line, p)) {
    if (line[0] == '#') continue;
    if (const char* m = std::strstr(line, "MLUPS=")) mlups = std::atof(m + 6);
    else std::fputs(line, stdout);  // the runner's errors
  }
  pclose(p);
  return mlups;
}

const char* collisionName(CollisionKind c) {
  return c == CollisionKind::BGK ? "BGK" : c == CollisionKind::TRT ? "TRT" : "Regularized";
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        usage();
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--quick") {
      o.quick = true;
      o.size = 64;
      o.sweepSizes = {32, 48, 64};
      o.minSeconds = 0.05;
      o.reps = 2;
    } else if (a == "--json") o.json = next();
    else if (a == "--size") o.size = std::stoi(next());
    else if (a == "--threads") o.threads = parseList(next());
    else if (a == "--sweep") o.sweepSizes = parseList(next());
    else if (a == "--filter") o.filter = next();
    else if (a == "--reps") o.reps = std::stoi(next());
    else if (a == "--seconds") o.minSeconds = std::stod(next());
    else if (a == "--no-stream") o.stream = false;
    else if (a == "--no-models") o.models = false;
    else if (a == "--no-sweep") o.sweep = false;
    else if (a == "--no-in-place") o.inPlace = false;
    else if (a == "--peer") o.peer = next();
    else {
      usage();
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  json out;
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3)
    std::printf("load average at start: %.2f %.2f %.2f on %d hardware threads (others' work skews timings)\n\n",
                load[0], load[1], load[2], omp_get_num_procs());
  out["load_average_at_start"] = {load[0], load[1], load[2]};
  out["convention"] =
      "bandwidth = actual bus bytes (ordinary-store copy 24 B/elem incl. write-allocate, streaming-store copy 16 "
      "B/elem); roofline bandwidth = ordinary-store copy; roofline MLUPS = roofline bandwidth / bytesPerCellUpdate() "
      "(2 Q sizeof(T) + 1 [+24 shear state]: in-place read and write, flag; + Q sizeof(T) write-allocate when the "
      "input is kept)";

  // (a) bandwidth, per thread count.
  std::vector<StreamResult> bw;
  const std::size_t arrayBytes = (o.quick ? 64u : 256u) << 20;
  if (o.stream) {
    std::printf("== Memory bandwidth: 3 arrays x %zu MiB, best of %d; GB/s = 1e9 B/s ==\n", arrayBytes >> 20,
                o.quick ? 3 : 10);
    std::printf("%7s | %21s | %10s | %21s | %10s | %9s\n", "threads", "copy  STREAM / +WA", "copy NT",
                "triad STREAM / +WA", "triad NT", "roofline");
    for (int t : o.threads) {
      bw.push_back(measureBandwidth(t, arrayBytes, o.quick ? 3 : 10));
      const auto& r = bw.back();
      std::printf("%7d | %9.1f / %9.1f | %10.1f | %9.1f / %9.1f | %10.1f | %9.1f\n", t, r.copySTREAM(), r.copyGBs(),
                  r.copyNTGBs(), r.triadSTREAM(), r.triadGBs(), r.triadNTGBs(), r.roofline());
      out["bandwidth"].push_back({{"threads", t},
                                  {"array_MiB", arrayBytes >> 20},
                                  {"copy_stream_convention_GBs", r.copySTREAM()},
                                  {"copy_with_write_allocate_GBs", r.copyGBs()},
                                  {"copy_nontemporal_GBs", r.copyNTGBs()},
                                  {"triad_stream_convention_GBs", r.triadSTREAM()},
                                  {"triad_with_write_allocate_GBs", r.triadGBs()},
                                  {"triad_nontemporal_GBs", r.triadNTGBs()},
                                  {"roofline_GBs", r.roofline()}});
    }
    std::printf("(STREAM: 16/24 B per element as STREAM counts; +WA: 24/32 B, the write-allocate read counted;\n"
                " NT: streaming stores, no write-allocate. roofline = copy +WA: the kernel stores ordinarily.)\n\n");
  }
  auto roofFor = [&](int threads) {
    for (const auto& r : bw)
      if (r.threads == threads) return r.roofline();
    return 0.0;
  };

  auto report = [&](const RunResult& r, const char* section) {
    const double roofBW = roofFor(r.threads);
    const double roofMLUPS = roofBW > 0 ? roofBW * 1e3 / r.bytesPerCell : 0.0;
    const double frac = roofMLUPS > 0 ? r.mlups / roofMLUPS : 0.0;
    std::printf("%-58s %4d^3 %2d | %8.1f | %8.1f | %6.0f | %8.1f | %5.1f %%%s\n", r.name.c_str(), r.n, r.threads,
                r.mlups, r.cpuMlups, r.bytesPerCell, roofMLUPS, 100.0 * frac, r.stable ? "" : "  UNSTABLE");
    std::fflush(stdout);
    out[section].push_back({{"model", r.name},
                            {"n", r.n},
                            {"threads", r.threads},
                            {"MLUPS", r.mlups},
                            {"MLUPS_per_cpu_second", r.cpuMlups},
                            {"bytes_per_cell_update", r.bytesPerCell},
                            {"roofline_MLUPS", roofMLUPS},
                            {"roofline_fraction", frac},
                            {"achieved_GBs_min_bytes", r.mlups * r.bytesPerCell / 1e3},
                            {"stable", r.stable}});
  };
  const char* header = "%-58s %6s %2s | %8s | %8s | %6s | %8s | %7s\n";

  // (b, c) every model.
  if (o.models) {
    std::printf("== MLUPS, periodic %d^3 box, whole Fluid::step, best of %d ==\n", o.size, o.reps);
    std::printf(header, "model", "box", "th", "MLUPS", "MLUPS/cpu", "B/cell", "roof", "of roof");
    for (auto lat : {LatticeKind::D3Q19, LatticeKind::D3Q27})
      for (auto coll : {CollisionKind::BGK, CollisionKind::TRT, CollisionKind::Regularized})
        for (auto prec : {Precision::Double, Precision::Single})
          for (bool nn : {false, true}) {
            const FluidModel m = modelFor({lat, coll, prec, nn});
            if (!o.filter.empty() && m.describe().find(o.filter) == std::string::npos) continue;
            for (int t : o.threads) {
              const RunResult r = runModel(m, o.size, t, o);
              report(r, "models");
              const bool peerKernel = lat == LatticeKind::D3Q19 && coll == CollisionKind::TRT &&
                                      prec == Precision::Double && !nn;
              if (o.peer.empty() || !peerKernel) continue;
              const double peer = peerMlups(o.peer, o.size, t, o.reps);
              std::printf("%-58s %4d^3 %2d | %8.1f |  ours / peer = %.2f\n", "peer: RRZE aa-vec-soa D3Q19 TRT double",
                          o.size, t, peer, peer > 0 ? r.mlups / peer : 0.0);
              out["peer"].push_back({{"runner", o.peer}, {"n", o.size}, {"threads", t}, {"MLUPS", peer},
                                     {"ours_MLUPS", r.mlups}, {"ours_over_peer", peer > 0 ? r.mlups / peer : 0.0}});
            }
          }
    (void)collisionName;
    std::printf("\n");
  }

  // (d) size sweep, TRT D3Q19 double Newtonian.
  if (o.sweep) {
    const FluidModel m = modelFor({LatticeKind::D3Q19, CollisionKind::TRT, Precision::Double, false});
    std::printf("== Size sweep, %s ==\n", m.describe().c_str());
    std::printf(header, "model", "box", "th", "MLUPS", "MLUPS/cpu", "B/cell", "roof", "of roof");
    for (int n : o.sweepSizes)
      for (int t : o.threads) report(runModel(m, n, t, o), "sweep");
    const double tp = periodicCopySeconds(o.size);
    std::printf("periodic halo (lbm/grid/Halo.h, PeriodicSelf), D3Q19 double %d^3: %.2f ms per step\n\n",
                o.size, tp * 1e3);
    out["periodic_copy_ms"] = tp * 1e3;
  }

  // (e) in place against kept input, TRT D3Q19 double, Newtonian and power law + LES.
  if (o.inPlace) {
    std::printf("== In place (AA) against kept input (a second lattice), %d^3 ==\n", o.size);
    std::printf(header, "model", "box", "th", "MLUPS", "MLUPS/cpu", "B/cell", "roof", "of roof");
    for (bool nn : {false, true}) {
      const FluidModel m = modelFor({LatticeKind::D3Q19, CollisionKind::TRT, Precision::Double, nn});
      for (int t : o.threads) {
        const RunResult a = runModel(m, o.size, t, o), b = runModel(m, o.size, t, o, true);
        report(a, "in_place"), report(b, "in_place");
        std::printf("%-58s %4d^3 %2d | in place / kept = %.2f\n", "", o.size, t, a.mlups / b.mlups);
      }
    }
    std::printf("\n");
  }

  if (!o.json.empty()) {
    std::ofstream f(o.json);
    f << out.dump(2) << "\n";
    std::printf("wrote %s\n", o.json.c_str());
  }
  return 0;
}
