// Output files are complete or absent: atomic writes, clear errors for unwritable folders, and
// exact round trips of the series and the .pvd index (DEVELOPERS.md, Standards).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "coupling/output/AtomicFile.h"
#include "coupling/output/SeriesTable.h"
#include "coupling/output/VtkSeries.h"

using namespace ballast::coupling;
namespace fs = std::filesystem;

namespace {
fs::path fresh(const char* name) {
  const fs::path d = fs::path(::testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::size_t entries(const fs::path& d) {
  return std::size_t(std::distance(fs::directory_iterator(d), fs::directory_iterator()));
}
}  // namespace

TEST(AtomicFile, FailedWriteLeavesNothingBehind) {
  const fs::path d = fresh("atomic");
  writeTextAtomically(d / "a.txt", "first");
  EXPECT_THROW(writeAtomically(d / "a.txt", [](const std::string& tmp) {
                 std::ofstream(tmp) << "half";
                 return false;  // as if the disk filled up
               }),
               OutputError);
  std::ifstream in(d / "a.txt");
  std::string s;
  in >> s;
  EXPECT_EQ(s, "first");  // the previous complete file is untouched
  EXPECT_EQ(entries(d), 1u);  // and no temporary is left
}

TEST(AtomicFile, UncreatableFolderIsAClearError) {
  try {
    prepareOutputDirectory("/proc/ballast-cannot-exist/out");
    FAIL() << "expected an OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/ballast-cannot-exist/out"), std::string::npos) << e.what();
  }
}

TEST(SeriesTable, RoundTripIsExact) {
  const fs::path d = fresh("series");
  SeriesTable t({"a", "b"});
  t.add({0.1, 1.0 / 3.0});
  t.add({2e-300, -7.25});
  t.flush(d / "s.csv");
  SeriesTable u({"a", "b"});
  u.load(d / "s.csv", 2);
  for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(u.row(k), t.row(k));
}

TEST(VtkSeries, TruncateAfterRestartTime) {
  const fs::path d = fresh("pvd");
  VtkSeries s(d / "x.pvd");
  s.add(0.0, 0, "vtk/a.vti");
  s.add(0.5, 0, "vtk/b.vti");
  s.add(1.0, 0, "vtk/c.vti");
  VtkSeries r(d / "x.pvd");
  r.load();
  EXPECT_EQ(r.size(), 3u);
  r.truncateAfter(0.5);
  VtkSeries again(d / "x.pvd");
  again.load();
  EXPECT_EQ(again.size(), 2u);
}
