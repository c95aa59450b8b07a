#!/usr/bin/env bash
# Configures and builds into ./build (or $ETF_BUILD_DIR) with the system VTK 9.1.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${ETF_BUILD_DIR:-$top/build}
# VTK's Python modules belong to /usr/bin/python3, not to any other python3 on PATH.
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
cmake --build "$build" -j "$(nproc)"
