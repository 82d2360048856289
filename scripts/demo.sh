#!/usr/bin/env bash
# The main job on the built-in demo, from a fresh Debian 12 machine: installs the dependencies
# (scripts/setup.sh), builds the `ovoid` command and runs `ovoid demo`, which writes output/demo/.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
mkdir -p "$here/build"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release > "$here/build/configure.log" 2>&1 ||
  { cat "$here/build/configure.log"; exit 1; }
cmake --build "$here/build" --target ovoid -j "$(nproc)"
cd "$here"
exec "$here/build/app/ovoid" demo
