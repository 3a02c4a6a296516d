#include "dem/io/Checkpoint.h"

#include <stdexcept>
#include <string>
#include <type_traits>

namespace ballast::dem {

namespace {

// HDF5 element type and columns of one array element.
template <class T>
struct Layout;
template <> struct Layout<double> { static hid_t type() { return H5T_NATIVE_DOUBLE; } static constexpr hsize_t cols = 1; };
template <> struct Layout<std::int64_t> { static hid_t type() { return H5T_NATIVE_INT64; } static constexpr hsize_t cols = 1; };
template <> struct Layout<std::uint64_t> { static hid_t type() { return H5T_NATIVE_UINT64; } static constexpr hsize_t cols = 1; };
template <> struct Layout<std::int32_t> { static hid_t type() { return H5T_NATIVE_INT32; } static constexpr hsize_t cols = 1; };
template <> struct Layout<Eigen::Vector3d> { static hid_t type() { return H5T_NATIVE_DOUBLE; } static constexpr hsize_t cols = 3; };
template <> struct Layout<Eigen::Quaterniond> { static hid_t type() { return H5T_NATIVE_DOUBLE; } static constexpr hsize_t cols = 4; };
static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double));
static_assert(sizeof(Eigen::Quaterniond) == 4 * sizeof(double));

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("checkpoint: HDF5 failed to " + what);
}

template <class T>
void writeArray(hid_t group, const std::string& name, const std::vector<T>& v) {
  const hsize_t dims[2] = {v.size(), Layout<T>::cols};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t set = H5Dcreate2(group, name.c_str(), Layout<T>::type(), space, H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error("checkpoint: cannot create dataset " + name);
  const T dummy{};
  check(H5Dwrite(set, Layout<T>::type(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                 v.empty() ? &dummy : v.data()),
        "write " + name);
  H5Dclose(set);
  H5Sclose(space);
}

template <class T>
std::vector<T> readArray(hid_t group, const std::string& name) {
  const hid_t set = H5Dopen2(group, name.c_str(), H5P_DEFAULT);
  if (set < 0) throw std::runtime_error("checkpoint: missing dataset " + name);
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  if (dims[1] != Layout<T>::cols) throw std::runtime_error("checkpoint: bad shape of " + name);
  std::vector<T> v(dims[0]);
  T dummy{};
  check(H5Dread(set, Layout<T>::type(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                v.empty() ? &dummy : v.data()),
        "read " + name);
  H5Sclose(space);
  H5Dclose(set);
  return v;
}

template <class T>
void writeScalar(hid_t group, const std::string& name, T value) {
  writeArray(group, name, std::vector<T>{value});
}

template <class T>
T readScalar(hid_t group, const std::string& name) {
  const auto v = readArray<T>(group, name);
  if (v.size() != 1) throw std::runtime_error("checkpoint: " + name + " is not a scalar");
  return v[0];
}

// Contact records as parallel arrays: <prefix>first, <prefix>second, springs and rolling torques.
template <class Record, class First, class Second>
void writeContacts(hid_t group, const std::string& prefix, const std::vector<Record>& records,
                   First first, Second second) {
  std::vector<std::int64_t> a, b;
  std::vector<Eigen::Vector3d> spring, rolling;
  for (const auto& r : records) {
    a.push_back(first(r));
    b.push_back(second(r));
    spring.push_back(r.state.tangentialSpring);
    rolling.push_back(r.state.rollingTorque);
  }
  writeArray(group, prefix + "first", a);
  writeArray(group, prefix + "second", b);
  writeArray(group, prefix + "tangential_spring", spring);
  writeArray(group, prefix + "rolling_torque", rolling);
}

template <class Record, class Make>
std::vector<Record> readContacts(hid_t group, const std::string& prefix, Make make) {
  const auto a = readArray<std::int64_t>(group, prefix + "first");
  const auto b = readArray<std::int64_t>(group, prefix + "second");
  const auto spring = readArray<Eigen::Vector3d>(group, prefix + "tangential_spring");
  const auto rolling = readArray<Eigen::Vector3d>(group, prefix + "rolling_torque");
  std::vector<Record> records;
  for (std::size_t k = 0; k < a.size(); ++k) records.push_back(make(a[k], b[k], ContactState{spring[k], rolling[k]}));
  return records;
}

}  // namespace

void writeCheckpoint(hid_t group, const WorldState& s) {
  writeScalar(group, "time_s", s.time_s);
  writeScalar(group, "step", s.step);
  writeScalar(group, "next_id", s.next_id);
  writeScalar<std::int32_t>(group, "forces_valid", s.forces_valid ? 1 : 0);
  Particles::forEachArray(s.particles, [&](const char* name, const auto& array) {
    writeArray(group, std::string("particles.") + name, array);
  });
  writeContacts(group, "stone_contact.", s.stoneContacts, [](const auto& r) { return r.idA; },
                [](const auto& r) { return r.idB; });
  writeContacts(group, "wall_contact.", s.wallContacts, [](const auto& r) { return r.id; },
                [](const auto& r) { return static_cast<std::int64_t>(r.wall); });
  writeScalar(group, "collisions.total", s.collisions.total);
  writeScalar(group, "collisions.in_window", s.collisions.in_window);
  writeScalar(group, "collisions.window_start_s", s.collisions.window_start_s);
  writeScalar<std::int32_t>(group, "removal.has_outlet", s.removal.outlet_height_m ? 1 : 0);
  writeScalar(group, "removal.outlet_height_m", s.removal.outlet_height_m.value_or(0.0));
  writeScalar(group, "removal.inserted_mass_kg", s.removal.inserted_mass_kg);
  std::vector<double> times, masses;
  std::vector<std::int64_t> ids;
  for (const auto& r : s.removal.log) {
    times.push_back(r.time_s);
    ids.push_back(r.id);
    masses.push_back(r.mass_kg);
  }
  writeArray(group, "removal.log.time_s", times);
  writeArray(group, "removal.log.id", ids);
  writeArray(group, "removal.log.mass_kg", masses);
}

WorldState readCheckpoint(hid_t group) {
  WorldState s;
  s.time_s = readScalar<double>(group, "time_s");
  s.step = readScalar<std::uint64_t>(group, "step");
  s.next_id = readScalar<std::int64_t>(group, "next_id");
  s.forces_valid = readScalar<std::int32_t>(group, "forces_valid") != 0;
  Particles::forEachArray(s.particles, [&](const char* name, auto& array) {
    array = readArray<typename std::decay_t<decltype(array)>::value_type>(
        group, std::string("particles.") + name);
  });
  s.stoneContacts = readContacts<StoneContactRecord>(
      group, "stone_contact.", [](auto a, auto b, ContactState c) { return StoneContactRecord{a, b, c}; });
  s.wallContacts = readContacts<WallContactRecord>(group, "wall_contact.", [](auto a, auto b, ContactState c) {
    return WallContactRecord{a, static_cast<std::int32_t>(b), c};
  });
  s.collisions.total = readScalar<std::uint64_t>(group, "collisions.total");
  s.collisions.in_window = readScalar<std::uint64_t>(group, "collisions.in_window");
  s.collisions.window_start_s = readScalar<double>(group, "collisions.window_start_s");
  if (readScalar<std::int32_t>(group, "removal.has_outlet"))
    s.removal.outlet_height_m = readScalar<double>(group, "removal.outlet_height_m");
  s.removal.inserted_mass_kg = readScalar<double>(group, "removal.inserted_mass_kg");
  const auto times = readArray<double>(group, "removal.log.time_s");
  const auto ids = readArray<std::int64_t>(group, "removal.log.id");
  const auto masses = readArray<double>(group, "removal.log.mass_kg");
  for (std::size_t k = 0; k < times.size(); ++k) s.removal.log.push_back({times[k], ids[k], masses[k]});
  return s;
}

}  // namespace ballast::dem
