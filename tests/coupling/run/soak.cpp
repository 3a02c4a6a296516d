// Soak run (issue 9): the default pick-up scene repeated in one process, for a given number of
// repetitions or minutes. Each repetition builds a fresh Simulation from the case file and runs it
// to its end. Checked, conservation and bookkeeping rather than a reference value:
//  - no drift: every repetition's fluid-mass series (series.csv column fluid_mass_kg, every row)
//    equals the first repetition's bit for bit; results are deterministic for a fixed thread
//    count, so any difference is state leaking from one run into the next (round-off included);
//  - no memory growth: the resident set after the last repetition exceeds the one after the
//    second by at most 4 MiB (allocator slack; a leak of one fluid field is 0.1 MiB per run
//    here, of one step's stones list more; the first repetition warms caches and pools);
//  - every repetition completes, and its mass balance m(t) - m(0) - int (in - out) dt is printed.
// Usage: soak_default_scene [CASE] [--set k=v ...] [--repeat N | --minutes M] [--out DIR]
// Exit 0 when all checks hold, 1 otherwise. The short form runs in ctest (label validation);
// the hour-long form and its result are in docs/stability.md.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "coupling/run/Simulation.h"
#include "coupling/scene/CaseReader.h"
#include "coupling/scene/Scene.h"

using namespace ballast::coupling;
namespace fs = std::filesystem;

namespace {

double residentMiB() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

// m(t_end) - m(t_0) - trapezoid integral of (in - out) over the series, relative to m(t_0).
double massBalance(const SeriesTable& t) {
  const auto m = t.column("fluid_mass_kg"), in = t.column("mass_flux_in_kg_s"), out = t.column("mass_flux_out_kg_s"),
             time = t.column("time_s");
  if (m.size() < 2 || in.size() != m.size()) return std::nan("");
  double net = 0.0;
  for (std::size_t r = 1; r < m.size(); ++r)
    net += 0.5 * (time[r] - time[r - 1]) * ((in[r] - out[r]) + (in[r - 1] - out[r - 1]));
  return (m.back() - m.front() - net) / m.front();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"soak: the default pick-up scene repeated in one process (mass drift, memory growth)"};
  std::string casePath = std::string(BALLAST_SOURCE_DIR) + "/cases/default.toml", outDir = "soak_out";
  std::vector<std::string> overrides;
  int repeat = 0;
  double minutes = 0.0;
  app.add_option("case", casePath, "case file");
  app.add_option("--set", overrides, "override section.key=value");
  app.add_option("--repeat", repeat, "repetitions (at least 3)")->check(CLI::Range(3, 100000));
  app.add_option("--minutes", minutes, "repeat until this much wall time has passed (at least 3 repetitions)")
      ->check(CLI::Range(0.0, 1e4));
  app.add_option("--out", outDir, "output folder (each repetition overwrites out/run)");
  CLI11_PARSE(app, argc, argv);
  if (repeat == 0 && minutes <= 0.0) repeat = 3;

  const auto start = std::chrono::steady_clock::now();
  const auto elapsedMin = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 60.0; };
  std::vector<double> firstMass;
  double rssSecond = 0.0, rssLast = 0.0, rssFirst = 0.0;
  long long steps = 0;
  int rep = 0, mismatches = 0, failures = 0;
  std::printf("%4s %10s %12s %22s %12s %10s %8s\n", "rep", "steps", "rows", "final fluid mass (kg)", "balance", "RSS (MiB)", "min");
  for (; (repeat > 0 && rep < repeat) || (repeat == 0 && (rep < 3 || elapsedMin() < minutes)); ++rep) {
    const fs::path out = fs::path(outDir) / "run";
    fs::remove_all(out);
    RunOptions o;
    o.out = out;
    o.quiet = true;
    auto reader = CaseReader::fromFile(casePath, overrides);
    Simulation sim(readScene(reader), o);
    const RunResult r = sim.run();
    if (r.exitCode != 0) {
      std::printf("repetition %d: %s %s\n", rep + 1, r.status.c_str(), r.message.c_str());
      ++failures;
    }
    steps += sim.fluid().steps();
    const auto mass = sim.series().column("fluid_mass_kg");
    if (rep == 0) firstMass = mass;
    const bool same = mass.size() == firstMass.size() &&
                      std::memcmp(mass.data(), firstMass.data(), mass.size() * sizeof(double)) == 0;
    mismatches += same ? 0 : 1;
    rssLast = residentMiB();
    if (rep == 0) rssFirst = rssLast;
    if (rep == 1) rssSecond = rssLast;
    std::printf("%4d %10lld %12zu %22.17g %12.3e %10.1f %8.2f%s\n", rep + 1, (long long)sim.fluid().steps(), mass.size(),
                mass.empty() ? 0.0 : mass.back(), massBalance(sim.series()), rssLast, elapsedMin(),
                same ? "" : "  <- fluid mass series differs from repetition 1");
    std::fflush(stdout);
  }
  const bool memoryOk = rssLast <= rssSecond + 4.0;
  std::printf("%d repetitions, %lld fluid steps in %.2f min; mass series identical to repetition 1: %s; "
              "RSS %.1f MiB after 1, %.1f after 2, %.1f after %d (allowed growth after 2: 4 MiB): %s\n",
              rep, steps, elapsedMin(), mismatches == 0 ? "yes" : "NO", rssFirst, rssSecond, rssLast, rep,
              memoryOk ? "ok" : "GROWS");
  return (mismatches == 0 && memoryOk && failures == 0) ? 0 : 1;
}
