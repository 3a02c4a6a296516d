#include "coupling/run/Sweep.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdio>
#include <fstream>

#include "coupling/output/AtomicFile.h"
#include "coupling/run/Simulation.h"
#include "coupling/scene/CaseReader.h"
#include "coupling/scene/Scene.h"

namespace ballast::coupling {

namespace fs = std::filesystem;

SweepAxis parseSweepAxis(const std::string& a) {
  const auto eq = a.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == a.size())
    throw CaseError("--vary " + a + ": expected section.key=v1,v2,... (at least one value)");
  SweepAxis axis{a.substr(0, eq), {}};
  std::string rest = a.substr(eq + 1), item;
  bool quoted = false;
  for (char c : rest) {  // commas inside "..." belong to the value
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) {
      if (item.empty()) throw CaseError("--vary " + a + ": an empty value in the list");
      axis.values.push_back(item), item.clear();
    } else {
      item += c;
    }
  }
  if (item.empty()) throw CaseError("--vary " + a + ": an empty value in the list");
  axis.values.push_back(item);
  return axis;
}

namespace {
std::string folderPart(const std::string& s) {
  std::string o;
  for (char c : s)
    if (c != '"') o += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return o;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

// The pick-up of a finished run, or null.
nlohmann::json event(const nlohmann::json& pickup, const char* name) {
  if (!pickup.is_object() || !pickup.contains(name) || pickup[name].is_null()) return nullptr;
  return pickup[name]["inlet_velocity_m_s"];
}

std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v.get<double>());
    return b;
  }
  return v.dump();
}
}  // namespace

std::vector<SweepRun> planSweep(const std::vector<SweepAxis>& vary) {
  std::vector<SweepRun> runs{{"", {}}};
  for (const SweepAxis& a : vary) {
    std::vector<SweepRun> next;
    for (const SweepRun& r : runs)
      for (const std::string& v : a.values) {
        SweepRun n = r;
        n.name += (n.name.empty() ? "" : "__") + folderPart(a.key) + "=" + folderPart(v);
        n.overrides.push_back(a.key + "=" + v);
        next.push_back(n);
      }
    runs = next;
  }
  return runs;
}

int runSweep(const SweepOptions& o) {
  if (o.vary.empty()) throw CaseError("sweep needs at least one --vary key=v1,v2,...");
  const std::vector<SweepRun> runs = planSweep(o.vary);
  auto sceneOf = [&](const SweepRun& r) {  // the case with --set, then this combination
    std::vector<std::string> all = o.overrides;
    all.insert(all.end(), r.overrides.begin(), r.overrides.end());
    auto reader = CaseReader::fromFile(o.casePath.string(), all);
    return readScene(reader);
  };
  // Every combination must be a valid scene before anything runs.
  for (const SweepRun& r : runs) {
    try {
      sceneOf(r);
    } catch (const CaseError& e) {
      throw CaseError("sweep run " + r.name + ": " + e.what());
    }
  }
  nlohmann::json plan;
  plan["case"] = fs::absolute(o.casePath).lexically_normal().string();
  plan["set"] = o.overrides;
  plan["vary"] = nlohmann::json::array();
  for (const SweepAxis& a : o.vary) plan["vary"].push_back({{"key", a.key}, {"values", a.values}});
  plan["runs"] = nlohmann::json::array();
  for (const SweepRun& r : runs) plan["runs"].push_back({{"name", r.name}, {"set", r.overrides}});
  prepareOutputDirectory(o.out);
  const fs::path planFile = o.out / "sweep.json";
  if (fs::exists(planFile)) {
    const nlohmann::json old = readJson(planFile);
    if (old != plan)
      throw CaseError("sweep: " + o.out.string() + " holds a different sweep (its sweep.json has another case, --set or "
                      "--vary); resume with the same arguments or use another --out");
  } else {
    writeTextAtomically(planFile, plan.dump(2) + "\n");
  }

  int exitCode = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const SweepRun& r = runs[k];
    const fs::path dir = o.out / "runs" / r.name;
    if (fs::exists(dir / "summary.json")) {
      if (!o.quiet) std::printf("[%zu/%zu] %s: done before, kept\n", k + 1, runs.size(), r.name.c_str());
      continue;
    }
    RunOptions opt;
    opt.out = dir;
    opt.quiet = true;
    Scene scene;
    if (fs::exists(dir / "checkpoint.h5")) {
      opt.restart = true;
      scene = restartScene(dir);
      if (!o.quiet) std::printf("[%zu/%zu] %s: resuming from its checkpoint\n", k + 1, runs.size(), r.name.c_str());
    } else {
      fs::remove_all(dir);  // a partial run without a checkpoint starts again
      scene = sceneOf(r);
      if (!o.quiet) std::printf("[%zu/%zu] %s: running\n", k + 1, runs.size(), r.name.c_str());
    }
    std::fflush(stdout);
    Simulation sim(std::move(scene), opt);
    const RunResult res = sim.run();
    if (res.exitCode != 0) {
      std::fprintf(stderr, "ballast: sweep run %s: %s\n", r.name.c_str(), res.message.c_str());
      if (exitCode == 0) exitCode = res.exitCode;
    }
  }

  // The table: one row per run, the varied keys, status and the pick-up analysis.
  std::string csv = "run";
  for (const SweepAxis& a : o.vary) csv += "," + a.key;
  csv += ",status,pickup_onset_m_s,pickup_single_m_s,pickup_group_m_s,collisions_total,residual_mass_fraction,"
         "wall_time_s,mlups\n";
  if (!o.quiet) std::printf("\n%-40s %-10s %8s %8s %8s %9s\n", "run", "status", "onset", "single", "group", "wall [s]");
  for (const SweepRun& r : runs) {
    const nlohmann::json s = readJson(o.out / "runs" / r.name / "summary.json");
    const nlohmann::json res = s.is_object() && s.contains("results") ? s["results"] : nlohmann::json::object();
    const nlohmann::json pickup = res.contains("pickup") ? res["pickup"] : nlohmann::json();
    const nlohmann::json perf = s.is_object() && s.contains("performance") ? s["performance"] : nlohmann::json::object();
    csv += r.name;
    for (const std::string& kv : r.overrides) {
      std::string v = kv.substr(kv.find('=') + 1);
      if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
      csv += "," + v;
    }
    const std::string status = s.is_object() && s.contains("status") ? cell(s["status"]) : "missing";
    const std::string row[] = {status,
                               cell(event(pickup, "onset")),
                               cell(event(pickup, "single_stone_lifted")),
                               cell(event(pickup, "group_80_percent_out")),
                               cell(res.value("collisions_total", nlohmann::json())),
                               cell(res.value("residual_mass_fraction", nlohmann::json())),
                               cell(perf.value("wall_time_s", nlohmann::json())),
                               cell(perf.value("mlups", nlohmann::json()))};
    for (const std::string& c : row) csv += "," + c;
    csv += "\n";
    if (!o.quiet)
      std::printf("%-40s %-10s %8s %8s %8s %9s\n", r.name.c_str(), status.c_str(), row[1].c_str(), row[2].c_str(),
                  row[3].c_str(), row[6].c_str());
  }
  writeTextAtomically(o.out / "sweep.csv", csv);
  if (!o.quiet) std::printf("table: %s\n", (o.out / "sweep.csv").string().c_str());
  return exitCode;
}

}  // namespace ballast::coupling
