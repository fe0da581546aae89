#!/usr/bin/env bash
# The main job: sets up (Debian packages), builds, and runs every bundled thesis scenario into the
# thesis-figures report, figures/index.html (open it straight from disk).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release -j"$(nproc)"
build/release/impnav figures --out figures
echo "Open $(pwd)/figures/index.html in a browser."
