// The resolved route's drag table as the unresolved route's drag law (coupling/unresolved/forces/
// DragTable.h), read from what `ballast drag` writes (writeDragTable). References: the table's own
// values at its nodes (exact), the stated log-log interpolation between them, and Eq. 7 scaled by
// the end ratio outside them; beta = 0.125 pi d^2 Cd rho |u_r| (Eq. 6) at Re_b of Eq. 8.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "coupling/resolved/drag/FixedSphereDrag.h"
#include "coupling/scene/CaseReader.h"
#include "coupling/unresolved/forces/Drag.h"
#include "coupling/unresolved/forces/DragTable.h"

using namespace ballast::coupling;
namespace fs = std::filesystem;

namespace {
// A table like a calibration run's: Newtonian at 8 and 16 cells per diameter (8: +10 % high,
// 16: +3 %), and n = 0.5 rows that must not be picked for a Newtonian fluid.
std::string writeTable(const std::string& name) {
  std::vector<DragCase> cases;
  std::vector<DragResult> results;
  for (double n : {1.0, 0.5})
    for (double d : {8.0, 16.0})
      for (double re : {1.0, 10.0, 100.0}) {
        DragCase c;
        c.re = re, c.n = n, c.cellsPerDiameter = d;
        DragResult r;
        r.cd = paperDragCoefficient(re) * (n < 1 ? 2.0 : d == 8 ? 1.10 : 1.03);
        r.referenceCd = paperDragCoefficient(re);
        cases.push_back(c), results.push_back(r);
      }
  const std::string path = (fs::path(::testing::TempDir()) / name).string();
  writeDragTable(path, cases, results);
  return path;
}
}  // namespace

TEST(DragTable, FinestResolutionOfTheNearestFlowIndexInterpolatedLogLog) {
  const DragTable t = DragTable::load(writeTable("drag_table.csv"), 1.0);
  EXPECT_EQ(t.flowIndex(), 1.0);
  ASSERT_EQ(t.re().size(), 3u);
  for (double re : {1.0, 10.0, 100.0}) EXPECT_NEAR(t.cd(re), 1.03 * paperDragCoefficient(re), 1e-12 * t.cd(re));
  // Between nodes: exp of the linear interpolation of log Cd in log Re.
  const double re = 30.0, x = std::log(3.0) / std::log(10.0);
  const double expected = std::exp((1 - x) * std::log(1.03 * paperDragCoefficient(10.0)) + x * std::log(1.03 * paperDragCoefficient(100.0)));
  EXPECT_NEAR(t.cd(re), expected, 1e-12 * expected);
  // Outside: Eq. 7 scaled by the end ratio (1.03 at both ends here), Stokes and Newton shapes kept.
  EXPECT_NEAR(t.cd(0.1), 1.03 * 240.0, 1e-9);
  EXPECT_NEAR(t.cd(5000.0), 1.03 * 0.44, 1e-12);
  // The n = 0.5 rows for a shear-thinning fluid.
  EXPECT_NEAR(DragTable::load(writeTable("drag_table_pl.csv"), 0.4).cd(10.0), 2.0 * paperDragCoefficient(10.0), 1e-12);
}

TEST(DragTable, BetaIsEquationSixWithTheTableCd) {
  const DragTable t = DragTable::load(writeTable("drag_table_beta.csv"), 1.0);
  LocalFluid f;
  f.velocity = Eigen::Vector3d(0.0, 0.0, 0.01);
  f.viscosity_Pa_s = 3e-3, f.density_kg_m3 = 1100.0, f.eps = 0.9;
  StoneKinematics s;
  s.diameter_m = 0.03;
  const double re = stoneReynolds(f, s);  // 0.9 * 1100 * 0.03 * 0.01 / 3e-3 = 99
  EXPECT_NEAR(re, 99.0, 1e-9);
  EXPECT_NEAR(t.beta(f, s), 0.125 * M_PI * 0.03 * 0.03 * t.cd(re) * 1100.0 * 0.01, 1e-15);
  // With Eq. 7 itself in the table, the table law is Schiller-Naumann at the nodes.
  EXPECT_NEAR(t.beta(f, s) / schillerNaumannBeta(f, s), t.cd(re) / paperDragCoefficient(re), 1e-12);
}

TEST(DragTable, UnreadableOrMalformedTablesAreRefusedNamingTheFile) {
  EXPECT_THROW(DragTable::load("/nonexistent/drag.csv", 1.0), CaseError);
  const fs::path bad = fs::path(::testing::TempDir()) / "drag_bad.csv";
  std::ofstream(bad) << "Re,Cd\n10,4\n";
  try {
    DragTable::load(bad.string(), 1.0);
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("cells_per_diameter"), std::string::npos) << e.what();
  }
  std::ofstream(bad) << "Re,n,cells_per_diameter,Cd\n10,1,16,4\n10,1,16,4.1\n";
  EXPECT_THROW(DragTable::load(bad.string(), 1.0), CaseError);
  std::ofstream(bad) << "Re,n,cells_per_diameter,Cd\n10,1,16,four\n";
  EXPECT_THROW(DragTable::load(bad.string(), 1.0), CaseError);
}
