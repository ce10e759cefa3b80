#!/usr/bin/env bash
# bench/povray.sh — time POV-Ray 3.7 on one scene, as bench/run.sh does.
#
#   bench/povray.sh SCENE.pov NAME RUNS [WIDTH HEIGHT THREADS]
#
# Runs `povray +I<scene> +W<w> +H<h> -A +WT<threads> -D +FN +O<tmp>.png`
# RUNS times and prints one line per run:
#   POV scene=NAME run=K wall_s=… parse_s=… bound_s=… trace_s=… rays=… shadow_tests=…
# wall_s is the whole process (start-up, parse, bounding, render, PNG write)
# measured around the command; parse/bound/trace are POV-Ray's own figures
# from its statistics output ("Parse Time", "Bounding Time", "Trace Time");
# rays is its "Rays:" count (camera + reflected + refracted) and shadow_tests
# its "Shadow Ray Tests:".  Exit status 1 if povray is missing or fails.
set -u
scene=${1:?scene}
name=${2:?name}
runs=${3:?runs}
width=${4:-1920}
height=${5:-1080}
threads=${6:-2}
if ! command -v povray >/dev/null 2>&1; then
  echo "POV scene=$name unavailable=povray-not-installed"
  exit 1
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
dir=$(cd "$(dirname "$scene")" && pwd)
for ((k = 1; k <= runs; k++)); do
  t0=$(date +%s.%N)
  # run from the scene's directory so that #include finds its neighbours
  if ! (cd "$dir" && povray +I"$scene" +W"$width" +H"$height" -A +WT"$threads" -D +FN \
        +O"$tmp/out.png" >"$tmp/log" 2>&1); then
    echo "POV scene=$name run=$k failed=1"
    tail -5 "$tmp/log" >&2
    exit 1
  fi
  t1=$(date +%s.%N)
  awk -v name="$name" -v k="$k" -v t0="$t0" -v t1="$t1" '
    function secs(line,   s) { s = line; sub(/.*\(/, "", s); sub(/ seconds\).*/, "", s); return s + 0 }
    /Parse Time:/    { parse = secs($0) }
    /Bounding Time:/ { bound = secs($0) }
    /Trace Time:/    { trace = secs($0) }
    /^Rays:/         { rays = $2 }
    /^Shadow Ray Tests:/ { shadow = $4 }
    END { printf "POV scene=%s run=%d wall_s=%.4f parse_s=%.4f bound_s=%.4f trace_s=%.4f rays=%d shadow_tests=%d\n",
                 name, k, t1 - t0, parse, bound, trace, rays, shadow }' "$tmp/log"
done
