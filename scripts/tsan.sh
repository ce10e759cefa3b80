#!/usr/bin/env bash
# ThreadSanitizer build of the concurrency tests (test_threads, test_alloc's
# threaded render, test_render): any data race fails the run.
# Usage: scripts/tsan.sh [build-dir]   (default build/tsan)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build/tsan}
jobs=$(nproc)
run() { echo "== $*" >&2; "$@"; }
run cmake -S . -B "$dir" -DCMAKE_C_COMPILER=clang -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DRT_WERROR=ON -DRT_BUILD_EXAMPLES=OFF -DRT_BUILD_BENCH=OFF -DRT_BUILD_SDL=OFF \
    -DCMAKE_C_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=thread" >/dev/null
run cmake --build "$dir" -j"$jobs" --target test_threads test_alloc test_render
# Some kernels randomise mmap more than clang 14's TSan allows; setarch -R
# turns address randomisation off for the test only.
norand=()
if command -v setarch >/dev/null && setarch "$(uname -m)" -R true 2>/dev/null; then
  norand=(setarch "$(uname -m)" -R)
fi
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ${TSAN_OPTIONS:-}"
for t in test_threads test_alloc test_render; do
  run "${norand[@]}" "$dir/tests/$t"
done
echo "tsan: no data race" >&2
