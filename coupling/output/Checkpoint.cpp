#include "coupling/output/Checkpoint.h"

#include <hdf5.h>

#include <stdexcept>

#include "coupling/output/AtomicFile.h"
#include "dem/io/Checkpoint.h"

namespace ballast::coupling {

namespace {
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

bool writeVector(hid_t file, const char* name, const std::vector<double>& v) {
  const hsize_t n = v.size();
  Handle space{H5Screate_simple(1, &n, nullptr), H5Sclose};
  Handle set{H5Dcreate2(file, name, H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  return set.id >= 0 && (n == 0 || H5Dwrite(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0);
}

template <class T>
bool writeScalar(hid_t file, const char* name, hid_t type, T value) {
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle set{H5Dcreate2(file, name, type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  return set.id >= 0 && H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value) >= 0;
}

bool writeString(hid_t file, const char* name, const std::string& s) {
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, s.size() + 1);
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle set{H5Dcreate2(file, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  return set.id >= 0 && H5Dwrite(set.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.c_str()) >= 0;
}

std::vector<double> readVector(hid_t file, const char* name, const std::string& path) {
  Handle set{H5Dopen2(file, name, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) throw OutputError(path + ": checkpoint has no dataset " + name);
  Handle space{H5Dget_space(set.id), H5Sclose};
  const hssize_t n = H5Sget_simple_extent_npoints(space.id);
  std::vector<double> v(std::size_t(n > 0 ? n : 0));
  if (n > 0 && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw OutputError(path + ": cannot read " + name);
  return v;
}

template <class T>
T readScalar(hid_t file, const char* name, hid_t type, const std::string& path) {
  Handle set{H5Dopen2(file, name, H5P_DEFAULT), H5Dclose};
  T v{};
  if (set.id < 0 || H5Dread(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v) < 0)
    throw OutputError(path + ": checkpoint has no readable " + name);
  return v;
}

std::string readString(hid_t file, const char* name, const std::string& path) {
  Handle set{H5Dopen2(file, name, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) throw OutputError(path + ": checkpoint has no " + name);
  Handle type{H5Dget_type(set.id), H5Tclose};
  std::string s(H5Tget_size(type.id), '\0');
  if (H5Dread(set.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()) < 0)
    throw OutputError(path + ": cannot read " + name);
  s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
  return s;
}
}  // namespace

// HDF5 1.10 keeps a file whose final flush failed (disk full) in its table, and its exit handler
// then crashes closing it again (a run that reported "cannot write" would end in SIGSEGV instead of
// exit code 4). Its exit handler is not installed: the process ends without HDF5's cleanup.
static void skipHdf5ExitHandler() {
  static const bool once = [] {
    H5dont_atexit();
    return true;
  }();
  (void)once;
}

void writeCheckpoint(const std::filesystem::path& path, const CheckpointData& d) {
  skipHdf5ExitHandler();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  writeAtomically(path, [&](const std::string& tmp) {
    Handle file{H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
    if (file.id < 0) return false;
    bool ok = writeScalar(file.id, "steps", H5T_NATIVE_INT64, d.steps) &&
              writeScalar(file.id, "time_s", H5T_NATIVE_DOUBLE, d.time_s) &&
              writeScalar(file.id, "series_rows", H5T_NATIVE_INT64, d.seriesRows) &&
              writeScalar(file.id, "blocks", H5T_NATIVE_INT64, d.blocks) &&
              writeString(file.id, "scene_toml", d.sceneToml) && writeVector(file.id, "fluid_state", d.fluid);
    if (d.world) {
      Handle group{H5Gcreate2(file.id, "dem", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
      ok = ok && group.id >= 0;
      try {
        if (ok) dem::writeCheckpoint(group.id, *d.world);
      } catch (const std::runtime_error&) {
        ok = false;  // writeAtomically names the file and keeps the previous checkpoint
      }
      ok = ok && writeVector(file.id, "coupling_state", d.coupling);
    }
    return ok && H5Fflush(file.id, H5F_SCOPE_GLOBAL) >= 0;
  });
}

CheckpointData readCheckpoint(const std::filesystem::path& path) {
  skipHdf5ExitHandler();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string p = path.string();
  Handle file{H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw OutputError(p + ": not a readable HDF5 checkpoint");
  CheckpointData d;
  d.steps = readScalar<std::int64_t>(file.id, "steps", H5T_NATIVE_INT64, p);
  d.time_s = readScalar<double>(file.id, "time_s", H5T_NATIVE_DOUBLE, p);
  d.seriesRows = readScalar<std::int64_t>(file.id, "series_rows", H5T_NATIVE_INT64, p);
  d.sceneToml = readString(file.id, "scene_toml", p);
  if (H5Lexists(file.id, "blocks", H5P_DEFAULT) > 0) d.blocks = readScalar<std::int64_t>(file.id, "blocks", H5T_NATIVE_INT64, p);
  d.fluid = readVector(file.id, "fluid_state", p);
  if (H5Lexists(file.id, "dem", H5P_DEFAULT) > 0) {
    Handle group{H5Gopen2(file.id, "dem", H5P_DEFAULT), H5Gclose};
    if (group.id < 0) throw OutputError(p + ": cannot open group dem");
    try {
      d.world = dem::readCheckpoint(group.id);
    } catch (const std::runtime_error& e) {
      throw OutputError(p + ": " + e.what());
    }
    d.coupling = readVector(file.id, "coupling_state", p);
  }
  return d;
}

}  // namespace ballast::coupling
