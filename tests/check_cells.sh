#!/usr/bin/env bash
# The Yosys statistics of every kernel (<dir>/<kernel>_cells.txt, written at configure time):
# the cell and flip-flop counts docs/results.md lists (#synthesis), each within 2% (Yosys 0.23,
# Debian 12), and the sampler and shader keep their memories as $mem cells (1 slice-bank memory;
# the RGBA and two reflectance tables, and the seed ROM). A change of the RTL that moves a count past 2% must update
# the table here and in docs/results.md together.
set -u
dir=$1
source "$(dirname "$0")/lib.sh"

cells() { grep -oE "Number of cells: +[0-9]+" "$dir/$1_cells.txt" | tail -1 | grep -oE '[0-9]+$'; }
flops() { grep -E '\$_S?DFF' "$dir/$1_cells.txt" | awk '{ n += $2 } END { print n + 0 }'; }
mems() { grep -E '\$mem' "$dir/$1_cells.txt" | awk '{ n += $2 } END { print n + 0 }'; }
# near NAME GOT WANT: GOT within 2% of WANT.
near() { check "$1: $2 within 2% of $3" awk -v g="$2" -v w="$3" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(g != "" && d <= 0.02 * w) }'; }

expected=(
  "ray_stepper 3662 292"
  "sampler 13160 313"
  "shader 45936 1278"
  "compositor 7603 202"
  "resampler 2960 134"
  "gradient_unit 316 43"
  "sample_gate 2086 66"
  "merge_unit 9994 969"
  "split_unit 9216 592"
  "combine_unit 17615 1175"
)
for row in "${expected[@]}"; do
  read -r kernel want_cells want_flops <<<"$row"
  check "$kernel: statistics written" test -s "$dir/${kernel}_cells.txt"
  echo "     $kernel: $(cells "$kernel") cells, $(flops "$kernel") flip-flops, $(mems "$kernel") memories"
  near "$kernel cells" "$(cells "$kernel")" "$want_cells"
  near "$kernel flip-flops" "$(flops "$kernel")" "$want_flops"
done
same "sampler: one slice-bank memory" "$(mems sampler)" 1
same "shader: three table memories and the seed ROM" "$(mems shader)" 4
same "merge_unit: two line-buffer memories" "$(mems merge_unit)" 2
same "split_unit: two line-buffer memories" "$(mems split_unit)" 2
same "combine_unit: the merge unit's two line buffers" "$(mems combine_unit)" 2
finish
