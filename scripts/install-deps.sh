#!/usr/bin/env bash
# Installs the Debian 12 packages IAC builds, tests and plots with. Idempotent; run as root.
set -euo pipefail
packages=(
  build-essential cmake pkg-config        # compiler and build system
  libeigen3-dev                           # all linear algebra
  libsimbody-dev                          # multibody dynamics of the plant
  libboost-dev libboost-graph-dev         # Boost.Graph (order, loops, DOT), Boost.Odeint
  libgtest-dev libgmock-dev googletest    # unit tests
  libbenchmark-dev                        # performance targets
  libcli11-dev                            # the iac command line
  gnuplot-nox graphviz                    # figures and DOT rendering
  liburdfdom-dev                          # robot models from URDF files
  libyaml-cpp-dev                         # scenario and sweep files
  libmujoco-dev                           # second plant engine and the cross-check
  libopenmpi-dev openmpi-bin              # sweeps over MPI ranks
  clang libclang-rt-14-dev                # libFuzzer targets
  chromium libjs-three                    # browser animation and its test
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
