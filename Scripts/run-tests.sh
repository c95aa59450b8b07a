#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (rendering tests under Xvfb).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${ETF_BUILD_DIR:-$top/build}
bash "$top/Scripts/install-dependencies.sh"
bash "$top/Scripts/build.sh"
cd "$build"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure -j 2 "$@"
