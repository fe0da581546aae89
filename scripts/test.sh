#!/usr/bin/env bash
# Sets up (Debian packages), builds with warnings as errors, and runs the whole test suite; then
# the same suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang; the same build holds
# the libFuzzer targets), and each libFuzzer target for a few seconds on its seed corpus
# (docs/robustness.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset ci
cmake --build --preset ci -j"$(nproc)"
ctest --preset ci -j"$(nproc)"
cmake --preset asan
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan -j"$(nproc)"
fuzz/run.sh 10
