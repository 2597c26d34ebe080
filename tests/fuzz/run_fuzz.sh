#!/usr/bin/env bash
# One libFuzzer harness as a test: replays every input that once failed (regressions/NAME/),
# seeds a corpus from the files fuzz_seeds writes, fuzzes for ERP_FUZZ_SECONDS (30), and fails
# on a crash, a leak, an input slower than 2 s or an allocation over 1 GiB. Prints executions
# per second and the coverage reached.
# Usage: run_fuzz.sh HARNESS FUZZ_SEEDS NAME SOURCE_DIR
set -u
harness=$1 seeds=$2 name=$3 source=$4
seconds=${ERP_FUZZ_SECONDS:-30}
# A fixed mutation seed (ERP_SEED overrides; "random" lets libFuzzer draw one), so a run is the
# same sequence of inputs every time, however many fit in the time.
seed=${ERP_SEED:-1}
[ "$seed" = random ] && seed=0
limits=(-timeout=2 -malloc_limit_mb=1024 -rss_limit_mb=2048)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Full malloc stacks, so the suppressions (lsan.supp: leaks inside teem's own parser) match by
# the teem function that lost the block and nothing of erp's is hidden.
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0:fast_unwind_on_malloc=0
export LSAN_OPTIONS=suppressions=$source/tests/fuzz/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1

regressions="$source/tests/fuzz/regressions/$name"
shopt -s nullglob
replay=("$regressions"/*)
if [ ${#replay[@]} -gt 0 ]; then
  if ! "$harness" "${limits[@]}" "${replay[@]}" >"$work/replay.log" 2>&1; then
    echo "FAIL $name: a regression input fails again"
    tail -n 30 "$work/replay.log"
    exit 1
  fi
  echo "ok   $name: ${#replay[@]} regression input(s) replayed"
fi

"$seeds" "$work/seeds" "$source" || { echo "FAIL $name: could not write the seeds"; exit 1; }
mkdir -p "$work/corpus"
"$harness" "${limits[@]}" -seed="$seed" -max_total_time="$seconds" -print_final_stats=1 \
  -artifact_prefix="$work/" "$work/corpus" "$work/seeds/$name" >"$work/fuzz.log" 2>&1
status=$?
done_line=$(grep -E "^#[0-9]+[[:space:]]+DONE" "$work/fuzz.log" | tail -n 1)
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/fuzz.log")
rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/fuzz.log")
cov=$(echo "$done_line" | grep -oE "cov: [0-9]+" | grep -oE "[0-9]+")
features=$(echo "$done_line" | grep -oE "ft: [0-9]+" | grep -oE "[0-9]+")
corpus=$(echo "$done_line" | grep -oE "corp: [0-9]+" | grep -oE "[0-9]+")
if [ "$status" -ne 0 ] || [ -z "$done_line" ]; then
  echo "FAIL $name: libFuzzer exit status $status"
  grep -E "ERROR|SUMMARY|==[0-9]+==|runtime error|timeout|out-of-memory|malloc" "$work/fuzz.log" | head -n 20
  for artifact in "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-* "$work"/slow-unit-*; do
    mkdir -p "$regressions"
    cp "$artifact" "$regressions/"
    echo "     failing input kept as $regressions/$(basename "$artifact") (commit it with the fix)"
  done
  exit 1
fi
used_seed=$(sed -n 's/^INFO: Seed: *//p' "$work/fuzz.log" | head -n 1)
echo "ok   $name: seed ${used_seed:-?}, ${runs:-?} runs in ${seconds} s, ${rate:-?} exec/s, coverage ${cov:-?} edges, ${features:-?} features, corpus ${corpus:-?}"
