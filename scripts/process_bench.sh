#!/usr/bin/env bash
# Whole `erp render` processes on this machine, start to exit: wall time, samples, samples per
# wall second and peak RSS, for the paper scene from a phantom and from a 256^3 raw file, the
# Debian Colin27 MRI (.nii.gz), the paper view turned to the +x and +y faces, and the paper
# view at 128^3, 256^3 and 512^3 (image 2N x 2N) to show memory growing with the volume.
# A measurement: it prints, it asserts nothing. Each figure is the best of RUNS (default 5).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/release/app/erp ] || bash scripts/build.sh release
if [ ! -x /usr/bin/time ]; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q time
fi
erp=$PWD/build/release/app/erp
runs=${RUNS:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$erp" phantom checker:256:5 --out "$work/checker.raw"

# measure NAME ARGS...: the best wall time of $runs runs and the peak RSS of that run.
measure() {
  local name=$1
  shift
  local best="" rss="" samples=""
  for _ in $(seq "$runs"); do
    local start end wall kb
    start=$(date +%s%N)
    /usr/bin/time -f "%M" -o "$work/time" "$erp" render "$@" --out "$work/out.png" \
      --stats "$work/stats.json" >/dev/null 2>"$work/err" || { cat "$work/err"; exit 1; }
    end=$(date +%s%N)
    wall=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.4f", (b - a) / 1e9 }')
    read -r kb <"$work/time"
    if [ -z "$best" ] || awk -v a="$wall" -v b="$best" 'BEGIN { exit !(a < b) }'; then
      best=$wall rss=$kb
    fi
  done
  samples=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['samples']['total'])" \
    "$work/stats.json")
  awk -v n="$name" -v w="$best" -v s="$samples" -v r="$rss" 'BEGIN {
    printf "%-34s %7.3f s %12d samples %8.1f M samples/s %7.1f MB peak RSS\n", n, w, s, s / w / 1e6, r / 1024 }'
}

paper="--eye 128,128,-128 --look-at 128,128,128 --fov 90 --size 512x512 --precision float"
echo "erp render, whole process, best of $runs (2 cores):"
# shellcheck disable=SC2086
measure "paper scene, phantom checker:256:5" --phantom checker:256:5 $paper
# shellcheck disable=SC2086
measure "paper scene, 256^3 uint8 raw file" --volume "$work/checker.raw" --dims 256,256,256 \
  --type uint8 --tf checker $paper
ch2=/usr/share/mricron/templates/ch2.nii.gz
if [ -f "$ch2" ]; then
  measure "Colin27 .nii.gz (181x217x181)" --volume "$ch2" --size 512x512
else
  echo "Colin27 missing: install Debian's mricron-data (scripts/setup.sh does)"
fi
measure "paper view from +x, checker:256" --phantom checker:256 --eye 320,128,128 \
  --look-at 128,128,128 --fov 127 --size 512x512
measure "paper view from +y, checker:256" --phantom checker:256 --eye 128,320,128 \
  --look-at 128,128,128 --up 0,0,1 --fov 127 --size 512x512
for n in 128 256 512; do
  measure "paper view, checker:$n, $((2 * n))x$((2 * n))" --phantom "checker:$n" \
    --size "$((2 * n))x$((2 * n))"
done
