#!/usr/bin/env bash
# Runs the libFuzzer targets of build/asan (`cmake --preset asan && cmake --build --preset asan`;
# or build/fuzz, `--preset fuzz`, or FUZZ_BUILD=DIR) on their committed seed corpora and the
# inputs of fuzz/regressions/, one after the other.
#   fuzz/run.sh [SECONDS] [TARGET...]     default: 10 s each, every target
# New inputs go to <build>/corpus/<target>/ (the committed fuzz/corpus/ is only read); a crash
# is written to <build>/artifacts/<target>/ and makes the script fail. Extra libFuzzer flags:
# FUZZ_FLAGS="-jobs=1 -workers=1" etc.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-10}"
shift || true
targets=("$@")
if ((${#targets[@]} == 0)); then targets=(fuzz_scenario fuzz_inspect_line fuzz_urdf); fi
# The targets are built by the asan preset (with the suite) or the fuzz preset (targets only).
build="${FUZZ_BUILD:-$here/build/asan}"
if [ -z "${FUZZ_BUILD:-}" ] && [ ! -d "$build/fuzz" ]; then build="$here/build/fuzz"; fi
status=0
# Leaks inside third-party parsers that impnav cannot mend (fuzz/lsan.supp says which and why).
export LSAN_OPTIONS="suppressions=$here/fuzz/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
for t in "${targets[@]}"; do
  bin="$build/fuzz/$t"
  [ -x "$bin" ] || { echo "fuzz: $bin is missing (cmake --build --preset fuzz)" >&2; exit 2; }
  work="$build/corpus/$t"
  artifacts="$build/artifacts/$t"
  mkdir -p "$work" "$artifacts"
  seeds=("$here/fuzz/corpus/$t")
  if [ -d "$here/fuzz/regressions/$t" ]; then seeds+=("$here/fuzz/regressions/$t"); fi
  dict=()
  if [ -f "$here/fuzz/${t#fuzz_}.dict" ]; then dict=(-dict="$here/fuzz/${t#fuzz_}.dict"); fi
  echo "fuzz: $t for ${seconds} s"
  # -rss_limit_mb: a scenario is small; more memory than this is a bug in itself.
  if ! "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$artifacts/" "${dict[@]}" ${FUZZ_FLAGS:-} \
      "$work" "${seeds[@]}" >"$build/$t.log" 2>&1; then
    echo "fuzz: $t FAILED; see $build/$t.log and $artifacts/" >&2
    tail -n 40 "$build/$t.log" >&2
    status=1
  else
    grep -E '^stat::number_of_executed_units|^Done' "$build/$t.log" || true
  fi
done
exit "$status"
