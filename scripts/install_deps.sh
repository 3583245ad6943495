#!/usr/bin/env bash
# Installs every Debian 12 package that Skein's build, tests, benchmarks and app need.
# Idempotent; run as root (or through sudo). Usage: scripts/install_deps.sh
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang-format clang-tidy
  # compile cache and a fast linker (CMakeLists.txt uses both when they are there)
  ccache lld
  # core
  libeigen3-dev libembree-dev libtbb-dev nlohmann-json3-dev libcli11-dev libassimp-dev libstb-dev
  libmeshoptimizer-dev
  # distance fields (Skippy) and STEP/IGES export, for the engines that come next
  libopenvdb-dev libboost-iostreams-dev
  libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-modeling-data-dev
  libocct-foundation-dev
  # render and app
  libglfw3-dev libimgui-dev libepoxy-dev libegl-dev libgl-dev libgles-dev libegl-mesa0
  libgl1-mesa-dri mesa-utils
  # the app's pointer events' own times, from the X server (GLFW's native X11 header includes
  # Xrandr's), and a pen's pressure (XInput 2)
  libx11-dev libxrandr-dev libxi-dev
  # tests and benchmarks (XTest: the pointer tests move the real pointer)
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth libxtst-dev
  # fetching benchmark meshes at benchmark time (npm itself comes with the machine's Node.js;
  # Debian's npm conflicts with it, so scripts/fetch_bench_meshes.sh only checks that npm exists)
  ca-certificates
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install_deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
