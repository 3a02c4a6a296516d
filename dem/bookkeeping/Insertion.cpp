#include "dem/bookkeeping/Insertion.h"

#include "dem/config/Validate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

namespace ballast::dem {

namespace {

// mt19937_64's sequence is fixed by the standard; the mappings below are ours, so the insertion is
// identical on every platform (std distributions are implementation-defined).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

void shuffle(std::vector<double>& v, std::mt19937_64& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng() % i]);
}

double sphereMass(double d, double density) { return density * std::numbers::pi * d * d * d / 6.0; }

// Stone counts per class for a total count (numbers proportional to mass fraction / stone mass).
std::vector<long> countsForTotal(const InsertionConfig& c, double density) {
  std::vector<double> share;
  for (const auto& s : c.sizes) share.push_back(s.mass_fraction / sphereMass(s.diameter_m, density));
  double sum = 0.0;
  for (double s : share) sum += s;
  std::vector<long> counts;
  std::vector<std::pair<double, std::size_t>> remainders;
  long assigned = 0;
  for (std::size_t k = 0; k < share.size(); ++k) {
    const double exact = static_cast<double>(c.count) * share[k] / sum;
    counts.push_back(static_cast<long>(std::floor(exact)));
    assigned += counts.back();
    remainders.push_back({exact - std::floor(exact), k});
  }
  std::sort(remainders.begin(), remainders.end(), std::greater<>());
  for (long k = 0; k < c.count - assigned; ++k) ++counts[remainders[k].second];
  return counts;
}

// Stone counts per class for a total mass: round(fraction M / m_stone).
std::vector<long> countsForMass(const InsertionConfig& c, double density) {
  std::vector<long> counts;
  for (const auto& s : c.sizes)
    counts.push_back(std::lround(s.mass_fraction * c.total_mass_kg / sphereMass(s.diameter_m, density)));
  return counts;
}

std::vector<Eigen::Vector3d> latticeSites(const InsertionConfig& c, double spacing) {
  std::vector<Eigen::Vector3d> sites;
  const long across = static_cast<long>(2.0 * c.radius_m / spacing) + 1;
  for (double z = c.z_bottom_m + 0.5 * spacing; z + 0.5 * spacing <= c.z_top_m; z += spacing)
    for (long iy = 0; iy < across; ++iy)
      for (long ix = 0; ix < across; ++ix) {
        const double x = -c.radius_m + (static_cast<double>(ix) + 0.5) * spacing;
        const double y = -c.radius_m + (static_cast<double>(iy) + 0.5) * spacing;
        // the jittered stone stays in its cell, whose corner is spacing/sqrt(2) from the site
        if (std::hypot(x, y) + spacing / std::numbers::sqrt2 <= c.radius_m)
          sites.push_back({c.centre_x_m + x, c.centre_y_m + y, z});
      }
  return sites;
}

}  // namespace

void InsertionConfig::validate() const {
  const double inf = std::numeric_limits<double>::infinity();
  requireInRange("insertion.radius_m", radius_m, {0.0, inf, false, false});
  requireInRange("insertion.z_top_m", z_top_m, {z_bottom_m, inf, false, false});
  requireInRange("insertion.count", static_cast<double>(count), {0.0, 1e8});
  requireInRange("insertion.total_mass_kg", total_mass_kg, {0.0, 1e6});
  if ((count > 0) == (total_mass_kg > 0.0))
    failField("insertion.count", static_cast<double>(count),
              "and insertion.total_mass_kg = " + std::to_string(total_mass_kg) +
                  ": exactly one of them must be > 0");
  requireInRange("insertion.gap_fraction", gap_fraction, {0.0, 1.0});
  if (sizes.empty()) failField("insertion.sizes (count)", 0.0, "must list at least one class");
  double sum = 0.0;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const std::string prefix = "insertion.sizes[" + std::to_string(k) + "].";
    requireInRange(prefix + "diameter_m", sizes[k].diameter_m, {0.0, 1.0, false, true});
    requireInRange(prefix + "mass_fraction", sizes[k].mass_fraction, {0.0, 1.0});
    sum += sizes[k].mass_fraction;
  }
  requireInRange("insertion.sizes (sum of mass_fraction)", sum, {0.999, 1.001});
}

std::vector<double> stoneDiameters(const InsertionConfig& c, double density) {
  c.validate();
  const auto counts = c.count > 0 ? countsForTotal(c, density) : countsForMass(c, density);
  std::vector<double> diameters;
  for (std::size_t k = 0; k < counts.size(); ++k)
    diameters.insert(diameters.end(), static_cast<std::size_t>(counts[k]), c.sizes[k].diameter_m);
  std::mt19937_64 rng(c.seed);
  shuffle(diameters, rng);
  return diameters;
}

std::vector<std::int64_t> insertStones(World& world, const InsertionConfig& c) {
  const auto diameters = stoneDiameters(c, world.material(c.material).density_kg_m3);
  double dMax = 0.0;
  for (const auto& s : c.sizes) dMax = std::max(dMax, s.diameter_m);
  const double spacing = dMax * (1.0 + c.gap_fraction);
  const auto sites = latticeSites(c, spacing);
  if (sites.size() < diameters.size()) {
    std::ostringstream msg;
    msg << "insertion: the region (radius " << c.radius_m << " m, z " << c.z_bottom_m << " to "
        << c.z_top_m << " m) holds at most " << sites.size() << " stones of diameter " << dMax
        << " m without overlap, but " << diameters.size()
        << " were requested; raise the region's top (InsertionConfig::z_top_m) or reduce the stones";
    throw std::invalid_argument(msg.str());
  }
  std::mt19937_64 rng(c.seed ^ 0x5DEECE66DULL);
  std::vector<std::int64_t> ids;
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    const double room = 0.5 * (spacing - diameters[k]);
    Eigen::Vector3d jitter;
    for (int a = 0; a < 3; ++a) jitter[a] = room * (2.0 * uniform01(rng) - 1.0);
    StoneSpec stone;
    stone.radius_m = 0.5 * diameters[k];
    stone.position_m = sites[k] + jitter;
    stone.material = c.material;
    ids.push_back(world.addStone(stone));
  }
  return ids;
}

}  // namespace ballast::dem
