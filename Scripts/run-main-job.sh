#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job on the shipped Engine CT:
# fits the mixture, prints the components, writes the histogram with the ETF ellipses
# (and the ETFs as JSON) into ./output.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${ETF_BUILD_DIR:-$top/build}
bash "$top/Scripts/install-dependencies.sh"
bash "$top/Scripts/build.sh"
mkdir -p "$top/output"
"$build/bin/etf-explore" "$top/Data/engine_ct.nhdr" --output "$top/output/engine" "$@"
