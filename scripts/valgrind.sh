#!/usr/bin/env bash
# Runs every example program (and rt-render on a scene file, when built)
# under valgrind memcheck at a small image size: any memory error or leak
# of any kind fails.
# Usage: scripts/valgrind.sh [build-dir]   (default build/valgrind)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh valgrind
dir=${1:-build/valgrind}
jobs=$(nproc)
run() { echo "== $*" >&2; "$@"; }
run cmake -S . -B "$dir" -DCMAKE_C_COMPILER=gcc -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DRT_BUILD_TESTS=OFF -DRT_BUILD_BENCH=OFF >/dev/null
run cmake --build "$dir" -j"$jobs"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
vg=(valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=all
    --show-leak-kinds=all --track-origins=yes -q)
bin=$(cd "$dir" && pwd)
dir=$bin
n=0
for src in examples/*.c; do
  name=$(basename "$src" .c)
  if [ "$name" = minimal ]; then   # no options: writes minimal.ppm where it runs
    (cd "$out" && run "${vg[@]}" "$dir/examples/minimal" >/dev/null)
  else
    run "${vg[@]}" "$dir/examples/$name" -W 64 -H 48 -o "$out/$name.ppm" >/dev/null
  fi
  test -s "$out/$name.ppm"
  n=$((n + 1))
done
if [ -x "$dir/rt-render" ]; then
  # the fuzz seed without its first (allocator control) byte: every shape,
  # CSG, textures, macros
  tail -c +2 tests/fuzz/corpus/sdl/01_scene.pov >"$out/scene.pov"
  run "${vg[@]}" "$dir/rt-render" "$out/scene.pov" -W 64 -H 48 --threads 2 \
      -o "$out/rt-render.ppm" >/dev/null 2>&1 || { echo "rt-render under valgrind failed" >&2; exit 1; }
  test -s "$out/rt-render.ppm"
  n=$((n + 1))
fi
echo "valgrind: $n programs, 0 errors, 0 leaks" >&2
