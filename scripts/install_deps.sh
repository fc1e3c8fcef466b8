#!/usr/bin/env bash
# Installs the Debian 12 packages cmerl builds and runs with. Idempotent: installs only what is
# missing and prints nothing when everything is present. Must run as root (CI and the Dockerfile do).
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libeigen3-dev            # dense linear algebra
  libopenblas-dev liblapacke-dev  # LAPACK potrf/potrs for the 'lapack' backend
  libsuitesparse-dev       # CHOLMOD
  libceres-dev             # FLAM least-squares step (pulls glog/gflags)
  libyaml-cpp-dev          # configs
  nlohmann-json3-dev       # manifests
  libcli11-dev             # command line
  libgtest-dev libgmock-dev
  libbenchmark-dev
  gnuplot-nox              # figures (PNG via pngcairo, SVG)
  libtorch-dev             # the neural-network layer (deep CMEs, DQN)
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module (python/)
  python3-scipy python3-pandas  # its sparse weights and DataFrames
  python3-yaml                 # bench/peer reads the run config
  slurmctld slurmd slurm-client munge  # the local Slurm cluster of tests/slurm
  chromium                 # the report tested in a real browser (tests/report)
  clang-14 libclang-rt-14-dev libomp-14-dev  # make check-sanitize and make fuzz (ASan, UBSan, libFuzzer)
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  echo "install_deps: missing Debian packages (${missing[*]}); run 'sudo scripts/install_deps.sh'" >&2
  exit 1
fi
echo "install_deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
