#!/usr/bin/env bash
# Verilator speed of `erp cosim --rtl all`: pipeline cycles per wall second of RTL simulation,
# for the whole pipeline and per kernel, at 1, 2 and 4 PEs (-O3 models, no tracing). The scene
# defaults to the 64^3 checker phantom; SCENE="..." overrides it.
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
