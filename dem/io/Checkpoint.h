#pragma once
// HDF5 (C API) write/read of a WorldState into a caller-owned group: one dataset per array
// (N x 3 for vectors, N x 4 for quaternions stored as x, y, z, w), so that a restart is bit for bit.
#include "dem/io/WorldState.h"

#include <hdf5.h>

namespace ballast::dem {

void writeCheckpoint(hid_t group, const WorldState& state);
WorldState readCheckpoint(hid_t group);

}  // namespace ballast::dem
