#!/usr/bin/env bash
# The ParaView plugin: installs ParaView 5.11 and prepares its prefix
# (Scripts/install-paraview.sh), builds the plugin against ParaView's VTK in
# ./build-paraview (or $ETF_PARAVIEW_BUILD_DIR), and runs its tests (label
# paraview: serial pvbatch, mpiexec -n 2 / -n 3 pvbatch --sym, the pvpython
# state round trip, and with the GUI part the ETF editor dock panel in the
# paraview GUI). Each test starts its own Xvfb. Extra arguments go to ctest.
# ETF_PARAVIEW_GUI=0 leaves out the GUI part (no Qt packages, no panel test).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${ETF_PARAVIEW_BUILD_DIR:-$top/build-paraview}
prefix=${ETF_PARAVIEW_PREFIX:-/opt/vtketf-paraview}
bash "$top/Scripts/install-dependencies.sh"
export ETF_PARAVIEW_GUI=${ETF_PARAVIEW_GUI:-1}
bash "$top/Scripts/install-paraview.sh" "$prefix"
gui=OFF
[ "$ETF_PARAVIEW_GUI" = 1 ] && gui=ON
arch=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DVTKETF_BUILD_PARAVIEW_PLUGIN=ON -DVTKETF_PARAVIEW_GUI=$gui \
  -DParaView_DIR="$prefix/usr/lib/$arch/cmake/paraview-5.11" >/dev/null
cmake --build "$build" -j "$(nproc)"
cd "$build"
ctest --output-on-failure -j "$(nproc)" -L paraview "$@"
