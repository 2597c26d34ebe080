#!/usr/bin/env bash
# Every kernel folder has the Vitis example layout, and its hls_config.cfg names the part and
# clock of constraints/hls.tcl and a top function its source defines.
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
part=$(sed -n 's/^set erp_part //p' "$root/constraints/hls.tcl")
period=$(sed -n 's/^set erp_clock_period_ns //p' "$root/constraints/hls.tcl")
failures=0
checks=0
for dir in "$root"/hls/*/; do
  k=$(basename "$dir")
  case $k in include | golden | rtl) continue ;; esac
  for f in "$k.h" "$k.cpp" "${k}_tb.cpp" run_hls.tcl hls_config.cfg; do
    checks=$((checks + 1))
    [ -f "$dir/$f" ] || { echo "FAIL $k: missing $f"; failures=$((failures + 1)); }
  done
  cfg="$dir/hls_config.cfg"
  checks=$((checks + 3))
  grep -qx "part=$part" "$cfg" || { echo "FAIL $k: part differs from constraints/hls.tcl"; failures=$((failures + 1)); }
  clock=$(sed -n 's/^clock=\([0-9.]*\)ns$/\1/p' "$cfg")
  awk -v a="$clock" -v b="$period" 'BEGIN { exit !(a + 0 == b + 0) }' ||
    { echo "FAIL $k: clock ${clock}ns differs from ${period}ns"; failures=$((failures + 1)); }
  top=$(sed -n 's/^syn.top=//p' "$cfg")
  grep -qE "^void $top\(" "$dir/$k.cpp" || { echo "FAIL $k: top '$top' not defined in $k.cpp"; failures=$((failures + 1)); }
done
echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
