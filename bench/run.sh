#!/usr/bin/env bash
# bench/run.sh — the side-by-side benchmark of rt against POV-Ray 3.7 and
# Embree 3 (docs/performance.md shows a run and explains every figure).
#
#   bench/run.sh [--quick] [--runs R] [--budget S] [--no-build] [--update-docs]
#
#   --quick        smoke test: 480x270, spheres N = 100, 10^3, 10^4, 3 runs
#   --runs R       runs per measurement (default 5; the median is reported)
#   --budget S     an rt frame estimated above S seconds is skipped (default 30)
#   --no-build     use what is already built in build/bench
#   --update-docs  copy the scaling plot into docs/perf_scaling.svg
#   --wait-idle S  first wait up to S seconds for the 1-minute load average to
#                  fall below 0.5 (other jobs on the machine skew every ratio;
#                  the load seen at each step is recorded and printed)
#
# It configures and builds build/bench (Release, no tests/examples), writes
# spheres_N.pov with ../shared/scenes/gen_spheres.py into a temp dir, checks
# that bench_spheres builds the same picture as POV-Ray (spheres_100, 320x180),
# runs every measurement R times with the peers in the same invocation, and
# prints one table of medians and ratios.  Everything it measured is kept in
# build/bench/results/ (raw.txt: one line per measurement; table.md; the
# scaling plot scaling.svg).  Peers that are not installed (povray,
# libembree-dev) or rt-render not built yet give "n/a" rows, not a failure.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
scenes=${RT_SCENES_DIR:-$(cd "$root/.." && pwd)/shared/scenes}
build=$root/build/bench
quick=0 runs=5 budget=30 do_build=1 update_docs=0 wait_idle=0
while [ $# -gt 0 ]; do
  case $1 in
    --quick) quick=1; runs=3 ;;
    --runs) runs=$2; shift ;;
    --budget) budget=$2; shift ;;
    --no-build) do_build=0 ;;
    --update-docs) update_docs=1 ;;
    --wait-idle) wait_idle=$2; shift ;;
    -h|--help) sed -n '2,24p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
if [ "$quick" = 1 ]; then
  W=480 H=270 NS="100 1000 10000" SHADOW_N=1000 SCALE_NS="1 10 100 1000 10000" SW=240 SH=135
else
  # the scaling table at the issue's 1920x1080 too (it was 960x540 to save a
  # minute: a frame's memory traffic at 10^6 is then spread over 4x fewer rays,
  # which made the per-ray growth 5.98 against 4.37 at 1920x1080 in one run)
  W=1920 H=1080 NS="100 10000 1000000" SHADOW_N=10000 SCALE_NS="1 10 100 1000 10000 100000 1000000" SW=1920 SH=1080
fi
TO=${RT_BENCH_TIMEOUT:-900}   # hard cap per program invocation, seconds

# ---- build -------------------------------------------------------------------
if [ "$do_build" = 1 ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DRT_BUILD_TESTS=OFF \
        -DRT_BUILD_EXAMPLES=OFF -DRT_BUILD_BENCH=ON >"$build.configure.log" 2>&1 ||
    { cat "$build.configure.log"; exit 1; }
  targets="bench_spheres"
  help=$(cmake --build "$build" --target help 2>/dev/null || true)
  grep -qw bench_embree_spheres <<<"$help" && targets="$targets bench_embree_spheres"
  grep -qw rt-render <<<"$help" && targets="$targets rt-render"
  cmake --build "$build" -j"$(nproc)" --target $targets >"$build.build.log" 2>&1 ||
    { tail -30 "$build.build.log"; exit 1; }
fi
B_RT=$build/bench/bench_spheres
B_EMB=$build/bench/bench_embree_spheres
RTR=$build/rt-render
[ -x "$B_RT" ] || { echo "run.sh: $B_RT not built" >&2; exit 1; }

res=$build/results
mkdir -p "$res"
raw=$res/raw.txt
: >"$raw"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
load1() { cut -d' ' -f1 /proc/loadavg 2>/dev/null || echo 0; }
log() { echo "[$(date +%H:%M:%S)] $*" >&2; echo "LOAD at=$(date +%H:%M:%S) load1=$(load1)" >>"$raw"; }
record() { tee -a "$raw" >&2; }

{
  echo "META date=$(date -u +%Y-%m-%dT%H:%M:%SZ) quick=$quick runs=$runs width=$W height=$H budget_s=$budget"
  echo "META git=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo none)$(git -C "$root" diff --quiet 2>/dev/null || echo +dirty)"
  echo "META cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -1 | tr ' ' '_') cpus=$(nproc)"
  echo "META povray=$(povray --version 2>&1 | sed -n 's/^POV-Ray \([^ ]*\).*/\1/p' | head -1 || true)"
} >>"$raw"

if [ "$wait_idle" -gt 0 ]; then
  for ((w = 0; w < wait_idle; w += 5)); do
    awk -v l="$(load1)" 'BEGIN { exit !(l < 0.5) }' && break
    [ $w = 0 ] && echo "run.sh: waiting for load average $(load1) < 0.5 (up to ${wait_idle}s)" >&2
    sleep 5
  done
fi

# ---- scenes --------------------------------------------------------------------
log "generating spheres_N.pov in $tmp"
for n in $NS; do python3 "$scenes/gen_spheres.py" "$n" "$tmp/spheres_$n.pov"; done
[ -f "$tmp/spheres_100.pov" ] || python3 "$scenes/gen_spheres.py" 100 "$tmp/spheres_100.pov"

have_pov=0; command -v povray >/dev/null 2>&1 && have_pov=1
have_emb=0; [ -x "$B_EMB" ] && have_emb=1
have_rtr=0
if [ -x "$RTR" ] && (cd "$tmp" && timeout 60 "$RTR" -W 16 -H 9 --threads 1 -o "$tmp/probe.ppm" \
      "$scenes/seed.pov" >"$tmp/rtr.log" 2>&1) && [ -s "$tmp/probe.ppm" ]; then
  have_rtr=1
fi
echo "META have_povray=$have_pov have_embree=$have_emb have_rt_render=$have_rtr" >>"$raw"

# ---- sanity: the C builder renders the picture POV-Ray renders -------------------
if [ "$have_pov" = 1 ]; then
  log "sanity: spheres_100 at 320x180, POV-Ray vs bench_spheres"
  (cd "$tmp" && povray +I"$tmp/spheres_100.pov" +W320 +H180 -A +WT2 -D +FP File_Gamma=1.0 \
     +O"$tmp/pov_100.ppm" >/dev/null 2>&1)
  "$B_RT" -n 100 -W 320 -H 180 --threads 2 --ppm "$tmp/rt_100.ppm"
  python3 - "$tmp/pov_100.ppm" "$tmp/rt_100.ppm" <<'EOF' | record
import sys
def ppm(path):
    b = open(path, 'rb').read(); fields = []; i = 0
    while len(fields) < 4:
        while b[i:i+1].isspace(): i += 1
        if b[i:i+1] == b'#':
            while b[i:i+1] != b'\n': i += 1
            continue
        j = i
        while not b[j:j+1].isspace(): j += 1
        fields.append(b[i:j]); i = j
    w, h = int(fields[1]), int(fields[2])
    return w, h, b[i+1:i+1+3*w*h]
wa, ha, a = ppm(sys.argv[1]); wb, hb, b = ppm(sys.argv[2])
assert (wa, ha) == (wb, hb), "sizes differ"
n = wa * ha; exact = close = 0; worst = 0
for k in range(n):
    d = max(abs(a[3*k+c] - b[3*k+c]) for c in range(3))
    exact += d == 0; close += d <= 2; worst = max(worst, d)
ok = close >= 0.99 * n
print(f"SANITY scene=spheres_100 size={wa}x{ha} exact_frac={exact/n:.5f} within2_frac={close/n:.5f} "
      f"max_diff={worst} ok={int(ok)}")
EOF
fi

# ---- POV-Ray -------------------------------------------------------------------------
if [ "$have_pov" = 1 ]; then
  for s in seed csg; do
    log "POV-Ray $s.pov x$runs"
    "$root/bench/povray.sh" "$scenes/$s.pov" "$s" "$runs" "$W" "$H" 2 | record
  done
  for n in $NS; do
    log "POV-Ray spheres_$n x$runs"
    "$root/bench/povray.sh" "$tmp/spheres_$n.pov" "spheres_$n" "$runs" "$W" "$H" 2 | record
  done
fi

# ---- rt-render: whole process, and at 1x1 (parse + build only) -------------------------
time_cmd() {  # time_cmd TAG NAME RUNS cmd... : one "TAG scene=NAME run=K wall_s=…" line per run
  local tag=$1 name=$2 n=$3 k t0 t1; shift 3
  for ((k = 1; k <= n; k++)); do
    t0=$(date +%s.%N)
    if ! (cd "$tmp" && timeout "$TO" "$@" >"$tmp/cmd.log" 2>&1); then
      echo "$tag scene=$name run=$k failed=1"; tail -3 "$tmp/cmd.log" >&2; return 0
    fi
    t1=$(date +%s.%N)
    awk -v tag="$tag" -v name="$name" -v k="$k" -v t0="$t0" -v t1="$t1" \
      'BEGIN { printf "%s scene=%s run=%d wall_s=%.4f\n", tag, name, k, t1 - t0 }'
  done
}
rtr_scenes="seed:$scenes/seed.pov csg:$scenes/csg.pov spheres_$SHADOW_N:$tmp/spheres_$SHADOW_N.pov"
if [ "$have_rtr" = 1 ]; then
  for e in $rtr_scenes; do
    name=${e%%:*} file=${e#*:}
    log "rt-render $name x$runs"
    for ((k = 1; k <= runs; k++)); do
      t0=$(date +%s.%N)
      if ! (cd "$tmp" && timeout "$TO" "$RTR" -W "$W" -H "$H" --threads 2 --stats -o "$tmp/rt.png" \
              "$file" >"$tmp/rtr.log" 2>&1); then
        echo "RTR scene=$name run=$k failed=1" | record; tail -3 "$tmp/rtr.log" >&2; break
      fi
      t1=$(date +%s.%N)
      # rt-render --stats: "time       parse P s, build B s, render R s (T threads)"
      awk -v name="$name" -v k="$k" -v t0="$t0" -v t1="$t1" '
        /^time / { for (i = 1; i <= NF; i++) { if ($i == "parse") p = $(i+1); if ($i == "build") b = $(i+1);
                                               if ($i == "render") r = $(i+1) } }
        END { printf "RTR scene=%s run=%d wall_s=%.4f", name, k, t1 - t0
              if (r != "") printf " parse_s=%s build_s=%s render_s=%s", p, b, r
              printf "\n" }' "$tmp/rtr.log" | record
    done
    time_cmd RTR1 "$name" "$runs" "$RTR" -W 1 -H 1 --threads 2 -o "$tmp/rt1.png" "$file" | record
  done
fi

# ---- rt through the C API ----------------------------------------------------------------
for n in $NS; do
  tests=build,primary,closest,shadow,depth1
  log "bench_spheres -n $n ($tests) x$runs"
  timeout "$TO" "$B_RT" -n "$n" -W "$W" -H "$H" --runs "$runs" --threads 1,2 --tests "$tests" \
    --budget "$budget" | record || echo "RT n=$n failed=1" | record
  # whole process through the C API: create + commit + one 2-thread POV-equivalent frame
  if grep -q "^RT n=$n test=shadow threads=2 median_s" "$raw"; then
    time_cmd RTW "spheres_$n" "$runs" "$B_RT" -n "$n" -W "$W" -H "$H" --runs 1 --threads 2 \
      --tests frame | record
  fi
done

# ---- Embree ---------------------------------------------------------------------------------
if [ "$have_emb" = 1 ]; then
  for n in $NS; do
    tests=build,primary; [ "$n" = "$SHADOW_N" ] && tests=build,primary,shadow
    log "bench_embree_spheres -n $n ($tests) x$runs"
    timeout "$TO" "$B_EMB" -n "$n" -W "$W" -H "$H" --runs "$runs" --threads 1,2 \
      --variants point,user --packets 1,8,16 --tests "$tests" | record ||
      echo "EMB n=$n failed=1" | record
  done
fi

# ---- scaling: per-ray cost vs N, one thread, smaller image -----------------------------------
for n in $SCALE_NS; do
  log "scaling N=$n (${SW}x${SH})"
  timeout "$TO" "$B_RT" -n "$n" -W "$SW" -H "$SH" --runs "$runs" --threads 1 --tests primary \
    --budget "$budget" | sed 's/^RT /RTS /' | record || true
  if [ "$have_emb" = 1 ]; then
    timeout "$TO" "$B_EMB" -n "$n" -W "$SW" -H "$SH" --runs "$runs" --threads 1 \
      --variants point,user --packets 1,16 --tests primary | sed 's/^EMB /EMBS /' | record || true
  fi
done

# ---- the table ----------------------------------------------------------------------------------
python3 - "$raw" "$res" <<'EOF' | tee "$res/table.md"
import sys, statistics as st, math, os
raw, res = sys.argv[1], sys.argv[2]
L = []
for line in open(raw):
    f = line.split()
    if not f: continue
    d = {'tag': f[0]}
    for kv in f[1:]:
        if '=' in kv:
            k, v = kv.split('=', 1); d[k] = v
    L.append(d)
meta = {}
for d in L:
    if d['tag'] == 'META': meta.update({k: v for k, v in d.items() if k != 'tag'})
W, H, runs = int(meta['width']), int(meta['height']), meta['runs']
px = W * H
def num(d, k):
    try: return float(d[k])
    except (KeyError, ValueError): return None
def med(tag, key, **sel):
    v = [num(d, key) for d in L if d['tag'] == tag and all(d.get(a) == str(b) for a, b in sel.items())]
    v = [x for x in v if x is not None]
    return st.median(v) if v else None
def one(tag, **sel):
    for d in L:
        if d['tag'] == tag and all(d.get(a) == str(b) for a, b in sel.items()): return d
    return None
def fmt(x, p=3):
    return 'n/a' if x is None else f'{x:.{p}f}'
def ratio(peer, rt):
    return None if peer is None or rt is None or rt == 0 else peer / rt
def rx(x):
    return 'n/a' if x is None else f'{x:.2f}×'
def rt_time(n, test, threads):
    d = one('RT', n=n, test=test, threads=threads)
    if d is None: return None, 'n/a'
    if 'skipped' in d: return None, f"skipped (est. {d['est_frame_s']} s/frame > budget)"
    return float(d['median_s']), ''
def emb_best(tag, n, test, threads, variants=('point', 'user')):
    best = None
    for d in L:
        if d['tag'] == tag and d.get('n') == str(n) and d.get('test') == test and \
           d.get('threads') == str(threads) and d.get('variant') in variants and 'median_s' in d:
            t = float(d['median_s'])
            if best is None or t < best[0]: best = (t, f"{d['variant']}/{d['packet']}")
    return best
NS = sorted({int(d['n']) for d in L if d['tag'] == 'RT' and 'n' in d})
out = []
P = out.append
P(f"rt benchmark — {meta.get('date')} — git {meta.get('git')} — {meta.get('cpu','').replace('_',' ')} ({meta.get('cpus')} CPUs)")
P(f"{W}×{H}, one ray per pixel, median of {runs} runs; × = peer time / rt time (> 1: rt faster)")
loads = [float(d['load1']) for d in L if d['tag'] == 'LOAD' and 'load1' in d]
if loads:
    P(f"1-minute load average at the steps of the run: {min(loads):.2f} … {max(loads):.2f} "
      f"(the run itself adds up to ~2; more means other jobs shared the {meta.get('cpus')} CPUs)")
P('')
sanity = one('SANITY')
if sanity:
    P(f"sanity: spheres_100 {sanity['size']}: bench_spheres vs POV-Ray pixels exact {float(sanity['exact_frac'])*100:.3f}%, "
      f"within 2/255 {float(sanity['within2_frac'])*100:.3f}%, max diff {sanity['max_diff']} — {'OK' if sanity['ok']=='1' else 'MISMATCH'}")
    P('')
# 1. scene files vs POV-Ray
P('## 1. Scenes vs POV-Ray 3.7 (+WT2 -A), 2 threads')
P('')
P('| scene | POV whole s | rt whole s | whole × | POV render s | POV camera Mrays/s | POV all Mrays/s | rt render s | rt camera Mrays/s | render × |')
P('|---|---|---|---|---|---|---|---|---|---|')
have_rtr = meta.get('have_rt_render') == '1'
shadow_n = None
for d in L:
    if d['tag'] == 'EMB' and d.get('test') == 'shadow': shadow_n = int(d['n'])
scenes = ['seed', 'csg'] + [f'spheres_{n}' for n in NS]
bars = []
for sc in scenes:
    pw, pt = med('POV', 'wall_s', scene=sc), med('POV', 'trace_s', scene=sc)
    prays = med('POV', 'rays', scene=sc); psh = med('POV', 'shadow_tests', scene=sc)
    pall = (prays + psh) / pt * 1e-6 if pt and prays is not None and psh is not None else None
    rw = rr = None; note = ''
    if sc.startswith('spheres_'):
        n = int(sc.split('_')[1])
        if have_rtr and med('RTR', 'wall_s', scene=sc) is not None:
            rw = med('RTR', 'wall_s', scene=sc); note = ''
        else:
            rw = med('RTW', 'wall_s', scene=sc); note = ' (C API)' if rw is not None else ''
        rr, why = rt_time(n, 'shadow', 2)
        rr_s = fmt(rr) if rr is not None else why
    else:
        if have_rtr:
            rw = med('RTR', 'wall_s', scene=sc); r1 = med('RTR1', 'wall_s', scene=sc)
            rr = med('RTR', 'render_s', scene=sc)
            if rr is not None:
                rr_s = fmt(rr)
            else:
                rr = rw - r1 if rw is not None and r1 is not None else None
                rr_s = fmt(rr) + ' (whole − 1×1)' if rr is not None else 'n/a'
        else:
            rr_s = 'rt-render not available yet'
    rw_s = (fmt(rw) + note) if rw is not None else ('rt-render not available yet' if not sc.startswith('spheres_') else 'n/a')
    P(f"| {sc} | {fmt(pw)} | {rw_s} | {rx(ratio(pw, rw))} | {fmt(pt)} | {fmt(px/pt*1e-6 if pt else None, 2)} | {fmt(pall, 2)} | "
      f"{rr_s} | {fmt(px/rr*1e-6 if rr else None, 2)} | {rx(ratio(pt, rr))} |")
    if sc in ('seed', 'csg') or (shadow_n and sc == f'spheres_{shadow_n}'):
        need = 10 if sc.startswith('spheres_') else 5
        bars.append((f'render-only vs POV-Ray, {sc}', ratio(pt, rr), need))
        bars.append((f'whole process vs POV-Ray, {sc}{note}', ratio(pw, rw), 5))
P('')
P('POV render s = POV-Ray\'s own "Trace Time"; camera Mrays/s = pixels / render time; POV all = (Rays + Shadow Ray Tests) / Trace Time.')
P('rt on spheres_N renders the POV-equivalent scene built through the C API (bench_spheres "shadow": primary + shadow rays, full shading).')
P('')
# 2. primary rays vs Embree
P('## 2. Primary rays vs Embree 3 (closest hit only)')
P('')
P('| N | threads | rt render (emissive) Mrays/s | rt closest-hit loop Mrays/s | Embree point best | Embree user best | rt/Embree best |')
P('|---|---|---|---|---|---|---|')
for n in NS:
    for t in (1, 2):
        rp, why = rt_time(n, 'primary', t); rc, why2 = rt_time(n, 'closest', t)
        ep = emb_best('EMB', n, 'primary', t, ('point',)); eu = emb_best('EMB', n, 'primary', t, ('user',))
        eb = emb_best('EMB', n, 'primary', t)
        r = ratio(eb[0] if eb else None, rp)
        P(f"| {n} | {t} | {fmt(px/rp*1e-6, 2) if rp else why} | {fmt(px/rc*1e-6, 2) if rc else why2} | "
          f"{fmt(px/ep[0]*1e-6, 2) + ' (' + ep[1] + ')' if ep else 'n/a'} | {fmt(px/eu[0]*1e-6, 2) + ' (' + eu[1] + ')' if eu else 'n/a'} | {rx(r)} |")
        bars.append((f'primary rays vs better Embree, N={n}, {t} thread(s)', r, 1.0))
P('')
P('Embree best = fastest of rtcIntersect1 / rtcIntersect8 / rtcIntersect16 (variant/packet size shown).')
P('')
if shadow_n:
    P(f'### Primary + shadow rays, N = {shadow_n}')
    P('')
    P('| threads | rt render Mrays/s (camera) | Embree best (primary+occluded) | rt/Embree |')
    P('|---|---|---|---|')
    for t in (1, 2):
        rs, why = rt_time(shadow_n, 'shadow', t); eb = emb_best('EMB', shadow_n, 'shadow', t)
        P(f"| {t} | {fmt(px/rs*1e-6, 2) if rs else why} | {fmt(px/eb[0]*1e-6, 2) + ' (' + eb[1] + ')' if eb else 'n/a'} | {rx(ratio(eb[0] if eb else None, rs))} |")
    P('')
    P('rt shades (Phong, ambient, specular) as well; Embree only traces the same rays.')
    P('')
# build & memory
P('## 3. Build time and memory')
P('')
P('| N | rt create+add s | rt commit s | Embree commit s point/user (1 thr) | point/user (2 thr) | commit × (best Embree / rt) | rt B/object (rt allocator) | rt heap B/object (of which commit) | rt RSS B/object | Embree B/object point/user |')
P('|---|---|---|---|---|---|---|---|---|---|')
for n in NS:
    b = one('RT', n=n, test='build')
    e = {(v, t): one('EMB', n=n, test='build', variant=v, threads=t) for v in ('point', 'user') for t in (1, 2)}
    ec = lambda v, t: num(e[(v, t)], 'commit_median_s') if e[(v, t)] else None
    best = min([x for x in (ec('point', 1), ec('user', 1), ec('point', 2), ec('user', 2)) if x is not None], default=None)
    rc = num(b, 'commit_median_s') if b else None
    eb = lambda v: fmt(num(e[(v, 1)], 'bytes_per_object'), 1) if e[(v, 1)] else 'n/a'
    ra = num(b, 'rt_alloc_bytes_per_object') if b else None
    if ra is not None and ra < 0: ra = None
    P(f"| {n} | {fmt(num(b, 'add_median_s') if b else None, 4)} | {fmt(rc, 4)} | {fmt(ec('point',1),4)} / {fmt(ec('user',1),4)} | "
      f"{fmt(ec('point',2),4)} / {fmt(ec('user',2),4)} | {rx(ratio(best, rc))} | "
      f"{fmt(ra, 1)} | {fmt(num(b,'heap_bytes_per_object') if b else None,1)} ({fmt(num(b,'heap_commit_bytes_per_object') if b else None,1)}) | "
      f"{fmt(num(b,'rss_bytes_per_object') if b else None,1)} | {eb('point')} / {eb('user')} |")
    if n == max(NS):
        bars.append((f'BVH build ≤ Embree at N={n} (Embree best commit / rt commit)', ratio(best, rc), 1.0))
        hb = ra if ra is not None else (num(b, 'heap_bytes_per_object') if b else None)
        bars.append((f'bytes per sphere incl. BVH at N={n} (≤ 100; value, not ratio)', hb, -100))
P('')
P('rt allocator = exact bytes rt holds after commit (a counting rt_set_allocator wrapper, block headers included) per object; rt heap = glibc mallinfo2() in-use bytes (uordblks + hblkhd) after commit minus before the first object, per object (N spheres + the floor); '
  '"of which commit" = the part allocated by rt_scene_commit. RSS = getrusage max-RSS delta of the first build. Embree = its memory-monitor callback, net bytes after rtcCommitScene (vertex buffer + BVH) / N.')
P('')
# other bars
P('## 4. Overheads and threads')
P('')
P('| N | emissive render / bare closest-hit loop (1 thr) | (2 thr) | opaque render depth 5 / depth 1 | secondary rays counted | speed-up 1→2 thr primary | shadow |')
P('|---|---|---|---|---|---|---|')
for n in NS:
    p1, _ = rt_time(n, 'primary', 1); p2, _ = rt_time(n, 'primary', 2)
    c1, _ = rt_time(n, 'closest', 1); c2, _ = rt_time(n, 'closest', 2)
    s1, _ = rt_time(n, 'shadow', 1); s2, _ = rt_time(n, 'shadow', 2); d1, _ = rt_time(n, 'depth1', 1)
    sd = one('RT', n=n, test='shadow', threads=1)
    sec = 'n/a'
    if sd and 'stats_reflected' in sd: sec = str(int(sd['stats_reflected']) + int(sd['stats_refracted']))
    elif sd and sd.get('stats') == 'n/a': sec = 'no stats'
    P(f"| {n} | {fmt(ratio(p1, c1))} | {fmt(ratio(p2, c2))} | {fmt(ratio(s1, d1))} | {sec} | {rx(ratio(p1, p2))} | {rx(ratio(s1, s2))} |")
    if n == NS[min(1, len(NS)-1)]:
        bars.append((f'emissive-only render ≤ 1.10 × bare closest-hit loop, N={n} (value)', ratio(p1, c1), -1.10))
        bars.append((f'1→2 threads speed-up, primary, N={n}', ratio(p1, p2), 1.8))
        bars.append((f'1→2 threads speed-up, shadow, N={n}', ratio(s1, s2), 1.8))
        bars.append((f'opaque scene: depth-5 / depth-1 render time, N={n} (value, "as fast as before")', ratio(s1, d1), -1.05))
P('')
P('emissive/closest: rt_render of the emissive-only scene over the time of a bare rt_scene_closest_hit loop over the same rays (the bar: ≤ 1.10). '
  'depth 5 / depth 1: the POV-equivalent opaque scene at the default trace depth over the same scene with rt_scene_set_trace_limits(1) (no secondary ray possible): the "before/after" of the secondary-ray code.')
P('')
# scaling
sw = one('RTS'); 
P('## 5. Scaling: per-ray cost vs N (primary rays, 1 thread)')
P('')
P('| N | rt ns/ray | Embree point best ns/ray | Embree user best ns/ray |')
P('|---|---|---|---|')
SN = sorted({int(d['n']) for d in L if d['tag'] in ('RTS', 'EMBS') and 'n' in d})
pts = {'rt': [], 'Embree point': [], 'Embree user': []}
for n in SN:
    d = one('RTS', n=n, test='primary', threads=1)
    r = num(d, 'ns_ray') if d and 'ns_ray' in d else None
    ep = emb_best('EMBS', n, 'primary', 1, ('point',)); eu = emb_best('EMBS', n, 'primary', 1, ('user',))
    npx = None
    for x in L:
        if x['tag'] == 'EMBS' and x.get('n') == str(n) and 'rays' in x: npx = float(x['rays'])
    if d and 'rays' in d: npx = float(d['rays'])
    epn = ep[0] / npx * 1e9 if ep and npx else None; eun = eu[0] / npx * 1e9 if eu and npx else None
    if r: pts['rt'].append((n, r))
    if epn: pts['Embree point'].append((n, epn))
    if eun: pts['Embree user'].append((n, eun))
    rs = fmt(r, 1) if r else ('skipped' if d and 'skipped' in d else 'n/a')
    P(f"| {n} | {rs} | {fmt(epn, 1)} | {fmt(eun, 1)} |")
rtp = dict(pts['rt'])
if 100 in rtp and max(SN, default=0) in rtp and max(SN) > 100:
    bars.append((f'per-ray cost growth N=100 → {max(SN)} (≤ 4; value)', rtp[max(SN)] / rtp[100], -4.0))
else:
    bars.append(('per-ray cost growth N=100 → max N (≤ 4; value)', None, -4.0))
P('')
# bars
P('## Bars')
P('')
P('| bar | measured | target | met |')
P('|---|---|---|---|')
for name, v, need in bars:
    if need < 0:
        tgt = f'≤ {-need:g}'; ok = None if v is None else v <= -need
        val = 'n/a' if v is None else f'{v:.2f}'
    else:
        tgt = f'≥ {need:g}×'; ok = None if v is None else v >= need
        val = rx(v)
    P(f"| {name} | {val} | {tgt} | {'n/a' if ok is None else ('yes' if ok else 'NO')} |")
print('\n'.join(out))
# scaling plot (log-log SVG)
series = [(k, v) for k, v in pts.items() if v]
if series:
    xs = [n for _, v in series for n, _ in v]; ys = [y for _, v in series for _, y in v]
    x0, x1 = math.log10(max(min(xs), 1)), math.log10(max(xs)) or 1
    y0, y1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    if y1 == y0: y1 += 1
    Wp, Hp, m = 640, 400, 60
    X = lambda n: m + (math.log10(max(n, 1)) - x0) / ((x1 - x0) or 1) * (Wp - 2 * m)
    Y = lambda y: Hp - m - (math.log10(y) - y0) / (y1 - y0) * (Hp - 2 * m)
    col = {'rt': '#d62728', 'Embree point': '#1f77b4', 'Embree user': '#2ca02c'}
    g = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{Wp}" height="{Hp}" font-family="sans-serif" font-size="12">',
         f'<rect width="{Wp}" height="{Hp}" fill="white"/>',
         f'<text x="{Wp/2}" y="20" text-anchor="middle" font-size="14">per-ray cost vs N (primary rays, 1 thread, {one("RTS")["rays"] if one("RTS") and "rays" in one("RTS") else ""} rays)</text>',
         f'<line x1="{m}" y1="{Hp-m}" x2="{Wp-m}" y2="{Hp-m}" stroke="black"/><line x1="{m}" y1="{m}" x2="{m}" y2="{Hp-m}" stroke="black"/>']
    for e in range(int(x0), int(math.ceil(x1)) + 1):
        g.append(f'<text x="{X(10**e)}" y="{Hp-m+16}" text-anchor="middle">1e{e}</text>')
    for e in range(y0, y1 + 1):
        g.append(f'<text x="{m-6}" y="{Y(10**e)+4}" text-anchor="end">{10**e:g}</text>'
                 f'<line x1="{m}" y1="{Y(10**e)}" x2="{Wp-m}" y2="{Y(10**e)}" stroke="#ddd"/>')
    g.append(f'<text x="{Wp/2}" y="{Hp-20}" text-anchor="middle">N spheres</text>')
    g.append(f'<text x="16" y="{Hp/2}" transform="rotate(-90 16 {Hp/2})" text-anchor="middle">ns per ray</text>')
    for i, (k, v) in enumerate(series):
        g.append('<polyline fill="none" stroke-width="2" stroke="%s" points="%s"/>' % (col[k], ' '.join(f'{X(n):.1f},{Y(y):.1f}' for n, y in v)))
        g += [f'<circle cx="{X(n):.1f}" cy="{Y(y):.1f}" r="3" fill="{col[k]}"/>' for n, y in v]
        g.append(f'<text x="{m+10}" y="{m+16*i}" fill="{col[k]}">{k}</text>')
    g.append('</svg>')
    open(os.path.join(res, 'scaling.svg'), 'w').write('\n'.join(g) + '\n')
EOF
if [ "$update_docs" = 1 ] && [ -f "$res/scaling.svg" ]; then
  cp "$res/scaling.svg" "$root/docs/perf_scaling.svg"
fi
