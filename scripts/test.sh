#!/usr/bin/env bash
# Runs every test: gcc and clang builds with -Werror, the cmocka suite under
# ctest normally and under AddressSanitizer + UndefinedBehaviorSanitizer, and
# an example built out of tree against the installed package (CMake and
# pkg-config), ThreadSanitizer over the concurrency tests, valgrind over the
# examples and a bounded libFuzzer run of each fuzz target.  Exits non-zero
# on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh clang libclang-rt-14-dev valgrind povray
jobs=$(nproc)
run() { echo "== $*" >&2; "$@"; }

# 1. gcc, Release, -Werror: the whole suite
run cmake -S . -B build/gcc -DCMAKE_C_COMPILER=gcc -DRT_WERROR=ON -DCMAKE_BUILD_TYPE=Release >/dev/null
run cmake --build build/gcc -j"$jobs"
run ctest --test-dir build/gcc --output-on-failure -j"$jobs"

# 2. clang, ASan + UBSan, -Werror: the whole suite again
run cmake -S . -B build/asan -DCMAKE_C_COMPILER=clang -DRT_WERROR=ON -DRT_SANITIZE=ON \
    -DCMAKE_BUILD_TYPE=Debug -DRT_BUILD_BENCH=OFF >/dev/null
run cmake --build build/asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    run ctest --test-dir build/asan --output-on-failure -j"$jobs"

# 3. install to a temporary prefix; build examples against the installed package
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
run cmake --install build/gcc --prefix "$prefix" >/dev/null
run cmake -S examples -B "$prefix/build-examples" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_C_FLAGS="-Wall -Wextra -Wpedantic -Werror" >/dev/null
run cmake --build "$prefix/build-examples" -j"$jobs"
(cd "$prefix" && LD_LIBRARY_PATH="$prefix/lib" ./build-examples/minimal >/dev/null && test -s minimal.ppm)
PKG_CONFIG_PATH="$prefix/lib/pkgconfig" run sh -c \
    "cc -std=c99 -Wall -Wextra -Wpedantic -Werror examples/minimal.c \$(pkg-config --cflags --libs rtrace_image rtrace) -o '$prefix/minimal-pc'"

# 4. ThreadSanitizer: the concurrency tests (scripts/tsan.sh)
run scripts/tsan.sh build/tsan

# 5. valgrind memcheck over every example at 64x48 (scripts/valgrind.sh)
run scripts/valgrind.sh build/valgrind

# 6. libFuzzer targets, bounded (scripts/fuzz.sh; RT_FUZZ_SECONDS per target,
#    default 60; the targets run side by side)
run scripts/fuzz.sh "${RT_FUZZ_SECONDS:-60}" build/fuzz
echo "all tests passed" >&2
