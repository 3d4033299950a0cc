#!/usr/bin/env bash
# Installs every Debian 12 package ThermalSLAM needs to build, test and run.
# Idempotent: when every package is already installed it returns in well under a second.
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
  # ROS 1 bags (C++ storage API and message headers) and Python's rosbag for tests.
  librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev
  python3-rosbag python3-sensor-msgs python3-nav-msgs python3-numpy python3-protobuf
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "Installing ${#missing[@]} missing Debian packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
