#!/usr/bin/env bash
# Verilator speed of co-simulation, pipeline cycles per wall second of RTL simulation (-O3
# models, no tracing), at 1, 2 and 4 PEs: `erp cosim --rtl all` (the kernels burst by burst,
# for the whole pipeline and per kernel) and `erp cosim --rtl array` (the whole array as one
# model: its frame cycles, and the cycles clocked with the register writes and the readout over
# the whole co-simulation's wall time).
# Then the Yosys cell counts of one PE and of the array at P = 2 (scripts/synth_array.sh,
# several minutes; SYNTH=0 skips them). The scene defaults to the 64^3 checker phantom;
# SCENE="..." overrides it. A measurement: it prints, it asserts nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/release/app/erp ] || bash scripts/build.sh release
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene=${SCENE:---phantom checker:64 --size 128x128}
for pes in ${PES:-1 2 4}; do
  # shellcheck disable=SC2086
  ./build/release/app/erp cosim --rtl all $scene --pes "$pes" --report "$work/r.json" \
    --out "$work/r.png" 2>/dev/null
  python3 - "$work/r.json" "$pes" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))["rtl"]
t = r["total"]
print(f"{sys.argv[2]} PE(s): {t['cycles']:,} pipeline cycles ({t['instance_cycles']:,} over all "
      f"instances) in {t['wall_seconds']:.2f} s: {t['cycles_per_second'] / 1e6:.2f} M cycles/s")
for name, s in r["stages"].items():
    print(f"    {name:<14} {s['cycles']:>10,} cycles {s['cycles_per_second'] / 1e6:6.2f} M cycles/s")
PY
done
for pes in ${PES:-1 2 4}; do
  # shellcheck disable=SC2086
  ./build/release/app/erp cosim --rtl array $scene --pes "$pes" --report "$work/a.json" \
    --out "$work/a.png" 2>/dev/null
  python3 - "$work/a.json" "$pes" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
a = r["rtl"]
print(f"array, {sys.argv[2]} PE(s): frame {r['frame']['cycles']:,} cycles; {a['cycles_clocked']:,} "
      f"clocked in {a['wall_seconds']:.2f} s: {a['cycles_per_second'] / 1e6:.2f} M cycles/s")
PY
done
if [ "${SYNTH:-1}" != 0 ]; then
  bash scripts/synth_array.sh
fi
