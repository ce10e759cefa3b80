#!/usr/bin/env bash
# Line and branch coverage of src/ by the test suite (gcc --coverage + gcovr).
# Usage: scripts/coverage.sh [build-dir]   (default build/coverage)
# Prints a per-file table of lines and branches and the totals; writes
# build-dir/coverage.html (per-line detail) too.  See docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh gcovr
dir=${1:-build/coverage}
jobs=$(nproc)
run() { echo "== $*" >&2; "$@"; }
run cmake -S . -B "$dir" -DCMAKE_C_COMPILER=gcc -DCMAKE_BUILD_TYPE=Debug -DRT_BUILD_BENCH=OFF \
    -DCMAKE_C_FLAGS="--coverage -O0 -fprofile-update=atomic" -DCMAKE_EXE_LINKER_FLAGS="--coverage" \
    -DCMAKE_SHARED_LINKER_FLAGS="--coverage" >/dev/null
run cmake --build "$dir" -j"$jobs"
find "$dir" -name '*.gcda' -delete
find "$dir/CMakeFiles" -path '*CompilerId*' -name '*.gcno' -delete
run ctest --test-dir "$dir" -j"$jobs" --output-on-failure >/dev/null
common=(-r . --object-directory "$dir" --filter 'src/' --exclude-unreachable-branches -j "$jobs")
# (-fprofile-update=atomic: the threaded tests would otherwise race on the
# counters and leave negative branch counts that gcovr refuses)
gcovr "${common[@]}" --html-details -o "$dir/coverage.html" >/dev/null
echo "---- lines ----"
gcovr "${common[@]}" --txt
echo "---- branches ----"
gcovr "${common[@]}" --branches --txt --print-summary
