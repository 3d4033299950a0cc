#!/usr/bin/env bash
# Installs every Debian 12 package ThermalSLAM needs to build, test and run.
# Idempotent: when every package is already installed it returns in well under a second.
# Also installs three.js (npm) for the curing report's 3D view.
set -euo pipefail

PACKAGES=(
  # Build tools.
  build-essential cmake pkg-config ccache git
  # Core libraries.
  libeigen3-dev libceres-dev libprotobuf-dev protobuf-compiler libabsl-dev
  libgflags-dev libgoogle-glog-dev liblua5.3-dev libnanoflann-dev
  libsqlite3-dev zlib1g-dev
  libopencv-dev
  # The Bazel build (scripts/bazel_test.sh), offline with Bazel 4.2.3.
  bazel-bootstrap
  # Tests and benchmarks.
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  # Headless browser: tests/curing_report_test.cc renders the curing report
  # and prints it to PDF (monitor report --pdf); pdftoppm renders it back.
  chromium poppler-utils
  # The report's 3D view: three.js from npm (install_web_packages below).
  nodejs npm
  # ROS 1 bags (C++ storage API and message headers) and Python's rosbag for tests.
  librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev
  python3-rosbag python3-sensor-msgs python3-nav-msgs python3-numpy python3-protobuf
)

# Packages another one may provide instead (NodeSource's nodejs bundles npm
# and conflicts with Debian's): present when their command is.
declare -A COMMAND_OF=([npm]=npm)

# three.js into thermal_slam/curing/web/node_modules, exactly the version of
# its package-lock.json (the report inlines its module file); nothing to do
# when that version is there.
install_web_packages() {
  local web
  web="$(cd "$(dirname "$0")/.." && pwd)/thermal_slam/curing/web"
  local want have
  want=$(node -p "require('$web/package-lock.json').packages['node_modules/three'].version")
  have=$(node -p "try { require('$web/node_modules/three/package.json').version } catch (e) { '' }")
  if [ "$want" = "$have" ]; then return 0; fi
  echo "Installing three.js $want into $web (npm ci)"
  npm ci --prefix "$web" --no-audit --no-fund --loglevel=error
}

missing=()
for p in "${PACKAGES[@]}"; do
  if [[ -n "${COMMAND_OF[$p]:-}" ]] && command -v "${COMMAND_OF[$p]}" >/dev/null; then
    continue
  fi
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  install_web_packages
  exit 0
fi

echo "Installing ${#missing[@]} missing Debian packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
install_web_packages
