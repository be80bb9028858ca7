#!/usr/bin/env bash
# Installs what jamsim needs to build and test, from Debian's packages, only when something is
# missing (a second run does nothing). Needs root, as on this project's machines. clang and its
# runtime (libFuzzer) serve scripts/fuzz.sh only; the build itself uses g++. matplotlib serves
# tools/plot_trace.py, with pandas tools/plot_study.py; OpenMPI, `mpirun` of a study (docs/studies.md).
set -euo pipefail

packages=(cmake ninja-build g++ libeigen3-dev libboost-dev libyaml-cpp-dev libspdlog-dev libfmt-dev
          nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev python3-matplotlib clang-format
          clang libclang-rt-14-dev python3-pandas libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: these packages are missing and installing them needs root: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
