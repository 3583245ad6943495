#!/usr/bin/env bash
# Installs the dependencies, builds Skein and runs every test.
# Usage: scripts/test.sh            Release build (build/release)
#        scripts/test.sh --asan     Debug build with AddressSanitizer + UBSan (build/asan)
# With SKEIN_WERROR=1 in the environment, compiler warnings in Skein's code are errors (CI sets
# it); without it they are not, even in a build directory configured with it before.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=release
if [ "${1:-}" = "--asan" ]; then preset=asan; fi
werror=OFF
if [ "${SKEIN_WERROR:-0}" = 1 ]; then werror=ON; fi
bash scripts/install_deps.sh
cmake --preset "$preset" -DSKEIN_WERROR="$werror"
cmake --build --preset "$preset"
ctest --preset "$preset"
