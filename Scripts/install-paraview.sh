#!/usr/bin/env bash
# Installs Debian 12's ParaView 5.11 for the plugin build (Plugin/) and prepares
# a private prefix in which ParaView's CMake package and pvpython work.
#
#   bash Scripts/install-paraview.sh [PREFIX]      (default: $ETF_PARAVIEW_PREFIX
#                                                  or /opt/vtketf-paraview)
#   ETF_PARAVIEW_GUI=1 also installs the Qt development packages (the GUI
#   plugin: the ETF editor dock panel) and python3-pyqt5 (its test).
#
# Why a private prefix (Documentation/paraview.md): python3-paraview, the only
# package with pvpython and ParaView's Python modules, removes libvtk9-dev and
# python3-vtk9, which the system-VTK build needs. So paraview + paraview-dev are
# installed --no-install-recommends, python3-paraview is only unpacked into the
# prefix, and the system's ParaView files are linked in beside it. The CMake
# package is a real copy (through a symlink its targets files put the prefix
# back to /usr, where vtkmodules/ does not exist) and so is pvbatch (it finds
# its Python modules relative to itself). Idempotent: a finished prefix is
# left as it is (it records the package versions it was made from).
set -euo pipefail
prefix=${1:-${ETF_PARAVIEW_PREFIX:-/opt/vtketf-paraview}}
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
export DEBIAN_FRONTEND=noninteractive

packages=(paraview paraview-dev openmpi-bin libopenmpi-dev xvfb xauth)
if [ "${ETF_PARAVIEW_GUI:-0}" = 1 ]; then
  # python3-pyqt5 (Debian's, the same Qt 5.15 as ParaView's): the GUI panel
  # test drives the panel with QTest from the GUI's Python.
  packages+=(qtbase5-dev libqt5svg5-dev qttools5-dev libqt5opengl5-dev python3-pyqt5)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
if dpkg-query -W -f='${Status}' python3-paraview 2>/dev/null | grep -q "install ok installed"; then
  echo "install-paraview: python3-paraview is installed system-wide; it removed" \
    "libvtk9-dev/python3-vtk9 (the system-VTK build needs them): apt-get remove python3-paraview" >&2
  exit 1
fi

arch=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)
pv_version=$(dpkg-query -W -f='${Version}' paraview)
stamp="$prefix/.vtketf-prefix"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$pv_version" ]; then
  exit 0
fi

$sudo mkdir -p "$prefix"
$sudo chown "$(id -u):$(id -g)" "$prefix"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
chmod 777 "$work" # apt-get download runs as _apt, which must write there
(cd "$work" && apt-get download -qq "python3-paraview=$pv_version")
rm -rf "$prefix/usr"
dpkg-deb -x "$work"/python3-paraview_*.deb "$prefix"

# Link every file of the installed paraview/paraview-dev packages under
# /usr/lib/<arch> and /usr/bin into the prefix (directories made, files linked).
for pkg in paraview paraview-dev; do
  dpkg-query -L "$pkg" | while read -r f; do
    case "$f" in
      /usr/lib/"$arch"/*|/usr/bin/*) ;;
      *) continue ;;
    esac
    [ -f "$f" ] || [ -L "$f" ] || continue
    target="$prefix$f"
    [ -e "$target" ] || [ -L "$target" ] && continue
    mkdir -p "$(dirname "$target")"
    ln -s "$f" "$target"
  done
done
# The CMake package must be a real copy, pvbatch too (see above).
cmake_dir="usr/lib/$arch/cmake/paraview-5.11"
rm -rf "${prefix:?}/$cmake_dir"
cp -a "/$cmake_dir" "$prefix/$cmake_dir"
for exe in pvbatch pvpython; do
  if [ -L "$prefix/usr/bin/$exe" ]; then
    cp --remove-destination "$(readlink -f "$prefix/usr/bin/$exe")" "$prefix/usr/bin/$exe"
  fi
done
[ -e "$prefix/usr/include" ] || ln -s /usr/include "$prefix/usr/include"
[ -e "$prefix/usr/share/paraview-5.11" ] || { mkdir -p "$prefix/usr/share"; ln -s /usr/share/paraview-5.11 "$prefix/usr/share/paraview-5.11" 2>/dev/null || true; }
echo "$pv_version" > "$stamp"
echo "install-paraview: prefix $prefix (ParaView $pv_version);" \
  "configure with -DParaView_DIR=$prefix/$cmake_dir"
