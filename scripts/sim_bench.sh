#!/usr/bin/env bash
# The structural model on the 256^3 paper scene at 200 MHz, double banks, W = P: for each P
# and DRAM layout, the paper view and an orbit of 8 frames (its worst frame), with cycles,
# frames/s, what bounds the frame, samples per cycle, DRAM and link traffic, and the
# simulator's own speed (simulated samples per wall second); then the frame in S strips, and
# the design point's worst view at P = 8 and 16. A measurement: it prints, it asserts nothing.
# PES="1 2 4 8 16", LAYOUTS="linear bricked", ORBIT=8, SECTIONS and PES_WORST override.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/release/app/erp ] || bash scripts/build.sh release
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf "%-5s %-8s %-6s %11s %9s %-10s %11s %10s %11s %12s %8s %12s\n" P layout view cycles "frames/s" \
  bound "samples/cyc" "PE util" "DRAM MB/fr" "link MB/fr" "wall s" "sim samp/s"
for pes in ${PES:-1 2 4 8 16}; do
  for layout in ${LAYOUTS:-linear bricked}; do
    for view in paper orbit; do
      extra=""
      [ "$view" = orbit ] && extra="--orbit ${ORBIT:-8}"
      # shellcheck disable=SC2086
      ./build/release/app/erp sim --phantom checker --pes "$pes" --slice-path "$pes" --clock-mhz 200 \
        --banks double --dram-layout "$layout" $extra --report "$work/r.json" --out "$work/r.png" 2>/dev/null
      python3 - "$work/r.json" "$pes" "$layout" "$view" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
f, pes = r["frame"], r["pes"]
util = sum(pes["utilisation"]) / len(pes["utilisation"])
link_bytes = sum(r["links"]["bits_per_frame"]) / 8e6
view = sys.argv[4] if sys.argv[4] == "paper" else f"orbit ({r['summary']['worst_frame']})"
print(f"{sys.argv[2]:<5} {sys.argv[3]:<8} {view:<6} {f['cycles']:>11,} {f['fps']:>9.2f} {f['bound']:<10} "
      f"{f['samples_per_cycle']:>11.2f} {util:>10.2f} {r['dram']['bytes_per_frame'] / 1e6:>11.1f} "
      f"{link_bytes:>12.1f} {r['wall_seconds']:>8.1f} {r['simulated_samples_per_wall_second']:>12.3g}")
PY
    done
  done
done

# Sections: the 256^3 paper view at P = 8 (linear) cut into S strips: on-chip memory (the
# capacities; the largest structure's share), DRAM bytes and cycles against the unsectioned
# frame's. SECTIONS="1 2 4 8 16" overrides.
echo
printf "%-4s %12s %13s %12s %8s %11s %8s\n" S "on chip Mbit" "compositing" "DRAM MB/fr" "x S=1" cycles "x S=1"
for s in ${SECTIONS:-1 2 4 8 16}; do
  ./build/release/app/erp sim --phantom checker --pes 8 --sections "$s" --report "$work/s.json" \
    --out "$work/s.png" 2>/dev/null
  [ "$s" = 1 ] && cp "$work/s.json" "$work/s1.json"
  [ -f "$work/s1.json" ] || ./build/release/app/erp sim --phantom checker --pes 8 \
    --report "$work/s1.json" --out "$work/s.png" 2>/dev/null
  python3 - "$work/s.json" "$work/s1.json" "$s" <<'PY'
import json, sys
r, whole = (json.load(open(p)) for p in sys.argv[1:3])
bits = sum(m["bits_total"] for m in r["memory"].values()) / 1e6
comp = r["memory"]["compositing_buffer"]["bits_total"] / 1e6
dram, dram1 = r["dram"]["bytes_per_frame"], whole["dram"]["bytes_per_frame"]
cyc, cyc1 = r["frame"]["cycles"], whole["frame"]["cycles"]
print(f"{sys.argv[3]:<4} {bits:>12.1f} {comp:>13.1f} {dram / 1e6:>12.1f} {dram / dram1:>8.3f} "
      f"{cyc:>11,} {cyc / cyc1:>8.3f}")
PY
done

# The worst view of the design point (erp estimate --view worst-case: an orbit every 45°, the
# eyes beyond -y and +y and beyond the eight corners, the worst frame's figures). PES_WORST="8 16"
# overrides.
echo
printf "%-5s %11s %9s %-10s %11s\n" P cycles "frames/s" bound "DRAM MB/fr"
for pes in ${PES_WORST:-8 16}; do
  # A view past a capacity is refused: say which, and go on.
  if ! ./build/release/app/erp estimate --volume-size 256 --pes "$pes" --fps 30 --units none \
    --view worst-case --out "$work/w.json" 2>"$work/w.err"; then
    printf "%-5s refused: %s\n" "$pes" "$(tail -1 "$work/w.err")"
    continue
  fi
  python3 - "$work/w.json" "$pes" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
f = r["frame"]
print(f"{sys.argv[2]:<5} {f['cycles']:>11,} {f['fps']:>9.2f} {f['bound']:<10} "
      f"{r['dram']['bytes_per_frame'] / 1e6:>11.1f}")
PY
done
