#!/usr/bin/env bash
# Installs the dependencies, builds Skein and runs every test.
# Usage: scripts/test.sh            Release build (build/release)
#        scripts/test.sh --asan     Debug build with AddressSanitizer + UBSan (build/asan)
# With SKEIN_WERROR=1 in the environment, compiler warnings in Skein's code are errors (CI sets
# it); without it they are not, even in a build directory configured with it before.
#
# Compiles go through ccache (~/.cache/ccache) when it is installed. Tests run in parallel
# (TEST_JOBS at a time, default: the test preset's), slowest first: ctest's measured costs
# (CTestCostData.txt) are kept in ~/.cache/skein/ctest/ between clones. Each phase's wall time
# and the ten slowest tests are printed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=release
if [ "${1:-}" = "--asan" ]; then preset=asan; fi
werror=OFF
if [ "${SKEIN_WERROR:-0}" = 1 ]; then werror=ON; fi
bash scripts/install_deps.sh

phases=()
timed() { # NAME COMMAND...
  local name=$1 t0=$SECONDS rc=0
  shift
  "$@" || rc=$?
  phases+=("$(printf '%-10s %5d s%s' "$name" $((SECONDS - t0)) "$([ $rc = 0 ] || echo "  FAILED (exit $rc)")")")
  return $rc
}
report() {
  local rc=$?
  set +e +o pipefail  # nothing in the report may change the exit code
  echo "=== test.sh ($preset): wall time by phase"
  printf '  %s\n' "${phases[@]}"
  if [ -f "$log" ]; then
    echo "=== test.sh ($preset): the ten slowest tests"
    sed -n 's/^ *[0-9]*\/[0-9]* Test *#[0-9]*: \([^ ]*\) .* \([0-9.]*\) sec$/\2 \1/p' "$log" \
      | sort -rn | awk 'NR <= 10 { printf "  %7.1f s  %s\n", $1, $2 }'
  fi
  exit "$rc"
}
build=build/$preset
log=$build/Testing/last_ctest.log
rm -f "$log"
trap report EXIT

timed configure cmake --preset "$preset" -DSKEIN_WERROR="$werror"
if command -v ccache > /dev/null; then ccache --zero-stats > /dev/null; fi
timed build cmake --build --preset "$preset"
if command -v ccache > /dev/null; then
  # ccache 4.7's --print-stats: one "name<TAB>value" a line.
  ccache --print-stats | awk -F'\t' '$1 ~ /^(direct_cache_hit|preprocessed_cache_hit|cache_miss)$/ { n[$1] = $2 }
    END { printf "=== test.sh: ccache: %d compiles from the cache, %d compiled\n",
          n["direct_cache_hit"] + n["preprocessed_cache_hit"], n["cache_miss"] }'
fi

# ctest orders by the costs it measured last time; a fresh clone gets them from the cache.
costs=$build/Testing/Temporary/CTestCostData.txt
kept=${XDG_CACHE_HOME:-$HOME/.cache}/skein/ctest/$preset-CTestCostData.txt
if [ ! -f "$costs" ] && [ -f "$kept" ]; then
  mkdir -p "$(dirname "$costs")"
  cp "$kept" "$costs"
fi
jobs=()
if [ -n "${TEST_JOBS:-}" ]; then jobs=(--parallel "$TEST_JOBS"); fi
mkdir -p "$(dirname "$log")"
t0=$SECONDS
rc=0
ctest --preset "$preset" "${jobs[@]}" 2>&1 | tee "$log" || rc=${PIPESTATUS[0]}
phases+=("$(printf '%-10s %5d s%s' test $((SECONDS - t0)) "$([ $rc = 0 ] || echo "  FAILED (exit $rc)")")")
if [ -f "$costs" ]; then
  mkdir -p "$(dirname "$kept")"
  cp "$costs" "$kept.tmp.$$" && mv "$kept.tmp.$$" "$kept"
fi
exit "$rc"
