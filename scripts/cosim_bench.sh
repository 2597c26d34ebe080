#!/usr/bin/env bash
# Verilator speed of co-simulation, pipeline cycles per wall second of RTL simulation (-O3
# models, the array's with profile feedback in a release build; no tracing), at 1, 2 and 4
# PEs: `erp cosim --rtl all` (the kernels burst by burst, for the whole pipeline and per
# kernel) and `erp cosim --rtl array` (the whole array as one model: its frame cycles, and the
# cycles clocked with the register writes and the readout over the whole co-simulation's wall
# time).
# The array runs RUNS times (default 3) at each P and prints every run's speed and their median,
# since a shared host's speed drifts from run to run. Each run starts its own copy of erp-sim:
# the same bytes in another file ran 5% apart on this host, presumably from where their pages
# lie (README, "Co-simulation"). BASELINE=path/to/erp-sim (another build's erp or
# erp-sim) alternates its runs with this build's and prints both medians and their ratio: a
# change is measured against the old binary run beside it, not against another hour's figure.
# Just before each array run, the golden model renders the 128^3 checker on one thread (`erp
# bench`, best of 3) as the host's reference: its ns a sample moves with the host's speed as the
# array's speed does (README, "Co-simulation"), so a slow figure from a slow hour shows as one.
# Then, a figure the host's speed does not move, the instructions the array model executes a
# clock: each build's first copy runs once more under callgrind, counting only inside the
# model's evaluation (its SystemC eval, the ports' reads and writes included; not the kernel,
# the adapter or the set-up), over the clocks it ran (INSTRUCTIONS=0 skips it: a minute or two
# a P). With BASELINE, both builds' counts and their ratio: a deterministic A/B. Highway's
# library times itself with RDTSCP as it loads, an instruction valgrind cannot decode on a host
# whose CPUID lacks it, so scripts/hwy_timer_stub.cpp is preloaded in its place.
# Then the Yosys cell counts of one PE and of the array at P = 2 (scripts/synth_array.sh,
# several minutes; SYNTH=0 skips them). The scene defaults to the 64^3 checker phantom;
# SCENE="..." overrides it. A measurement: it prints, it asserts nothing.
set -euo pipefail
baseline=${BASELINE:+$(realpath -m -- "$BASELINE")}  # before the cd below
cd "$(dirname "$0")/.."
runs=${RUNS:-3}
case $runs in
  '' | *[!0-9]* | 0)
    echo "cosim_bench.sh: RUNS must be a positive count, not '$runs'" >&2
    exit 2
    ;;
esac
instructions=${INSTRUCTIONS:-1}
case $instructions in
  0 | 1) ;;
  *)
    echo "cosim_bench.sh: INSTRUCTIONS must be 0 or 1, not '$instructions'" >&2
    exit 2
    ;;
esac
if [ "$instructions" = 1 ] && ! command -v valgrind >/dev/null; then
  echo "cosim_bench.sh: valgrind is not installed (bash scripts/setup.sh, or INSTRUCTIONS=0)" >&2
  exit 2
fi
binaries=(build/release/app/erp-sim)
if [ -n "$baseline" ]; then
  # erp hands cosim to the erp-sim beside it, which a copy of erp alone would not find
  if [ "$(basename -- "$baseline")" = erp ] && [ -x "$(dirname -- "$baseline")/erp-sim" ]; then
    baseline=$(dirname -- "$baseline")/erp-sim
  fi
  if [ ! -x "$baseline" ]; then
    echo "cosim_bench.sh: BASELINE '$BASELINE' is not an executable" >&2
    exit 2
  fi
  binaries=("$baseline" build/release/app/erp-sim)
fi
[ -x build/release/app/erp ] || bash scripts/build.sh release
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ "$instructions" = 1 ]; then
  # Highway times itself with RDTSCP as it loads, which valgrind may not decode on this host.
  c++ -std=c++17 -O2 -shared -fPIC -o "$work/hwy_timer_stub.so" scripts/hwy_timer_stub.cpp
fi
# All copies exist at once, so that none reuses the pages another one has just freed.
for b in "${!binaries[@]}"; do
  for run in $(seq "$runs"); do cp -- "${binaries[$b]}" "$work/erp-sim-$b-$run"; done
done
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
    print(f"    {name:<14} {s['cycles']:>10,} cycles "
          f"{s['cycles_per_second'] / 1e6:6.2f} M cycles/s")
PY
done
for pes in ${PES:-1 2 4}; do
  for run in $(seq "$runs"); do
    for b in "${!binaries[@]}"; do
      ./build/release/app/erp bench --volume-size 128 --methods fixed-er --threads 1 --repeat 3 \
        --json "$work/h$b-$run.json" >/dev/null 2>&1
      # shellcheck disable=SC2086
      "$work/erp-sim-$b-$run" cosim --rtl array $scene --pes "$pes" \
        --report "$work/a$b-$run.json" --out "$work/a.png" 2>/dev/null
    done
  done
  python3 - "$work" "$pes" "$runs" "${binaries[@]}" <<'PY'
import json, statistics, sys
work, pes, runs, binaries = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
medians = []
for b, binary in enumerate(binaries):
    reports = [json.load(open(f"{work}/a{b}-{run}.json")) for run in range(1, runs + 1)]
    speeds = [r["rtl"]["cycles_per_second"] / 1e6 for r in reports]
    host = [json.load(open(f"{work}/h{b}-{run}.json"))["results"][0]["ns_per_sample"]
            for run in range(1, runs + 1)]
    r, a = reports[0], reports[0]["rtl"]
    medians.append(statistics.median(speeds))
    name = f" ({binary})" if len(binaries) > 1 else ""
    print(f"array, {pes} PE(s){name}: frame {r['frame']['cycles']:,} cycles; "
          f"{a['cycles_clocked']:,} clocked; M cycles/s per run (host reference, ns a sample) "
          f"{', '.join(f'{v:.2f} ({h:.2f})' for v, h in zip(speeds, host))}: "
          f"median {medians[-1]:.2f} ({statistics.median(host):.2f})")
if len(binaries) > 1:
    print(f"array, {pes} PE(s): this build / baseline {medians[1] / medians[0]:.3f}")
PY
  [ "$instructions" = 1 ] || continue
  counted=1
  for b in "${!binaries[@]}"; do
    # shellcheck disable=SC2086
    if ! LD_PRELOAD="$work/hwy_timer_stub.so" valgrind --tool=callgrind --collect-atstart=no --toggle-collect="Vsc_pe_array_p$pes::eval*" \
      --callgrind-out-file="$work/i$b.out" "$work/erp-sim-$b-1" cosim --rtl array $scene \
      --pes "$pes" --report "$work/i$b.json" --out "$work/a.png" >/dev/null 2>"$work/valgrind.txt"; then
      # Some hosts' instructions are beyond valgrind (RDTSCP, say): say so and go on.
      echo "array: callgrind could not run here ($(grep -m1 -E 'unhandled|Illegal|error' \
        "$work/valgrind.txt" || tail -1 "$work/valgrind.txt")); no instruction counts"
      counted=0 instructions=0
      break
    fi
  done
  [ "$counted" = 1 ] || continue
  python3 - "$work" "$pes" "${binaries[@]}" <<'PY'
import json, sys
work, pes, binaries = sys.argv[1], sys.argv[2], sys.argv[3:]
counts = []
for b, binary in enumerate(binaries):
    totals = [line for line in open(f"{work}/i{b}.out") if line.startswith("totals:")]
    clocked = json.load(open(f"{work}/i{b}.json"))["rtl"]["cycles_clocked"]
    if not totals or int(totals[0].split()[1]) == 0:  # the toggle named no function it ran
        sys.exit(f"cosim_bench.sh: callgrind counted nothing in Vsc_pe_array_p{pes}::eval "
                 f"({binary})")
    counts.append(int(totals[0].split()[1]) / clocked)
    name = f" ({binary})" if len(binaries) > 1 else ""
    print(f"array, {pes} PE(s){name}: {counts[-1]:,.0f} instructions a clock in the model "
          f"(callgrind, {clocked:,} clocks)")
if len(binaries) > 1:
    print(f"array, {pes} PE(s): instructions, this build / baseline {counts[1] / counts[0]:.4f}")
PY
done
if [ "${SYNTH:-1}" != 0 ]; then
  bash scripts/synth_array.sh
fi
