#!/usr/bin/env bash
# The Yosys statistics of every kernel (<dir>/<kernel>_cells.txt, written at configure time):
# each netlist has logic cells and flip-flops, and the sampler and shader keep their memories
# as $mem cells (1 slice-bank memory; the RGBA and two reflectance tables).
set -u
dir=$1
source "$(dirname "$0")/lib.sh"

cells() { grep -oE "Number of cells: +[0-9]+" "$dir/$1_cells.txt" | tail -1 | grep -oE '[0-9]+$'; }
flops() { grep -E '\$_S?DFF' "$dir/$1_cells.txt" | awk '{ n += $2 } END { print n + 0 }'; }
mems() { grep -E '\$mem' "$dir/$1_cells.txt" | awk '{ n += $2 } END { print n + 0 }'; }

for kernel in ray_stepper sampler shader compositor resampler; do
  check "$kernel: statistics written" test -s "$dir/${kernel}_cells.txt"
  echo "     $kernel: $(cells $kernel) cells, $(flops $kernel) flip-flops, $(mems $kernel) memories"
  check "$kernel: over 500 cells" test "$(cells $kernel)" -gt 500
  check "$kernel: has flip-flops" test "$(flops $kernel)" -gt 0
done
check "sampler: one slice-bank memory" test "$(mems sampler)" -eq 1
check "shader: three table memories" test "$(mems shader)" -eq 3
finish
