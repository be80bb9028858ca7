#!/usr/bin/env bash
# Installs what jamsim needs to build and test, from Debian's packages, only when something is
# missing (a second run does nothing). Needs root, as on this project's machines. clang and its
# runtime (libFuzzer) serve scripts/fuzz.sh only; the build itself uses g++. matplotlib serves
# tools/plot_trace.py, with pandas tools/plot_study.py; OpenMPI, `mpirun` of a study (docs/studies.md).
# Node.js and npm build the page of `jamsim view` (viewer/, its packages pinned by package-lock.json
# and installed by `npm ci`); an existing node and npm (from any source) are used as they are.
# Chromium, its driver and selenium run the browser tests (tests/browser).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)

packages=(cmake ninja-build g++ libeigen3-dev libboost-dev libyaml-cpp-dev libspdlog-dev libfmt-dev
          nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev python3-matplotlib clang-format
          clang libclang-rt-14-dev python3-pandas libopenmpi-dev openmpi-bin
          chromium chromium-driver python3-selenium)
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(nodejs npm)
fi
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

# The viewer's packages, exactly as locked; again only when the lock file changed since the last time.
viewer=$top/viewer
if ! cmp -s "$viewer/package-lock.json" "$viewer/node_modules/.jamsim-npm-ci"; then
  echo "setup: npm ci in viewer/ (the packages of jamsim view's page)" >&2
  if (cd "$viewer" && npm ci --no-audit --no-fund --loglevel=error >/dev/null); then
    cp "$viewer/package-lock.json" "$viewer/node_modules/.jamsim-npm-ci"
  elif [ "${CI:-}" = "true" ]; then
    echo "setup: npm ci failed in viewer/: under CI the viewer and its browser tests are required" >&2
    exit 1
  else
    echo "setup: warning: npm ci failed in viewer/: jamsim builds without its viewer" \
         "(jamsim view will say so) until scripts/setup.sh runs again with the npm registry reachable" >&2
  fi
fi
