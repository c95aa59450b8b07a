#!/usr/bin/env bash
# Runs a command under its own Xvfb, which picks a free display itself
# (-displayfd): several servers may start at once (ctest -j), where xvfb-run -a
# collides. -noreset: a process that closes its last window and opens another
# must not see the server reset.
set -euo pipefail
fifo=$(mktemp -u)
mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 ${XVFB_SCREEN:-1280x1024x24} -noreset -nolisten tcp 3>"$fifo" 2>/dev/null &
xvfb=$!
read -r display <"$fifo"
rm -f "$fifo"
trap 'kill "$xvfb" 2>/dev/null; wait "$xvfb" 2>/dev/null || true' EXIT
export DISPLAY=":$display"
"$@"
