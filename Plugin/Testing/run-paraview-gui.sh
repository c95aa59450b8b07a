#!/usr/bin/env bash
# Runs the ParaView GUI with a Python script (--script) under its own Xvfb
# (xvfb-run-displayfd.sh), with a HOME of its own whose settings skip the
# welcome dialog (it would cover the window). The script reports through a
# result file, since a failing --script leaves the GUI open: the test fails
# unless the file says "PASS".
#   run-paraview-gui.sh <paraview> <pv prefix> <script> <result file> <timeout s>
set -euo pipefail
paraview=$1 prefix=$2 script=$3 result=$4 limit=$5
here=$(cd "$(dirname "$0")" && pwd)
if ! /usr/bin/python3 -c "import PyQt5.QtTest" 2>/dev/null; then
  echo "PyQt5 is not installed (python3-pyqt5; ETF_PARAVIEW_GUI=1 Scripts/install-paraview.sh): skipped"
  exit 125
fi
home=$(mktemp -d)
trap 'rm -rf "$home"' EXIT
mkdir -p "$home/.config/ParaView"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n' >"$home/.config/ParaView/ParaView5.11.0.ini"
rm -f "$result"
export HOME="$home" ETF_GUI_RESULT="$result" ETF_GUI_PYTHON_DIR="$(dirname "$script")"
export PYTHONPATH="$prefix/usr/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
XVFB_SCREEN=1400x900x24 timeout "$limit" "$here/xvfb-run-displayfd.sh" \
  "$paraview" --script="$script" || true
if [ ! -f "$result" ]; then
  echo "ERROR: no result from $script (ParaView exited or timed out without one)"
  exit 1
fi
cat "$result"
grep -q '^PASS' "$result"
