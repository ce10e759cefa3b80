#!/usr/bin/env bash
# Builds the libFuzzer targets (clang -fsanitize=fuzzer,address,undefined)
# and runs each for a bounded time, the two side by side.  Fails on any
# crash, leak, sanitizer report, failed invariant or timeout.
# Usage: scripts/fuzz.sh [seconds-per-target] [build-dir]
#   (default 60 s, build/fuzz).  New inputs found go to build-dir/corpus/<target>;
#   the committed seeds in tests/fuzz/corpus/<target> are only read.  Copy
#   interesting new inputs there by hand (keep the seed corpora small).
# Fuzz longer: scripts/fuzz.sh 3600, or run a target directly, e.g.
#   build/fuzz/fuzz_shapes -jobs=4 build/fuzz/corpus/shapes tests/fuzz/corpus/shapes
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
secs=${1:-60}
dir=${2:-build/fuzz}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
run() { echo "== $*" >&2; "$@"; }
run cmake -S tests/fuzz -B "$dir" -DCMAKE_C_COMPILER=clang >/dev/null
run cmake --build "$dir" -j"$(nproc)"

targets=(shapes)
[ -x "$dir/fuzz_sdl" ] && targets+=(sdl)
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
pids=()
for t in "${targets[@]}"; do
  mkdir -p "$dir/corpus/$t" "$dir/artifacts/$t"
  cwd=$root
  # the scene loader resolves #include "name" in the directory it runs in
  [ "$t" = sdl ] && cwd=$root/tests/fuzz/corpus/sdl_include
  echo "== fuzz_$t for ${secs}s (log: $dir/fuzz_$t.log)" >&2
  # a fixed seed (RT_FUZZ_SEED, default 1) makes a CI run repeatable; 0 = random
  (cd "$cwd" && exec "$dir/fuzz_$t" -seed="${RT_FUZZ_SEED:-1}" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$dir/artifacts/$t/" \
      "$dir/corpus/$t" "$root/tests/fuzz/corpus/$t") >"$dir/fuzz_$t.log" 2>&1 &
  pids+=($!)
done
status=0
for i in "${!targets[@]}"; do
  t=${targets[$i]}
  if wait "${pids[$i]}"; then
    echo "fuzz_$t: no failure" >&2
  else
    echo "fuzz_$t: FAILED, see $dir/fuzz_$t.log and $dir/artifacts/$t/" >&2
    grep -E -A40 "ERROR|runtime error|check failed|Test unit written" "$dir/fuzz_$t.log" | head -80 >&2 || true
    status=1
  fi
  # the last status line (executions, edge coverage "cov", features "ft",
  # corpus size) and libFuzzer's final statistics
  grep -E '^#[0-9]+' "$dir/fuzz_$t.log" | tail -1 | sed "s/^/fuzz_$t: /"
  grep -E '^stat::' "$dir/fuzz_$t.log" | sed "s/^/fuzz_$t: /"
done
exit $status
