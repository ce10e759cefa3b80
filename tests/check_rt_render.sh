#!/bin/sh
# The rt-render command: outputs, options and exit codes (0 ok, 1 scene error,
# 2 bad command line, 3 I/O error).  Usage: check_rt_render.sh RT_RENDER DATA_DIR TMP_DIR
set -u
rr=$1 data=$2 tmp=$3/rt_render_check
rm -rf "$tmp" && mkdir -p "$tmp"
fails=0 passes=0
expect() {   # expect CODE DESCRIPTION -- command...
    code=$1 what=$2; shift 3
    "$@" >"$tmp/out" 2>"$tmp/err"
    got=$?
    if [ "$got" -eq "$code" ]; then passes=$((passes + 1))
    else echo "FAIL: $what: exit $got, expected $code"; cat "$tmp/err"; fails=$((fails + 1)); fi
}
must() {     # must DESCRIPTION test-args...
    what=$1; shift
    if "$@"; then passes=$((passes + 1)); else echo "FAIL: $what"; fails=$((fails + 1)); fi
}
cat >"$tmp/ball.pov" <<'POV'
#ifndef (R) #declare R = 1; #end
camera { location <0, 0, -5> look_at 0 angle 40 }
light_source { <5, 5, -5> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
sphere { 0, R pigment { rgb <1, 0.5, 0> } finish { ambient 0.1 diffuse 0.8 reflection 0.2 } }
plane { y, -1 pigment { rgb 0.7 } }
POV
printf 'sphere { 0, 1 pigment { rgb 1 }\n' >"$tmp/broken.pov"
printf 'sphere { 0, 1 radiosity { } }\n' >"$tmp/unsupported.pov"

expect 0 "renders a PNG" -- "$rr" "$tmp/ball.pov" -o "$tmp/a.png" -W 32 -H 24
must "the PNG exists" test -s "$tmp/a.png"
expect 0 "renders a PPM with --aa and threads" -- "$rr" "$tmp/ball.pov" -o "$tmp/a.ppm" -W 32 -H 24 --aa 2 --threads 2
must "the PPM is 32x24" grep -q "32 24" "$tmp/a.ppm"
expect 0 "renders a PFM, linear, adaptive" -- "$rr" "$tmp/ball.pov" -o "$tmp/a.pfm" --width 16 --height 12 --aa 3 --adaptive 0.05
must "the PFM exists" test -s "$tmp/a.pfm"
expect 0 "the same image with 1 and 2 threads" -- "$rr" "$tmp/ball.pov" -o "$tmp/t1.ppm" -W 40 -H 30 --threads 1
expect 0 "two threads" -- "$rr" "$tmp/ball.pov" -o "$tmp/t2.ppm" -W 40 -H 30 --threads 2
must "threads do not change the image" cmp -s "$tmp/t1.ppm" "$tmp/t2.ppm"
expect 0 "-D overrides an #ifndef default" -- "$rr" "$tmp/ball.pov" -o "$tmp/small.ppm" -W 40 -H 30 -D R=0.2
must "-D changed the image" sh -c "! cmp -s '$tmp/t1.ppm' '$tmp/small.ppm'"
expect 0 "--stats prints rays by kind" -- "$rr" "$tmp/ball.pov" -o "$tmp/s.png" -W 16 -H 12 --stats --block 2 --depth 2 --gamma 1.0
must "--stats names shadow rays" grep -q "shadow" "$tmp/err"
expect 0 "a PFM with --gamma" -- "$rr" "$tmp/ball.pov" -o "$tmp/g.pfm" -W 16 -H 12 --gamma 2.2
must "--gamma says it leaves a PFM linear" grep -q "PFM is always linear" "$tmp/err"
expect 0 "the same PFM without --gamma" -- "$rr" "$tmp/ball.pov" -o "$tmp/l.pfm" -W 16 -H 12
must "--gamma does not change a PFM" cmp -s "$tmp/g.pfm" "$tmp/l.pfm"
expect 0 "an image taller than a band, in blocks" -- "$rr" "$tmp/ball.pov" -o "$tmp/b1.ppm" -W 24 -H 150 --block 3
expect 0 "the same with two threads" -- "$rr" "$tmp/ball.pov" -o "$tmp/b2.ppm" -W 24 -H 150 --block 3 --threads 2
must "bands and threads do not change the image" cmp -s "$tmp/b1.ppm" "$tmp/b2.ppm"
expect 0 "three threads, a short last band" -- "$rr" "$tmp/ball.pov" -o "$tmp/b3.ppm" -W 24 -H 150 --block 3 --threads 3
must "three threads do not change the image" cmp -s "$tmp/b1.ppm" "$tmp/b3.ppm"
# The banded bytes against the floats of one whole render (PFM: bottom row
# first, after the 15-byte header "PF\n24 150\n-1.0\n"), each float as a
# linear byte round(255 clamp(v)): a band written to the wrong rows, or
# converted twice, shows here (the cmp checks above compare bands with bands).
expect 0 "the same image as floats" -- "$rr" "$tmp/ball.pov" -o "$tmp/b.pfm" -W 24 -H 150 --block 3
expect 0 "and as linear bytes" -- "$rr" "$tmp/ball.pov" -o "$tmp/bl.ppm" -W 24 -H 150 --block 3 --gamma 1.0 --threads 2
floats_match_bytes() {
    { od -An -v -t f4 -j 15 "$1"; echo END; od -An -v -t u1 -j 14 "$2"; } | awk -v row=72 -v h=150 '
        $1 == "END" { bytes = 1; next }
        { for (i = 1; i <= NF; i++) {
              if (!bytes) { f[nf++] = $i + 0; continue }
              r = int(nb / row); k = (h - 1 - r) * row + nb % row; v = f[k]; nb++
              want = v <= 0 ? 0 : v >= 1 ? 255 : int(255 * v + 0.5)
              if ($i + 0 != want) bad++ } }
        END { exit !(nf == h * row && nb == nf && bad == 0) }'
}
must "banded bytes are the whole render's floats" floats_match_bytes "$tmp/b.pfm" "$tmp/bl.ppm"
expect 0 "--help" -- "$rr" --help
must "--help prints usage" grep -q "usage: rt-render" "$tmp/out"
expect 1 "a syntax error is a scene error" -- "$rr" "$tmp/broken.pov" -o "$tmp/x.png"
must "the message names file:line:col" grep -q "broken.pov:2:1: error" "$tmp/err"
expect 1 "an unsupported construct is a scene error" -- "$rr" "$tmp/unsupported.pov" -o "$tmp/x.png"
must "the message says not supported" grep -q "'radiosity' is not supported" "$tmp/err"
expect 2 "no scene" -- "$rr" -o "$tmp/x.png"
expect 2 "unknown option" -- "$rr" "$tmp/ball.pov" -o "$tmp/x.png" --frobnicate
expect 2 "bad width" -- "$rr" "$tmp/ball.pov" -o "$tmp/x.png" -W 0
expect 2 "unknown output extension" -- "$rr" "$tmp/ball.pov" -o "$tmp/x.gif"
expect 3 "a missing scene file is an I/O error" -- "$rr" "$tmp/nope.pov" -o "$tmp/x.png"
expect 3 "an unwritable output is an I/O error" -- "$rr" "$tmp/ball.pov" -o "$tmp/no/such/dir/x.png" -W 8 -H 8
expect 0 "includes are found with -L" -- "$rr" "$data/sdl/nested.pov" -o "$tmp/n.ppm" -W 16 -H 12 -L "$data/sdl/lib"
echo "$passes passed, $fails failed"
rm -rf "$tmp"
[ "$fails" -eq 0 ]
