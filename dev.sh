#!/usr/bin/env bash
# dev.sh - one command for each everyday job on a fresh Debian 12 machine.
#   ./dev.sh console  install what is missing, build, start the console on the simulated robot
#   ./dev.sh test     install what is missing, build, run every test (what CI runs)
#   ./dev.sh sim      ... start the simulated robot in this terminal instead (no window)
#   ./dev.sh build    install what is missing and build
# Packages come from Debian only (apt-get); run as root or with sudo available.
set -euo pipefail
cd "$(dirname "$0")"
BUILD=${SPOONFUL_BUILD:-build}

PACKAGES=(
  cmake g++ ninja-build pkg-config
  qt6-base-dev qt6-serialport-dev qt6-connectivity-dev qt6-charts-dev
  qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libeigen3-dev libgl-dev libqt6opengl6-dev
  gcc-avr avr-libc arduino-core-avr
  simavr libsimavr-dev libelf-dev
)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "Installing from Debian: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
}

build() {
  install_missing
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$BUILD" --parallel
}

case "${1:-}" in
  build) build ;;
  test)
    build
    ctest --test-dir "$BUILD" --output-on-failure --parallel 2
    ;;
  console)
    build
    exec "$BUILD/app/spoonful-console" --sim "${@:2}"
    ;;
  sim)
    build
    echo "Simulated Spoonful robot. Type a food (rice, soup, yogurt) or a command (\$V, \$S, \$H);"
    echo "'stop' stops. Status once a second on stderr. Ctrl-D or Ctrl-C quits."
    exec "$BUILD/firmware/host/spoonful-sim" --stdio --monitor "${@:2}"
    ;;
  *)
    sed -n '2,7p' "$0"
    exit 2
    ;;
esac
