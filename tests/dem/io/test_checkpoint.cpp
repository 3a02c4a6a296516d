// Restart from an HDF5 checkpoint continues bit for bit.
#include "../Scenarios.h"
#include "dem/io/Checkpoint.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace ballast::dem::test {
namespace {

constexpr double kDt = 5e-5;

void run(World& w, int steps) {
  for (int n = 0; n < steps; ++n) w.step(kDt);
}

// Reference: exact equality (the state holds every input of the next step, the contact sums
// follow the sorted slot order whatever the pair list's age).
TEST(Checkpoint, RestartIsBitForBit) {
  World uninterrupted = agitatedPipe(300, 0.03);
  run(uninterrupted, 1200);

  World first = agitatedPipe(300, 0.03);
  run(first, 600);
  const auto path = std::filesystem::temp_directory_path() / "ballast_dem_checkpoint.h5";
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t group = H5Gcreate2(file, "dem", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  writeCheckpoint(group, first.exportState());
  H5Gclose(group);
  H5Fclose(file);

  World restarted = makeWorld();  // same configuration, no stones
  restarted.addWall(floorWall());
  restarted.addWall(pipeWall(0.15));
  const hid_t in = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t dem = H5Gopen2(in, "dem", H5P_DEFAULT);
  restarted.importState(readCheckpoint(dem));
  H5Gclose(dem);
  H5Fclose(in);
  std::filesystem::remove(path);
  run(restarted, 600);

  const auto& a = uninterrupted.particles();
  const auto& b = restarted.particles();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.angularVelocity, b.angularVelocity);
  EXPECT_EQ(a.force, b.force);
  EXPECT_EQ(a.torque, b.torque);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.orientation[i].coeffs(), b.orientation[i].coeffs());
  EXPECT_EQ(uninterrupted.collisions().total, restarted.collisions().total);
  EXPECT_EQ(uninterrupted.removal().log.size(), restarted.removal().log.size());
  EXPECT_EQ(uninterrupted.time_s(), restarted.time_s());
  EXPECT_GT(uninterrupted.collisions().total, 100u);   // contacts really carried history
  EXPECT_GT(uninterrupted.removal().log.size(), 0u);   // removal happened across the restart
}

}  // namespace
}  // namespace ballast::dem::test
