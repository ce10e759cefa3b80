#!/bin/sh
# bench/accuracy.sh — speed against error of every hit method (the textbook
# formula, the variants tried, rt's robust routine) on the exact reference data
# tests/data/oracle/*.txt.  THE one command: from anywhere,
#
#     bench/accuracy.sh            (about a minute)
#
# builds rt (Release, static, in build/accuracy) if needed, compiles
# bench/accuracy/*.c against it, prints the full table, and writes
# docs/accuracy.md (the tables, the machine and the command) and
# docs/accuracy.png (the speed-against-error plot).  Environment: CC (default
# cc), ACC_CFLAGS (default -O3, the flags of the CMake Release library the
# robust routines come from, so every method is compiled alike), ACC_ARGS
# (extra options, e.g. --quick).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bdir=build/accuracy
cc=${CC:-cc}
cflags=${ACC_CFLAGS:--O3}

cmake -S . -B "$bdir" -DCMAKE_BUILD_TYPE=Release -DRT_BUILD_TESTS=OFF \
    -DRT_BUILD_EXAMPLES=OFF -DRT_BUILD_BENCH=OFF -DRT_BUILD_SDL=OFF >/dev/null
cmake --build "$bdir" -j2 >/dev/null

$cc -std=c99 $cflags -Wall -Wextra -Wpedantic -DRT_STATIC_DEFINE \
    -Iinclude -I"$bdir/include" -Isrc -Itests \
    bench/accuracy/accuracy.c bench/accuracy/methods.c bench/accuracy/plot.c \
    "$bdir/librtrace_image.a" "$bdir/librtrace.a" -lpng -lm -lpthread \
    -o "$bdir/accuracy"

machine=$(lscpu 2>/dev/null | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)
ncpu=$(nproc 2>/dev/null || echo "?")
compiler="$($cc --version | head -n 1), $cflags; librtrace.a: CMake Release"

"$bdir/accuracy" --data tests/data/oracle --md docs/accuracy.md --png docs/accuracy.png \
    --machine "${machine:-unknown} ($ncpu CPUs)" --compiler "$compiler" \
    --command "bench/accuracy.sh" ${ACC_ARGS:-}
