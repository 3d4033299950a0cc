#!/usr/bin/env bash
# Installs every Debian 12 package ThermalSLAM needs to build, test and run.
# Idempotent: when every package is already installed it returns in well under a second.
# Also installs the npm packages of tests/interop and of the curing report's 3D view
# (three.js in thermal_slam/curing/web), each with npm ci from its package-lock.json.
set -euo pipefail

PACKAGES=(
  # Build tools.
  build-essential cmake pkg-config ccache git
  # Core libraries.
  libeigen3-dev libceres-dev libprotobuf-dev protobuf-compiler libabsl-dev
  libgflags-dev libgoogle-glog-dev liblua5.3-dev libnanoflann-dev
  libsqlite3-dev zlib1g-dev
  # MCAP chunk compression (io/chunk_compression.cc).
  libzstd-dev liblz4-dev
  # SHA-256 of state files (io/site_database_sha256.cc).
  nettle-dev
  libopencv-dev
  # The Bazel build (scripts/bazel_test.sh), offline with Bazel 4.2.3.
  bazel-bootstrap
  # Tests and benchmarks.
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  # The libFuzzer targets (tests/fuzz/run.sh): clang with ASan, UBSan, libFuzzer;
  # lld links the state reader's target (tests/fuzz/CMakeLists.txt).
  clang-14 libfuzzer-14-dev lld-14
  # Headless browser: tests/curing_report_test.cc renders the curing report
  # and prints it to PDF (monitor report --pdf); pdftoppm renders it back.
  chromium poppler-utils
  # ROS 1 bags (C++ storage API and message headers) and Python's rosbag for tests.
  librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev
  python3-rosbag python3-sensor-msgs python3-nav-msgs python3-numpy python3-protobuf
  # Node: interoperability tests against independent MCAP/CDR implementations
  # (tests/interop) and three.js for the report's 3D view (npm packages below).
  nodejs npm
)

root=$(cd "$(dirname "$0")/.." && pwd)

# Names that installed packages provide (e.g. npm, which a nodejs package
# that bundles it provides and conflicts with).
provided=" $(dpkg-query -W -f='${Status} ${Provides}\n' 2>/dev/null |
  sed -n 's/^install ok installed //p' | tr ',' '\n' | sed 's/ (.*//' |
  tr -d ' ' | tr '\n' ' ') "

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" &&
     [[ "$provided" != *" $p "* ]]; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# npm packages exactly as each folder's package-lock.json pins them, into its
# node_modules: the interoperability tests (tests/interop) and three.js for the
# report's 3D view (the report inlines its module file). Skipped when that lock
# file was installed already.
for folder in tests/interop thermal_slam/curing/web; do
  dir="$root/$folder"
  if ! cmp -s "$dir/package-lock.json" "$dir/node_modules/.installed-lock.json"; then
    echo "Installing the npm packages of $folder"
    npm ci --prefix "$dir" --no-audit --no-fund --loglevel=error
    cp "$dir/package-lock.json" "$dir/node_modules/.installed-lock.json"
  fi
done
