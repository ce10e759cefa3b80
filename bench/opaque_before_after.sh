#!/usr/bin/env bash
# "Pay only for what the scene uses": an opaque, non-reflective scene must
# spawn no secondary rays and render at least as fast as before reflection,
# refraction and CSG existed.  Builds the foundation commit (before them) and
# the current tree, renders examples/seed_scene at 1920x1080 five times each,
# prints the medians and checks both images are identical.  (That an opaque
# scene traces 0 reflected and 0 refracted rays is asserted by
# tests/test_render.c through rt_render_options.stats.)
#   bench/opaque_before_after.sh [BEFORE_COMMIT]   (default: the foundation commit)
set -euo pipefail
cd "$(dirname "$0")/.."
before=${1:-$(git log --format=%H --grep='^Foundation:' | tail -1)}
work=$(mktemp -d)
trap 'git worktree remove --force "$work/before" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
git worktree add --detach "$work/before" "$before" >/dev/null 2>&1
cmake -S "$work/before" -B "$work/before/b" -DCMAKE_BUILD_TYPE=Release -DRT_BUILD_TESTS=OFF >/dev/null
cmake --build "$work/before/b" -j"$(nproc)" --target seed_scene >/dev/null
cmake -S . -B build/bench-opaque -DCMAKE_BUILD_TYPE=Release -DRT_BUILD_TESTS=OFF -DRT_BUILD_BENCH=OFF >/dev/null
cmake --build build/bench-opaque -j"$(nproc)" --target seed_scene >/dev/null
median() {   # median wall time of 5 runs of "$@"
    for i in 1 2 3 4 5; do
        s=$(date +%s.%N); "$@" >/dev/null; e=$(date +%s.%N)
        echo "$e - $s" | bc -l
    done | sort -n | sed -n 3p
}
b=$(median "$work/before/b/examples/seed_scene" -W 1920 -H 1080 -o "$work/before.ppm")
a=$(median build/bench-opaque/examples/seed_scene -W 1920 -H 1080 -o "$work/after.ppm")
printf '| build | seed_scene 1920x1080, 1 thread, median of 5 (s) |\n|---|---|\n'
printf '| before (%s) | %.3f |\n| now (%s) | %.3f |\n' "${before:0:7}" "$b" "$(git rev-parse --short HEAD)" "$a"
printf 'ratio before/now: %.2f\n' "$(echo "$b / $a" | bc -l)"
if cmp -s "$work/before.ppm" "$work/after.ppm"; then echo "images: identical"; else echo "images: DIFFERENT"; fi
