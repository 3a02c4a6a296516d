// Convergence study of the closed-box settling (SettlingBox.h, ten Cate et al. 2002):
//   settling_box_study --cells 8,12,16,24 --fluid E2 [--boundary bouzidi|simple] --out DIR
// writes DIR/settling_box.csv (one row per resolution) and DIR/settling_<fluid>_<cells>.csv (the
// time series t, gap, v_z), atomically. cases/resolved/settling_box.sh runs it for docs/resolved.md.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "SettlingBox.h"
#include "coupling/output/AtomicFile.h"

using namespace ballast::coupling;
using namespace ballast::coupling::test;

int main(int argc, char** argv) {
  CLI::App app{"closed-box settling vs ten Cate et al. (2002)"};
  std::vector<double> cells{8, 12, 16, 24};
  std::string fluidName = "E2", boundary = "bouzidi", collision = "trt", precision = "double", out = "settling_box";
  bool noAverage = false, untilRest = false, two = false;
  double maxTime = 0.0;
  app.add_option("--cells", cells, "cells per diameter")->delimiter(',');
  app.add_option("--fluid", fluidName, "ten Cate fluid E1..E4")->check(CLI::IsMember({"E1", "E2", "E3", "E4"}));
  app.add_option("--boundary", boundary, "sphere boundary")->check(CLI::IsMember({"bouzidi", "simple"}));
  app.add_option("--collision", collision, "collision operator")->check(CLI::IsMember({"bgk", "trt", "regularized"}));
  app.add_option("--precision", precision, "population storage")->check(CLI::IsMember({"double", "single"}));
  app.add_flag("--no-average", noAverage, "hold the last step's load instead of the mean of two");
  app.add_option("--out", out, "output folder");
  app.add_flag("--until-rest", untilRest, "run on until the sphere rests on the bottom wall");
  app.add_flag("--two", two, "a second sphere two diameters above the first");
  app.add_option("--max-time", maxTime, "s (default: the case's)");
  CLI11_PARSE(app, argc, argv);
  std::filesystem::create_directories(out);
  std::ostringstream table;
  table << "fluid,boundary,collision,precision,cells_per_diameter,u_max_m_s,reference_m_s,error,t_at_max_s,tau,dt_s,cells,steps,finite,wall_s\n";
  for (double n : cells) {
    SettlingBoxCase c;
    for (const auto& f : tenCateFluids())
      if (f.name == fluidName) c.fluid = f;
    c.cellsPerDiameter = n;
    c.boundary = boundary == "simple" ? SphereBoundary::Simple : SphereBoundary::Bouzidi;
    c.averageTwoSteps = !noAverage;
    c.precision = precision == "single" ? ballast::lbm::Precision::Single : ballast::lbm::Precision::Double;
    c.collision = collision == "bgk" ? ballast::lbm::CollisionKind::BGK
                  : collision == "trt" ? ballast::lbm::CollisionKind::TRT : ballast::lbm::CollisionKind::Regularized;
    c.untilRest = untilRest;
    c.secondSphere = two;
    if (maxTime > 0) c.maxTime_s = maxTime;
    const auto r = settleInTenCateBox(c);
    std::printf("%s %4.0f cells/d: u_max %.5f m/s (measured %.5f, %+.2f %%) at t %.3f s, tau %.4f, %d x %d x %d, %ld steps, %.0f s\n",
                fluidName.c_str(), n, r.uMax_m_s, r.reference_m_s, 100 * r.error, r.tAtMax_s, r.tau, r.cells[0], r.cells[1],
                r.cells[2], r.steps, r.wallSeconds);
    std::fflush(stdout);
    table.precision(8);
    table << fluidName << ',' << boundary << ',' << collision << ',' << precision << ',' << n << ',' << r.uMax_m_s << ',' << r.reference_m_s << ',' << r.error << ',' << r.tAtMax_s << ','
          << r.tau << ',' << r.dt_s << ',' << double(r.cells[0]) * r.cells[1] * r.cells[2] << ',' << r.steps << ','
          << (r.finite ? 1 : 0) << ',' << r.wallSeconds << '\n';
    std::ostringstream series;
    series.precision(10);
    series << "t_s,gap_m,v_z_m_s\n";
    for (const auto& row : r.series) series << row[0] << ',' << row[1] << ',' << row[2] << '\n';
    writeTextAtomically(std::filesystem::path(out) / ("settling_" + fluidName + "_" + std::to_string(int(n)) + ".csv"),
                        series.str());
    writeTextAtomically(std::filesystem::path(out) / "settling_box.csv", table.str());
  }
  return 0;
}
