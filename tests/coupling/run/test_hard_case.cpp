// Hard case (issue 2): the paper's 300 mm pipe, slurry at 3.5 m/s, 15 mm cells, LES on,
// relaxation time ~0.50003 at the viscosity floor: 20 000 steps without NaN, and once steady the
// inflow and outflow mass fluxes agree within 1 % (mass conservation of a steady incompressible
// flow; the residual is the compressibility of the acoustic field, O(Ma^2) ~ 1 %).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "coupling/run/Simulation.h"

using namespace ballast::coupling;

TEST(HardCase, PaperPipeSlurryAt3p5MetersPerSecond) {
  auto reader = CaseReader::fromFile(std::string(BALLAST_SOURCE_DIR) + "/cases/hard/pipe_slurry_3p5.toml");
  Scene scene = readScene(reader);
  const auto out = std::filesystem::path(::testing::TempDir()) / "hard";
  std::filesystem::remove_all(out);
  Simulation sim(scene, {out, true, false});
  ASSERT_GE(sim.derived().steps, 20000);
  const RunResult r = sim.run();
  ASSERT_EQ(r.exitCode, 0) << r.message;
  // Steady: average the last second (4 flow-through times after the ramp) of flux samples.
  double in = 0.0, out_ = 0.0;
  int n = 0;
  const auto& s = sim.series();
  for (std::size_t k = 0; k < s.rows(); ++k)
    if (s.row(k)[1] > scene.endTime_s - 1.0) in += s.row(k)[3], out_ += s.row(k)[4], ++n;
  ASSERT_GT(n, 5);
  in /= n;
  out_ /= n;
  std::printf("hard case: mean inflow %.4f kg/s, outflow %.4f kg/s, mismatch %.3f %%\n", in, out_,
              100 * std::abs(out_ - in) / in);
  EXPECT_LT(std::abs(out_ - in) / in, 0.01);
}
