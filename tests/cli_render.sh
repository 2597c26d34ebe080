#!/usr/bin/env bash
# `erp render` end to end: formats in and out, stats content, thread invariance, the Debian MRI.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"


render() { "$erp" render "$@" 2>>"$work/log"; }

check "phantom to PNG, baseplane and stats" render --phantom checker:64 --size 128x128 \
  --out "$work/a.png" --baseplane "$work/base.png" --stats "$work/a.json"
check "PNG written" test -s "$work/a.png"
check "baseplane written" test -s "$work/base.png"
for key in '"major_axis": "+z"' '"regions"' '"per_slice"' '"samples"' '"time_s"' '"window"' '"e": 16.0'; do
  check "stats hold $key" grep -qF "$key" "$work/a.json"
done
check "baseplane is 2N+1 rays wide" bash -c "oiiotool --info '$work/base.png' | grep -qE '129 x +129'"
check "EXR output" render --phantom checker:32 --size 64x64 --out "$work/a.exr"
check "EXR is float" bash -c "oiiotool --info '$work/a.exr' | grep -q float"
check "TIFF output" render --phantom checker:32 --size 64x64 --out "$work/a.tif"
check "TIFF written" test -s "$work/a.tif"

render --phantom checker:64 --size 128x128 --threads 1 --out "$work/t1.png"
render --phantom checker:64 --size 128x128 --threads 2 --out "$work/t2.png"
check "same bytes for 1 and 2 threads" cmp -s "$work/t1.png" "$work/t2.png"

"$erp" phantom checker:32 --out "$work/c.raw"
"$erp" phantom checker:32 --out "$work/c.nrrd"
"$erp" phantom checker:32 --out "$work/c.nii.gz"
render --volume "$work/c.raw" --dims 32,32,32 --type uint8 --tf checker --size 64x64 --out "$work/raw.png"
render --volume "$work/c.nrrd" --tf checker --size 64x64 --out "$work/nrrd.png"
render --volume "$work/c.nii.gz" --tf checker --size 64x64 --out "$work/nii.png"
check "raw, NRRD and NIfTI render the same" bash -c "cmp -s '$work/raw.png' '$work/nrrd.png' && cmp -s '$work/raw.png' '$work/nii.png'"

for m in er under over; do
  check "method $m" render --phantom grid:32 --method $m --size 64x64 --out "$work/$m.png"
done
check "front to back" render --phantom checker:32 --order f2b --size 64x64 --out "$work/f2b.png"
check "no shading" render --phantom checker:32 --shading none --size 64x64 --out "$work/flat.png"
echo '{"points": [{"value": 0, "rgba": [0,0,0,0]}, {"value": 1, "rgba": [1,0.5,0.2,0.5]}]}' >"$work/tf.json"
check "transfer function from JSON" render --phantom checker:32 --tf "$work/tf.json" --size 64x64 --out "$work/tf.png"
check "eye on the +x side" render --phantom checker:32 --eye 60,16,16 --look-at 16,16,16 --size 64x64 \
  --out "$work/side.png" --stats "$work/side.json"
check "major axis -x" grep -qF '"major_axis": "-x"' "$work/side.json"
check "anisotropic raw spacing" render --volume "$work/c.raw" --dims 32,32,32 --spacing 1,1,2.5 \
  --tf checker --size 64x64 --out "$work/aniso.png"

# The golden model takes every input the float model takes, and its bytes are reproducible.
render --phantom checker:64 --size 128x128 --precision fixed --threads 1 --out "$work/g1.png" --stats "$work/g1.json"
render --phantom checker:64 --size 128x128 --precision fixed --threads 2 --out "$work/g2.png" --stats "$work/g2.json"
check "fixed: same bytes for 1 and 2 threads" cmp -s "$work/g1.png" "$work/g2.png"
check "fixed: stats hold the content hash" grep -qF '"baseplane_fnv1a64"' "$work/g1.json"
check "fixed: stats hold the formats" grep -qF '"alpha_bits": 12' "$work/g1.json"
check "fixed: same hash for 1 and 2 threads" bash -c "diff <(grep fnv1a64 '$work/g1.json') <(grep fnv1a64 '$work/g2.json')"
check "fixed: raw input" render --volume "$work/c.raw" --dims 32,32,32 --spacing 1,1,2.5 --tf checker --size 64x64 --precision fixed --out "$work/graw.png"
check "fixed: NRRD input, f2b, no shading" render --volume "$work/c.nrrd" --tf checker --order f2b --shading none --size 64x64 --precision fixed --out "$work/gnrrd.png"
check "fixed: oversampling from the +y side" render --phantom grid:32 --method over --eye 16,60,16 --look-at 16,16,16 --up 0,0,1 --size 64x64 --precision fixed --out "$work/gover.exr"
check "fixed: width overrides" render --phantom checker:32 --size 64x64 --precision fixed --bits alpha_bits=8,weight_bits=6 --out "$work/gbits.png" --stats "$work/gbits.json"
check "fixed: overrides in stats" grep -qF '"alpha_bits": 8' "$work/gbits.json"

check "precision sweep" bash -c "'$erp' precision --phantom checker:32 --size 64x64 --formats alpha_bits,colour_bits --out '$work/prec' >'$work/prec.txt' 2>>'$work/log'"
check "precision JSON, CSV and plot" bash -c "test -s '$work/prec.json' && test -s '$work/prec.png' && grep -q '^alpha_bits,4,' '$work/prec.csv'"
check "precision table printed" grep -q "narrowest alone" "$work/prec.txt"

ch2=/usr/share/mricron/templates/ch2.nii.gz
if [ -f "$ch2" ]; then
  check "Colin27 MRI renders" render --volume "$ch2" --size 256x256 --out "$work/ch2.png" --stats "$work/ch2.json"
  check "MRI dims in stats" grep -qE '"dims": \[' "$work/ch2.json"
  check "Colin27 MRI renders in fixed point" render --volume "$ch2" --size 256x256 --precision fixed --out "$work/ch2_fixed.png"
else
  echo "FAIL Colin27 MRI missing: install Debian's mricron-data (scripts/setup.sh does)"
  failures=$((failures + 1))
fi

finish
