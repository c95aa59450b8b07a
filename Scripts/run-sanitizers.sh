#!/usr/bin/env bash
# Builds the project with AddressSanitizer + UndefinedBehaviorSanitizer into
# ./build-asan (or $ETF_SANITIZER_BUILD_DIR) and runs the tests that need no
# OpenGL: the Core maths, the ETF set and its JSON IO, the histogram and the
# fit. Any sanitizer report fails the run (-fno-sanitize-recover=all).
#
#   bash Scripts/run-sanitizers.sh              # clang (adds float-cast-overflow)
#   ETF_SANITIZER_COMPILER=gcc bash Scripts/run-sanitizers.sh
#
# Extra arguments go to ctest (e.g. -R Histogram).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${ETF_SANITIZER_BUILD_DIR:-$top/build-asan}
compiler=${ETF_SANITIZER_COMPILER:-clang}
ETF_SANITIZER_DEPENDENCIES=1 bash "$top/Scripts/install-dependencies.sh"

sanitizers="address,undefined"
if [ "$compiler" = clang ]; then
  # clang only: NaN or out-of-range floats cast to integers (UB that gcc does not check).
  sanitizers="$sanitizers,float-cast-overflow"
  cc=clang; cxx=clang++
else
  cc=gcc; cxx=g++
fi
flags="-fsanitize=$sanitizers -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1"

cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=$cc -DCMAKE_CXX_COMPILER=$cxx \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=$sanitizers" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=$sanitizers" \
  -DVTKETF_WRAP_PYTHON=OFF -DVTKETF_BUILD_APPS=OFF -DVTKETF_BUILD_HEADLESS=OFF \
  -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
# Only what the non-OpenGL tests need: the sanitized build is slow on 2 cores.
labels='^(Core|CommonTransferFunction|IOJSON|FiltersHistogram|FiltersMixture)$'
# (The fuzzer's harness is built by Scripts/run-fuzzer.sh, not here.)
targets=$(cd "$build" && ctest -N -L "$labels" | sed -n 's/^ *Test *#[0-9]*: [A-Za-z]*\.\(Cxx\.\)\{0,1\}//p' | grep -v '^Python\.' | sort -u)
cmake --build "$build" -j "$(nproc)" --target $targets
cd "$build"
# Leaks are reported too; VTK's own singletons are freed at exit.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --output-on-failure -j "$(nproc)" -L "$labels" -E "Python\." "$@"
