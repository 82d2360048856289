#!/usr/bin/env bash
# Installs the Debian 12 packages that ovoid's build, tests, benchmarks, renderer and every script
# in scripts/ need: a fresh Debian 12 machine runs build.sh, test.sh, demo.sh, valgrind.sh and
# fuzz.sh after this alone. Recommends are not installed, so each package a script calls is named.
# Idempotent: packages already installed are skipped, and nothing runs when all are present.
# Usage: scripts/setup.sh            (as root, or with sudo available)
set -euo pipefail

packages=(
  # build (build.sh, test.sh, demo.sh)
  build-essential cmake pkg-config git ccache
  libeigen3-dev libgmp-dev
  catch2 libbenchmark-dev
  # the JUnit tests read the XML back with expat (tests/support/junit_schema.h)
  libexpat1-dev
  libfcl-dev libccd-dev
  libassimp-dev nlohmann-json3-dev libqhull-dev
  # the renderer: headers at build time, libOSMesa.so.8 / libEGL.so.1 + llvmpipe at run time
  libosmesa6-dev libegl-dev libgl1-mesa-dri libepoxy-dev libgl-dev libstb-dev
  # words on images (render/text.h: stb_truetype from libstb-dev draws DejaVu Sans)
  fonts-dejavu-core
  # the report page's browser test (tests/cli/report_page_browser_test.py: headless Chromium)
  chromium
  # `ovoid bench` plots
  gnuplot-nox
  # formatting (clang-format -i)
  clang-format
  # valgrind.sh
  valgrind
  # fuzz.sh: clang++-14 and its libFuzzer + ASan/UBSan runtimes (libclang_rt.fuzzer-x86_64.a;
  # only a Recommends of clang-14, so named here)
  clang-14 libclang-rt-14-dev
  # readelf / ld for inspecting the binaries (also pulled in by build-essential)
  binutils
)
# the skin layer (anim/skin_tree.cpp, testkit/skin_brute_force.cpp): CGAL's exact predicates
packages+=(libcgal-dev)
# classify_batch's SIMD levels (Highway, run-time dispatch); the Python module and ovoid.batch
packages+=(libhwy-dev pybind11-dev python3-dev python3-numpy python3-distributed)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present" >&2
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
