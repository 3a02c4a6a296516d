// Bad input: every error class names the key, the value and the allowed range (issue 2).
// Reference: the contract in docs/case-files.md; each test checks the message text.
#include <gtest/gtest.h>

#include "coupling/scene/CaseReader.h"
#include "coupling/scene/Scene.h"

using namespace ballast::coupling;

namespace {
const char* kValid = R"(
[run]
end_time_s = 0.1
[lattice]
dx_m = 0.01
dt_s = 0.001
[fluid]
density_kg_m3 = 1000.0
rheology = "newtonian"
viscosity_Pa_s = 0.001
[domain]
shape = "box"
box_size_m = [0.1, 0.1, 0.1]
periodic = [true, true, true]
)";

std::string errorOf(const std::string& text, std::vector<std::string> overrides = {}) {
  try {
    auto r = CaseReader::fromString(text, overrides, "test.toml");
    readScene(r);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CaseReader, ValidSceneParses) { EXPECT_EQ(errorOf(kValid), ""); }

TEST(CaseReader, OutOfRangeNamesKeyValueAndRange) {
  const auto e = errorOf(kValid, {"lattice.dx_m=-0.01"});
  EXPECT_NE(e.find("lattice.dx_m"), std::string::npos) << e;
  EXPECT_NE(e.find("-0.01"), std::string::npos) << e;
  EXPECT_NE(e.find("(0, 1]"), std::string::npos) << e;
}

TEST(CaseReader, MissingKey) {
  std::string text = kValid;
  text.erase(text.find("dx_m = 0.01"), 11);
  const auto e = errorOf(text);
  EXPECT_NE(e.find("lattice.dx_m is missing"), std::string::npos) << e;
}

TEST(CaseReader, WrongType) {
  const auto e = errorOf(kValid, {"fluid.density_kg_m3=\"heavy\""});
  EXPECT_NE(e.find("fluid.density_kg_m3 = \"heavy\" must be a number in [1, 20000]"), std::string::npos) << e;
}

TEST(CaseReader, UnknownKeyIsAnError) {
  const auto e = errorOf(std::string(kValid) + "\n[les]\nenabeld = true\n");
  EXPECT_NE(e.find("unknown key(s): les.enabeld"), std::string::npos) << e;
}

TEST(CaseReader, BadChoiceListsOptions) {
  const auto e = errorOf(kValid, {"lattice.collision=mrt"});
  EXPECT_NE(e.find("lattice.collision = \"mrt\" is not one of \"bgk\", \"trt\", \"regularized\""), std::string::npos) << e;
}

TEST(CaseReader, NanAndInfAreOutOfRange) {
  EXPECT_NE(errorOf(kValid, {"lattice.dt_s=nan"}).find("lattice.dt_s = nan is out of range"), std::string::npos);
  EXPECT_NE(errorOf(kValid, {"lattice.dt_s=inf"}).find("lattice.dt_s = inf is out of range"), std::string::npos);
}

TEST(CaseReader, SyntaxErrorGivesLine) {
  const auto e = errorOf("[run]\nend_time_s = = 1\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
}

TEST(CaseReader, OverrideOfSectionlessKeyAndIntegerAsNumber) {
  auto r = CaseReader::fromString(kValid, {"run.end_time_s=2"}, "t");
  EXPECT_DOUBLE_EQ(readScene(r).endTime_s, 2.0);
}

TEST(CaseReader, ResolvedRecordsDefaults) {
  auto r = CaseReader::fromString(kValid, {}, "t");
  const Scene s = readScene(r);
  EXPECT_NE(s.resolvedToml.find("collision = 'trt'"), std::string::npos) << s.resolvedToml;
}
