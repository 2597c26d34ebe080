#!/usr/bin/env bash
# `erp render` end to end: formats in and out, what each image and stats file holds, thread
# invariance, the Debian MRI. Every render must exit 0 and write a real image: the size asked
# for and not one constant colour.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"

# render NAME W H OUT ARGS...: `erp render ARGS --size WxH --out OUT` succeeds and OUT is a
# non-blank W x H image.
render() {
  local name=$1 w=$2 h=$3 out=$4
  shift 4
  run_ok "$name" "$erp" render "$@" --size "${w}x${h}" --out "$out" &&
    check "$name: ${w}x${h} image, not blank" image_is "$w" "$h" "$out"
}

# stats_hold NAME FILE PYTHON-EXPRESSION: the expression over the stats JSON `s` holds.
stats_hold() {
  check "$1" python3 -c "import json, sys; s = json.load(open(sys.argv[1])); sys.exit(0 if ($3) else 1)" "$2"
}

render "phantom to PNG with baseplane and stats" 128 96 "$work/a.png" --phantom checker:64 \
  --baseplane "$work/base.png" --stats "$work/a.json"
check "baseplane is 2N+1 rays wide, not blank" image_is 129 129 "$work/base.png"
stats_hold "stats: plan of the paper view" "$work/a.json" \
  "s['plan']['major_axis'] == '+z' and s['plan']['e'] == 16.0 and len(s['plan']['regions']) == 3"
stats_hold "stats: per-slice counts add up to the total" "$work/a.json" \
  "len(s['samples']['per_slice']) == 64 and sum(p['samples'] for p in s['samples']['per_slice']) == s['samples']['total'] > 0"
stats_hold "stats: every slice between N^2 and 4 N^2 samples" "$work/a.json" \
  "all(64 * 64 <= p['samples'] <= 4 * 64 * 64 for p in s['samples']['per_slice'])"
stats_hold "stats: view, volume and times" "$work/a.json" \
  "s['view']['size'] == [128, 96] and s['volume']['dims'] == [64, 64, 64] and s['time_s']['total'] > 0"
stats_hold "stats: method, order, precision" "$work/a.json" \
  "(s['method'], s['order'], s['precision'], s['shading']) == ('er', 'b2f', 'float', 'phong')"

render "EXR output" 64 64 "$work/a.exr" --phantom checker:32
check "EXR is float" bash -c "oiiotool --info '$work/a.exr' | grep -q float"
render "TIFF output" 64 48 "$work/a.tif" --phantom checker:32

render "1 thread" 128 128 "$work/t1.png" --phantom checker:64 --threads 1
render "2 threads" 128 128 "$work/t2.png" --phantom checker:64 --threads 2
check "same bytes for 1 and 2 threads" cmp -s "$work/t1.png" "$work/t2.png"

run_ok "phantom as raw" "$erp" phantom checker:32 --out "$work/c.raw"
run_ok "phantom as NRRD" "$erp" phantom checker:32 --out "$work/c.nrrd"
run_ok "phantom as NIfTI" "$erp" phantom checker:32 --out "$work/c.nii.gz"
check "raw phantom is 32^3 bytes" test "$(stat -c %s "$work/c.raw")" -eq $((32 * 32 * 32))
render "raw input" 64 64 "$work/raw.png" --volume "$work/c.raw" --dims 32,32,32 --type uint8 --tf checker
render "NRRD input" 64 64 "$work/nrrd.png" --volume "$work/c.nrrd" --tf checker
render "NIfTI input" 64 64 "$work/nii.png" --volume "$work/c.nii.gz" --tf checker
check "raw, NRRD and NIfTI render the same" bash -c "cmp -s '$work/raw.png' '$work/nrrd.png' && cmp -s '$work/raw.png' '$work/nii.png'"

for m in er under over; do
  render "method $m" 64 64 "$work/$m.png" --phantom grid:32 --method $m --stats "$work/$m.json"
  stats_hold "method $m: stats name it" "$work/$m.json" "s['method'] == '$m' and s['samples']['total'] > 0"
done
stats_hold "under takes fewer samples than ER, over more" "$work/er.json" \
  "json.load(open('$work/under.json'))['samples']['total'] < s['samples']['total'] < json.load(open('$work/over.json'))['samples']['total']"
render "front to back" 64 64 "$work/f2b.png" --phantom checker:32 --order f2b --stats "$work/f2b.json"
stats_hold "front to back: stats name it" "$work/f2b.json" "s['order'] == 'f2b'"
render "Phong shading" 64 64 "$work/phong.png" --phantom checker:32
render "no shading" 64 64 "$work/flat.png" --phantom checker:32 --shading none
check "shading changes the image" test -s "$work/phong.png" -a -s "$work/flat.png" -a \
  "$(cmp -s "$work/flat.png" "$work/phong.png"; echo $?)" = 1
echo '{"points": [{"value": 0, "rgba": [0,0,0,0]}, {"value": 1, "rgba": [1,0.5,0.2,0.5]}]}' >"$work/tf.json"
render "transfer function from JSON" 64 64 "$work/tf.png" --phantom checker:32 --tf "$work/tf.json" --stats "$work/tf.json.stats"
stats_hold "transfer function file named in stats" "$work/tf.json.stats" "s['tf'].endswith('tf.json')"
render "eye on the +x side" 64 64 "$work/side.png" --phantom checker:32 --eye 60,16,16 --look-at 16,16,16 \
  --stats "$work/side.json"
stats_hold "major axis -x" "$work/side.json" "s['plan']['major_axis'] == '-x'"
render "anisotropic raw spacing" 64 64 "$work/aniso.png" --volume "$work/c.raw" --dims 32,32,32 \
  --spacing 1,1,2.5 --tf checker --stats "$work/aniso.json"
stats_hold "anisotropic spacing in stats" "$work/aniso.json" "s['volume']['spacing'] == [1.0, 1.0, 2.5]"
check "a raw file records no orientation, and erp says how it is viewed" \
  grep -q "erp: note: .*records no orientation.*-z as anterior" "$work/run.stderr"
stats_hold "no orientation in the raw file's stats" "$work/aniso.json" \
  "s['volume']['orientation'] == 'none' and not s['view']['mirrored']"

# --view by a phantom's axes: anterior is the paper view, another side moves the eye.
render "phantom, --view anterior" 64 64 "$work/anterior.png" --phantom checker:32 --view anterior
render "phantom, default view" 64 64 "$work/default.png" --phantom checker:32
check "a phantom's anterior view is its default (the paper's)" \
  cmp -s "$work/anterior.png" "$work/default.png"
render "phantom, --view left" 64 64 "$work/left.png" --phantom checker:32 --view left \
  --stats "$work/left.json"
stats_hold "the patient's left is +x: the eye looks along -x" "$work/left.json" \
  "s['plan']['major_axis'] == '-x'"
render "phantom, --view superior" 64 64 "$work/superior.png" --phantom checker:32 --view superior \
  --stats "$work/superior.json"
stats_hold "superior is -y: the eye looks along +y" "$work/superior.json" \
  "s['plan']['major_axis'] == '+y'"

# The golden model takes every input the float model takes, and its bytes are reproducible.
render "fixed, 1 thread" 128 128 "$work/g1.png" --phantom checker:64 --precision fixed --threads 1 --stats "$work/g1.json"
render "fixed, 2 threads" 128 128 "$work/g2.png" --phantom checker:64 --precision fixed --threads 2 --stats "$work/g2.json"
check "fixed: same bytes for 1 and 2 threads" cmp -s "$work/g1.png" "$work/g2.png"
same "fixed: same baseplane hash for 1 and 2 threads" "$(hash_of "$work/g1.json")" "$(hash_of "$work/g2.json")"
same "fixed: same image hash for 1 and 2 threads" "$(json "$work/g1.json" content_hash.image_rgb8_fnv1a64)" \
  "$(json "$work/g2.json" content_hash.image_rgb8_fnv1a64)"
check "fixed: hash is 16 hex digits" bash -c "[[ '$(hash_of "$work/g1.json")' =~ ^[0-9a-f]{16}$ ]]"
same "fixed: stats hold the formats" "$(json "$work/g1.json" formats.alpha_bits)" 12
check "fixed differs from float in its bytes, not its picture" bash -c "! cmp -s '$work/g1.png' '$work/t1.png'"
render "fixed: raw input" 64 64 "$work/graw.png" --volume "$work/c.raw" --dims 32,32,32 --spacing 1,1,2.5 \
  --tf checker --precision fixed
render "fixed: NRRD input, f2b, no shading" 64 64 "$work/gnrrd.png" --volume "$work/c.nrrd" --tf checker \
  --order f2b --shading none --precision fixed
render "fixed: oversampling from the +y side" 64 64 "$work/gover.exr" --phantom grid:32 --method over \
  --eye 16,60,16 --look-at 16,16,16 --up 0,0,1 --precision fixed
render "fixed: width overrides" 64 64 "$work/gbits.png" --phantom checker:32 --precision fixed \
  --bits alpha_bits=8,weight_bits=6 --stats "$work/gbits.json"
same "fixed: overrides in stats" "$(json "$work/gbits.json" formats.alpha_bits),$(json "$work/gbits.json" formats.weight_bits)" "8,6"

run_ok "precision sweep" bash -c "'$erp' precision --phantom checker:32 --size 64x64 --formats alpha_bits,colour_bits --out '$work/prec' >'$work/prec.txt'"
check "precision JSON, CSV and plot" bash -c "test -s '$work/prec.json' && grep -q '^alpha_bits,4,' '$work/prec.csv'"
check "precision plot is an image" bash -c "oiiotool --info '$work/prec.png' | grep -q png"
check "precision table printed" grep -q "narrowest alone" "$work/prec.txt"

render "default warp filter" 64 64 "$work/gauss.png" --phantom checker:32
check "the warp filter changes the image" bash -c "'$erp' render --phantom checker:32 --size 64x64 \
  --warp-filter gaussian --out '$work/gauss2.png' 2>/dev/null && ! cmp -s '$work/gauss.png' '$work/gauss2.png'"

# The ground truth: an image of the size asked for, its K and axis in the stats, progress lines
# on a long run.
render "reference: ground truth" 64 64 "$work/truth.png" --phantom checker:32 --method reference \
  --stats "$work/truth.json"
stats_hold "reference: K for 2 rays per voxel, +z, every sample counted" "$work/truth.json" \
  "s['method'] == 'reference' and s['rays_per_pixel'] == 5 and s['major_axis'] == '+z' and s['rays'] == 64 * 64 * 25 and sum(s['samples']['per_slice']) == s['samples']['total'] > 0"
run_ok "reference: 16 rays a pixel side, with progress" bash -c "'$erp' render --phantom checker:96 \
  --size 192x192 --method reference --rays-per-pixel 16 --threads 1 --out '$work/truth16.png' 2>'$work/truth16.err'"
check "reference: progress printed" grep -q "erp render: reference .*%" "$work/truth16.err"

# The bench times real frames: one row per size, view, thread count and method, each with the
# sample count of the frame it timed (the same for any thread count, and the render's own).
run_ok "bench: sizes, views, thread counts" bash -c "'$erp' bench --volume-size 32,40 --views paper,+x,+y \
  --threads 1,2 --methods er,fixed-er --repeat 1 --json '$work/bench.json' >'$work/bench.txt'"
check "bench: 24 rows, every figure positive" python3 -c "
import json, sys
rows = json.load(open(sys.argv[1]))['results']
assert len(rows) == 2 * 3 * 2 * 2, len(rows)
assert all(r['samples'] > 0 and r['render_ms'] > 0 and r['frame_ms'] >= r['render_ms'] and
           r['ns_per_sample'] > 0 for r in rows)
key = lambda r: (r['volume_size'], r['view'], r['method'].replace('fixed-', ''))
counts = {}
for r in rows: counts.setdefault(key(r), set()).add(r['samples'])
assert all(len(c) == 1 for c in counts.values()), counts
assert {r['threads'] for r in rows} == {1, 2}
" "$work/bench.json"
check "bench: speed-up lines printed" grep -q "2 vs 1 threads: render" "$work/bench.txt"
check "bench: golden-over-float ratio per size, view and thread count, from the rows" python3 -c "
import json, re, sys
rows = json.load(open(sys.argv[1]))['results']
frame = {(r['volume_size'], r['view'], r['threads'], r['method']): r['frame_ms'] for r in rows}
lines = [l for l in open(sys.argv[2]) if 'the float er' in l]
assert len(lines) == 2 * 3 * 2, lines
for l in lines:
    n, view, method, threads, ratio = re.match(r' *(\d+) (\S+) +(\S+) +(\d+) thread\(s\): frame ([0-9.]+)x', l).groups()
    want = frame[(int(n), view, int(threads), method)] / frame[(int(n), view, int(threads), 'er')]
    assert abs(float(ratio) - want) < 0.006, (l, want)
" "$work/bench.json" "$work/bench.txt"
run_ok "render the bench's 32^3 +x view" "$erp" render --phantom checker:32 --size 64x64 \
  --eye 40,16,16 --look-at 16,16,16 --fov 127 --out "$work/bx.png" --stats "$work/bx.json"
same "bench samples are the render's" "$(json "$work/bx.json" samples.total)" \
  "$(python3 -c "import json, sys; print([r['samples'] for r in json.load(open(sys.argv[1]))['results'] if r['volume_size'] == 32 and r['view'] == '+x'][0])" "$work/bench.json")"

ch2=/usr/share/mricron/templates/ch2.nii.gz
if [ -f "$ch2" ]; then
  render "Colin27 MRI" 256 256 "$work/ch2.png" --volume "$ch2" --stats "$work/ch2.json"
  stats_hold "MRI dims in stats" "$work/ch2.json" "s['volume']['dims'] == [181, 217, 181]"
  stats_hold "Colin27: its sform kept, seen from anterior (+y, its sform is RAS)" "$work/ch2.json" \
    "s['volume']['orientation'] == 'sform' and s['plan']['major_axis'] == '-y'"
  render "Colin27 MRI from its left" 128 128 "$work/ch2_left.png" --volume "$ch2" --view left \
    --stats "$work/ch2_left.json"
  stats_hold "Colin27's left is -x in its index axes" "$work/ch2_left.json" \
    "s['plan']['major_axis'] == '+x'"
  render "Colin27 MRI in fixed point" 256 256 "$work/ch2_fixed.png" --volume "$ch2" --precision fixed
else
  echo "FAIL Colin27 MRI missing: install Debian's mricron-data (scripts/setup.sh does)"
  failures=$((failures + 1))
fi

finish
