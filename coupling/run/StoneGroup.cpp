#include "coupling/run/StoneGroup.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem/bookkeeping/Insertion.h"
#include "dem/bookkeeping/Settling.h"
#include "dem/geometry/SupportScreen.h"

namespace ballast::coupling {

StoneGroup::StoneGroup(const Scene& s, const Derived& d, bool restoring) {
  const StoneSettings& st = s.stones;
  dem::Material ballast;
  ballast.density_kg_m3 = st.density_kg_m3;
  ballast.youngs_modulus_Pa = st.youngsModulus_Pa;
  ballast.poisson_ratio = st.poisson;
  dem::Material wall = dem::defaultWallMaterial();
  wall.youngs_modulus_Pa = st.youngsModulus_Pa;  // softened alike (docs/dem.md)
  dem::WorldConfig config;
  config.gravity_m_s2 = Eigen::Vector3d(0.0, 0.0, -kGravity_m_s2);
  world_ = std::make_unique<dem::World>(config, std::vector<dem::Material>{ballast, wall});
  world_->setPairProperties(0, 0, st.stoneStone);
  world_->setPairProperties(0, 1, st.stoneWall);
  // The pipe's axis is the centre of the lattice's square cross-section (lbm/geometry/Pipe.h).
  const double dx = d.units.dx, axis = 0.5 * d.cells[0] * dx, radius = 0.5 * s.domain.diameter_m;
  dem::InnerCylinder pipe;
  pipe.centre_x_m = pipe.centre_y_m = axis;
  pipe.radius_m = radius;
  walls_ = {dem::Wall{"pipe", pipe, 1}, dem::Wall{"screen", dem::supportScreen(st.screenHeight_m), 1}};
  for (const dem::Wall& w : walls_) world_->addWall(w);
  world_->setOutletHeight(d.cells[2] * dx);
  liftHeight_m_ = st.liftHeight_m > 0.0 ? st.liftHeight_m : st.diameter_m;
  if (restoring) return;

  dem::InsertionConfig in;
  in.centre_x_m = in.centre_y_m = axis;
  in.radius_m = radius;
  in.z_bottom_m = st.screenHeight_m;
  in.z_top_m = d.cells[2] * dx - st.diameter_m;
  in.count = st.count;
  in.total_mass_kg = st.totalMass_kg;
  in.sizes = {{st.diameter_m, 1.0}};
  in.seed = std::uint64_t(st.seed);
  try {
    dem::insertStones(*world_, in);
  } catch (const std::invalid_argument& e) {
    throw CaseError(std::string("[stones] do not fit in the pipe: ") + e.what() +
                    " (lower stones.count / stones.total_mass_kg or raise domain.height_m)");
  }
  dem::SettleOptions so;
  so.dt_s = world_->stableTimeStep();
  so.max_time_s = st.settleMaxTime_s;
  settleTime_s_ = st.settleMaxTime_s > 0.0 ? dem::settle(*world_, so).time_s : 0.0;
  const auto& P = world_->particles();
  for (std::size_t i = 0; i < P.size(); ++i) bedTop_m_ = std::max(bedTop_m_, P.position[i].z());
}

StoneSample StoneGroup::sample() const {
  const auto& P = world_->particles();
  StoneSample s;
  s.inPipe = double(P.size());
  s.residualMassFraction = world_->removal().residualMassFraction();
  s.collisions = double(world_->collisions().total);
  if (P.size() == 0) return s;
  double sum = 0.0, sum2 = 0.0;
  s.maxHeight_m = -1e300;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double v = P.velocity[i].z();
    sum += v, sum2 += v * v;
    s.maxHeight_m = std::max(s.maxHeight_m, P.position[i].z());
    s.lifted += P.position[i].z() > bedTop_m_ + liftHeight_m_;
  }
  const double n = double(P.size());
  s.meanVz_m_s = sum / n;
  s.stdVz_m_s = std::sqrt(std::max(0.0, sum2 / n - s.meanVz_m_s * s.meanVz_m_s));
  return s;
}

}  // namespace ballast::coupling
