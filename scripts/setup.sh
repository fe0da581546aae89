#!/usr/bin/env bash
# impnav's one source of dependencies: installs every Debian package the build, the tests, the
# benchmarks and the report need. Idempotent: installs only what is missing. Run as root (or with
# sudo available) on Debian 12.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  libeigen3-dev            # linear algebra (fixed-size arms)
  libyaml-cpp-dev          # scenario files
  libcli11-dev             # command line
  nlohmann-json3-dev       # JSON outputs
  libfmt-dev               # formatting
  libgtest-dev libgmock-dev googletest   # tests
  libbenchmark-dev         # Google Benchmark
  libmujoco-dev libqhull-dev  # independent engine for tests and benchmarks (its CMake config
                              # names the qhull headers)
  liborocos-kdl-dev        # second reference in the benchmarks
  liburdfdom-dev           # URDF arms (src/model/urdf_loader.cpp)
  libfcl-dev               # collision distances between link and obstacle geometry
  libompl-dev              # RRT-Connect, the planner baseline of impnav_clutter_bench (docs/benchmark.md)
  gnuplot-nox              # pictures (cairo terminals)
  chromium                 # the report's browser test
  nodejs npm               # drives Chromium in the browser test (playwright-core)
  clang libclang-rt-14-dev # sanitizers and libFuzzer
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module (python/) and its tests
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    # a tool that is already on PATH from elsewhere (e.g. a newer node) is fine
    case "$p" in
      nodejs) command -v node >/dev/null 2>&1 && continue ;;
      npm) command -v npm >/dev/null 2>&1 && continue ;;
    esac
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present"
fi

# The browser test's one npm package (playwright-core drives the system Chromium; it downloads no
# browser). Pinned in tests/browser/package.json / package-lock.json.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ -f "$here/tests/browser/package.json" ] && [ ! -d "$here/tests/browser/node_modules/playwright-core" ]; then
  (cd "$here/tests/browser" && npm ci --no-audit --no-fund --silent 2>/dev/null || npm install --no-audit --no-fund --silent)
fi

# The 3-D view (view.html of every run): three.js and esbuild, pinned in view/package-lock.json,
# bundled once into view/dist/viewer.js, which impnav inlines into each page.
if [ -f "$here/view/package.json" ]; then
  if [ ! -d "$here/view/node_modules/three" ] || [ ! -d "$here/view/node_modules/esbuild" ]; then
    (cd "$here/view" && { npm ci --no-audit --no-fund --silent 2>/dev/null || npm install --no-audit --no-fund --silent; })
  fi
  (cd "$here/view" && npm run --silent build)
fi
