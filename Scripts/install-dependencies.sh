#!/usr/bin/env bash
# Installs what the project needs on Debian 12 (as root, or through sudo).
# Tests and the main job need the first list; the benchmarks' plots and the
# scikit-learn comparison need the second (ETF_BENCHMARK_DEPENDENCIES=1); the
# sanitizer and fuzzer builds need clang and its runtimes
# (ETF_SANITIZER_DEPENDENCIES=1).
set -euo pipefail
packages=(build-essential cmake libvtk9-dev python3-vtk9 libeigen3-dev
  xvfb xauth mesa-utils libgl1-mesa-dri libegl-dev libegl-mesa0 python3-numpy)
if [ "${ETF_BENCHMARK_DEPENDENCIES:-0}" = 1 ]; then
  packages+=(python3-sklearn python3-matplotlib)
fi
if [ "${ETF_SANITIZER_DEPENDENCIES:-0}" = 1 ]; then
  packages+=(clang libclang-rt-14-dev)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
