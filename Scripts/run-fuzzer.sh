#!/usr/bin/env bash
# Fuzzes the ETF JSON reader (IO/JSON/Testing/Fuzz) for SECONDS (default 60):
# configures a separate clang build in build-fuzz/ (static, every source with
# ASan + UBSan, float-cast-overflow included, and libFuzzer coverage), builds
# the harness, runs it on a copy of the seed corpus with the dictionary and
# prints the executions and the duration. Exits non-zero on a crash (the input
# is kept in build-fuzz/fuzz-artifacts/). Needs clang and libclang-rt-dev
# (Debian: clang-14 libclang-rt-14-dev); jsoncpp and VTK come uninstrumented
# from the system.
set -euo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ETF_SANITIZER_DEPENDENCIES=1 bash "$root/Scripts/install-dependencies.sh"
build="${VTKETF_FUZZ_BUILD_DIR:-$root/build-fuzz}"
cxx="$(command -v clang++ || command -v clang++-14 || true)"
cc="$(command -v clang || command -v clang-14 || true)"
if [ -z "$cxx" ] || [ -z "$cc" ]; then
  echo "run-fuzzer.sh: clang is needed (apt-get install clang-14 libclang-rt-14-dev)" >&2
  exit 1
fi
mkdir -p "$build"
flags="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow -fsanitize=fuzzer-no-link -fno-omit-frame-pointer -g -O1"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DBUILD_SHARED_LIBS=OFF -DVTKETF_BUILD_FUZZERS=ON -DVTKETF_BUILD_TESTING=OFF \
  -DVTKETF_BUILD_APPS=OFF -DVTKETF_WRAP_PYTHON=OFF -DVTKETF_BUILD_HEADLESS=OFF > "$build/configure.log" \
  || { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" --target FuzzETFJSONReader -j "$(nproc)" > "$build/build.log" \
  || { tail -50 "$build/build.log" >&2; exit 1; }

fuzz="$root/IO/JSON/Testing/Fuzz"
corpus="$build/fuzz-corpus"
artifacts="$build/fuzz-artifacts/"
mkdir -p "$corpus" "$artifacts"
cp -n "$fuzz"/corpus/* "$corpus"/ 2>/dev/null || true
log="$build/fuzz.log"
start=$(date +%s)
status=0
# New inputs go to the working copy of the corpus; the seeds in the tree stay as they are.
ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
"$build/bin/FuzzETFJSONReader" -max_total_time="$seconds" -max_len=16384 \
  -dict="$fuzz/etf-json.dict" -artifact_prefix="$artifacts" -print_final_stats=1 \
  "$corpus" > "$log" 2>&1 || status=$?
elapsed=$(( $(date +%s) - start ))
runs=$(sed -n 's/^Done \([0-9]*\) runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
crashes=$(find "$artifacts" -type f | wc -l)
echo "fuzz: ${runs:-?} executions in ${elapsed} s, corpus $(ls "$corpus" | wc -l) inputs, ${crashes} crash/leak/timeout artifacts (log: $log)"
if [ "$status" -ne 0 ]; then
  tail -60 "$log" >&2
  echo "run-fuzzer.sh: the fuzzer failed (exit $status); inputs in $artifacts" >&2
  exit "$status"
fi
