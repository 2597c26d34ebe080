#!/usr/bin/env bash
# Bad input to `erp render`: each case must exit 2 with one line on stderr naming the problem and
# leave no output file (nor a partial one) behind.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"

# expect_error NAME PATTERN ARGS...: PATTERN is a grep -E the error line must match.
expect_error() {
  local name=$1 pattern=$2
  shift 2
  cases=$((cases + 1))
  local out="$work/out" err="$work/stderr"
  rm -rf "$out" && mkdir -p "$out"
  "$erp" "$@" >/dev/null 2>"$err" </dev/null
  local status=$?
  local lines
  lines=$(wc -l <"$err")
  local left
  left=$(ls -A "$out")
  if [ "$status" -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -qE "^erp: error: .*($pattern)" "$err" ||
    [ -n "$left" ]; then
    echo "FAIL $name: status $status, $lines stderr line(s), files left: '${left}'"
    sed 's/^/    | /' "$err"
    failures=$((failures + 1))
  else
    echo "ok   $name: $(cat "$err")"
  fi
}

O="$work/out/image.png"
S="$work/out/stats.json"
B="$work/out/base.png"
P="--phantom checker:32"

head -c 999 /dev/zero >"$work/short.raw"
expect_error "truncated raw" "truncated" render --volume "$work/short.raw" --dims 10,10,10 --out "$O" --stats "$S"
head -c 1001 /dev/zero >"$work/long.raw"
expect_error "raw size disagrees with --dims" "1001 bytes.*needs 1000" render --volume "$work/long.raw" --dims 10,10,10 --out "$O"
head -c 1999 /dev/zero >"$work/u16.raw"
expect_error "raw uint16 truncated" "truncated" render --volume "$work/u16.raw" --dims 10,10,10 --type uint16 --out "$O"
printf 'NRRD0004\ntype: banana\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n\n' >"$work/bad.nrrd"
expect_error "corrupt NRRD header" "NRRD" render --volume "$work/bad.nrrd" --out "$O"
printf 'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n\n0123' >"$work/short.nrrd"
expect_error "truncated NRRD data" "NRRD" render --volume "$work/short.nrrd" --out "$O"
head -c 348 /dev/urandom >"$work/bad.nii"
expect_error "corrupt NIfTI header" "NIfTI" render --volume "$work/bad.nii" --out "$O"
"$erp" phantom checker:16 --out "$work/cut.nii" && truncate -s 2000 "$work/cut.nii"
expect_error "truncated NIfTI data" "truncated" render --volume "$work/cut.nii" --out "$O"
expect_error "dims over the limit" "outside \[2, 8192\]" render --volume "$work/short.raw" --dims 100000,10,10 --out "$O"
expect_error "voxel count over the limit" "exceeds the limit" render --volume "$work/short.raw" --dims 4096,4096,4096 --out "$O"
printf 'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 90000 90000 90000\nencoding: raw\n\n' >"$work/huge.nrrd"
expect_error "NRRD dims over the limit" "outside|exceeds" render --volume "$work/huge.nrrd" --out "$O"
expect_error "eye inside the volume" "inside the volume" render $P --eye 16,16,10 --out "$O" --stats "$S" --baseplane "$B"
expect_error "unknown option" "bogus" render $P --bogus 3 --out "$O"
expect_error "unknown subcommand" "frobnicate|subcommand" frobnicate
expect_error "missing volume file" "cannot read|missing" render --volume "$work/none.nii.gz" --out "$O"
expect_error "unknown volume format" "format" render --volume "$work/short.raw" --out "$O"
expect_error "no volume" "exactly one of" render --out "$O"
expect_error "field of view 0" "field of view" render $P --fov 0 --out "$O"
expect_error "field of view 180" "field of view" render $P --fov 180 --out "$O"
expect_error "degenerate up" "up vector" render $P --up 0,0,1 --out "$O"
expect_error "eye at look-at" "look-at" render $P --eye 1,2,-3 --look-at 1,2,-3 --out "$O"
expect_error "malformed eye" "--eye" render $P --eye 1,2 --out "$O"
expect_error "bad size" "--size" render $P --size 0x10 --out "$O"
expect_error "bad method" "method" render $P --method fast --out "$O"
expect_error "bad order" "order" render $P --order sideways --out "$O"
expect_error "bad shading" "shading" render $P --shading toon --out "$O"
expect_error "empty window" "window" render $P --window 10,5 --out "$O"
expect_error "missing transfer function" "transfer function" render $P --tf "$work/none.json" --out "$O"
echo '{"points": [{"value": 2, "rgba": [0,0,0,0]}]}' >"$work/bad_tf.json"
expect_error "transfer function out of range" "outside \[0, 1\]" render $P --tf "$work/bad_tf.json" --out "$O"
expect_error "unknown image format" "image format|cannot write" render $P --out "$work/out/image.nosuchformat"
expect_error "bad phantom" "phantom" render --phantom checker:3 --out "$O"
expect_error "negative threads" "threads" render $P --threads -2 --out "$O"
expect_error "oversampling window too large" "exceeds the limit" render --phantom checker:256 --method over --eye 128,128,-0.01 --out "$O"
expect_error "unknown precision" "precision" render $P --precision double --out "$O"
expect_error "bits without fixed" "--bits" render $P --bits alpha_bits=8 --out "$O"
expect_error "unknown format name" "NAME one of" render $P --precision fixed --bits beta_bits=8 --out "$O"
expect_error "format width out of range" "outside" render $P --precision fixed --bits alpha_bits=40 --out "$O"
expect_error "fixed eye inside" "inside the volume" render $P --precision fixed --eye 16,16,10 --out "$O"

finish
