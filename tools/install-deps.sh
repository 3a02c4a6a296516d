#!/usr/bin/env bash
# Installs the Debian 12 packages ballast needs, if any is missing (idempotent, quiet when done).
# Why each one is there: see README.md, "Dependencies".
set -euo pipefail
packages=(
  g++ make cmake                   # C++20 compiler, build
  libeigen3-dev                    # small vectors and quaternions in the DEM
  libhdf5-dev                      # checkpoints
  libtomlplusplus-dev              # case files
  libcli11-dev                     # command line
  nlohmann-json3-dev               # summary.json
  libgtest-dev                     # tests
  paraview paraview-dev python3-paraview   # VTK 9 writers (paraview-dev) and pvpython to check them
  python3-matplotlib               # report plots
  libopenmpi-dev openmpi-bin       # MPI domain decomposition (lbm/parallel, its tests; not the ballast executable)
  xvfb                             # a display for pvpython's off-screen pictures (tools/report/render_stones.py)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
