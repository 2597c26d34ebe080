#!/usr/bin/env bash
# erp estimate's distributed sweeps, on a one-node Slurm cluster this test starts itself
# (scripts/slurm_local.sh, on its own ports and folder) and stops at the end, pass or fail:
# - a six-point sweep (P x alpha_bits, --units compositor, 32^3) through Slurm, and as --jobs 2
#   local processes, gives the local sweep's JSON (less the synthesis' wall times and cache flags)
#   and its CSV byte for byte, each from its own empty synthesis cache;
# - two array tasks racing for one unit in an empty cache: one synthesis, the other waits and
#   reads it (the same area);
# - a point made to fail (its result path is a folder) is named with its exit status and log,
#   the other five are gathered, and --resume runs just that one;
# - --no-wait returns once submitted, and --gather collects the sweep later;
# - no Slurm on the PATH, or no controller answering: one line, exit 2, no file.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"
root=$(cd "$here/.." && pwd)

export ERP_SLURM_DIR="$work/slurm" ERP_SLURM_PORT=17817
export SLURM_CONF="$ERP_SLURM_DIR/slurm.conf"
trap 'bash "$root/scripts/slurm_local.sh" stop >/dev/null 2>&1; rm -rf "$work"' EXIT
if ! bash "$root/scripts/slurm_local.sh" start >"$work/cluster.log" 2>&1; then
  echo "FAIL the one-node Slurm cluster did not start:"
  sed 's/^/    | /' "$work/cluster.log"
  exit 1
fi
echo "ok   one-node cluster up"

cd "$work" || exit 1
sweep=(--volume-size 32 --units compositor --sweep pes=1,2,4 alpha_bits=8,12)

# same_report NAME A B: two reports equal once wall times and cache flags are set aside.
same_report() {
  check "$1" python3 - "$2" "$3" <<'PY'
import json, sys
def norm(o):
    if isinstance(o, dict):
        return {k: norm(v) for k, v in o.items() if k not in ("cached", "synthesis_seconds")}
    if isinstance(o, list):
        return [norm(v) for v in o]
    return o
a, b = (json.load(open(f)) for f in sys.argv[1:3])
sys.exit(0 if norm(a) == norm(b) and len(a["points"]) == 6 else 1)
PY
}
# syntheses FILE: the points whose compositor was synthesised, not read from the cache.
syntheses() {
  python3 -c "import json, sys; print(sum(not p['area']['kernels']['compositor']['cached']
    for p in json.load(open(sys.argv[1]))['points']))" "$1"
}

run_ok "local sweep" "$erp" estimate "${sweep[@]}" --cache-dir cache-local --out local.json \
  --csv local.csv

if run_ok "Slurm sweep" "$erp" estimate "${sweep[@]}" --cache-dir cache-slurm --slurm --cpus 1 \
  --partition erp --time 10:00 --mem 512M --slurm-arg=--nice=5 --poll 0.5 --out slurm.json \
  --csv slurm.csv; then
  job=$(grep -oE "submitted Slurm job [0-9]+" "$work/run.stderr" | grep -oE "[0-9]+$")
  same "Slurm: sbatch got the partition, time, memory, CPUs and the free argument" \
    "$(scontrol show job "${job}_1" 2>/dev/null | grep -oE "(Partition|TimeLimit|MinMemoryNode|NumCPUs|Nice)=[^ ]+" | sort | tr '\n' ' ')" \
    "MinMemoryNode=512M Nice=5 NumCPUs=1 Partition=erp TimeLimit=00:10:00 "
  same_report "Slurm: the local sweep's report" local.json slurm.json
  check "Slurm: the local sweep's CSV" cmp -s local.csv slurm.csv
  check "Slurm: progress on stderr" grep -q "sweep: 6 done, 0 failed, 0 running, 0 pending of 6" \
    "$work/run.stderr"
  same "Slurm: one synthesis for each of the two compositors" "$(syntheses slurm.json)" 2
  check "Slurm: a report per point" test -s slurm.sweep/points/0006.json
fi

if run_ok "--jobs 2 sweep" "$erp" estimate "${sweep[@]}" --cache-dir cache-jobs --jobs 2 \
  --out jobs.json --csv jobs.csv; then
  same_report "--jobs 2: the local sweep's report" local.json jobs.json
  check "--jobs 2: the local sweep's CSV" cmp -s local.csv jobs.csv
  same "--jobs 2: one synthesis for each of the two compositors" "$(syntheses jobs.json)" 2
fi

# Two tasks at once on the node's two CPUs, one unit, an empty cache.
if run_ok "two tasks racing for one unit" "$erp" estimate --volume-size 32 --units compositor \
  --cache-dir cache-race --sweep pes=1,2 --slurm --cpus 1 --poll 0.5 --out race.json; then
  check "race: one synthesised, the other read it; the same area" python3 -c "
import json
c = [p['area']['kernels']['compositor'] for p in json.load(open('race.json'))['points']]
raise SystemExit(0 if sorted(x['cached'] for x in c) == [False, True]
                 and c[0]['logic_um2'] == c[1]['logic_um2'] > 0 else 1)"
  check "race: the second waited for the first" grep -q "waiting for another process's synthesis" \
    race.sweep/points/0001.log race.sweep/points/0002.log
fi

# Point 4 (pes=2, alpha_bits=12) cannot write its result: a folder stands in its place.
mkdir -p fail.sweep/points/0004.json && touch fail.sweep/points/0004.json/keep
"$erp" estimate "${sweep[@]}" --cache-dir cache-fail --slurm --poll 0.5 --sweep-dir fail.sweep \
  --out fail.json --csv fail.csv 2>fail.err
same "failed point: exit status 1" "$?" 1
check "failed point: named with its design point, exit status and log" grep -qE \
  "failed point 4 \(pes=2, alpha_bits=12\): exit status 2: .*; log .*fail.sweep/points/0004.log" \
  fail.err
check "failed point: marked in the report, the other five gathered" python3 -c "
import json
p = json.load(open('fail.json'))['points']
f = p[3]['failed']
raise SystemExit(0 if f['exit_status'] == 2 and f['point'] == 4 and p[3]['design']['pes'] == 2
                 and all('frame' in q for i, q in enumerate(p) if i != 3) else 1)"
same "failed point: its CSV row says so" "$(sed -n 5p fail.csv | awk -F, '{ print $4, $8, $NF }')" \
  "2 12 failed"
same "failed point: the others' rows are the local ones" "$(sed 5d fail.csv)" "$(sed 5d local.csv)"
rm -rf fail.sweep/points/0004.json
if run_ok "--resume" "$erp" estimate --resume fail.sweep --poll 0.5; then
  check "--resume: only the failed point ran again" grep -q "resuming .*: 1 of 6 points to run" \
    "$work/run.stderr"
  check "--resume: one array task" grep -q "submitted Slurm job [0-9]*, 1 array task" \
    "$work/run.stderr"
  same_report "--resume: now the local sweep's report" local.json fail.json
  check "--resume: now the local sweep's CSV" cmp -s local.csv fail.csv
fi

# --no-wait, then --gather: refused while tasks are queued or running, complete after.
if run_ok "--no-wait" "$erp" estimate "${sweep[@]}" --cache-dir cache-slurm --slurm --no-wait \
  --out later.json --csv later.csv; then
  check "--no-wait: no report yet" test ! -e later.json
  gathered=1
  for _ in $(seq 240); do
    if "$erp" estimate --gather later.sweep 2>gather.err; then
      gathered=0
      break
    fi
    grep -qE "no result yet|failed" gather.err || break
    sleep 0.5
  done
  same "--gather: exit 0 once the job ended" "$gathered" 0
  same_report "--gather: the local sweep's report" local.json later.json
  check "--gather: the local sweep's CSV" cmp -s local.csv later.csv
fi

# No Slurm, no controller: one line, exit 2, no file, bounded.
mkdir -p empty
PATH="$work/empty" "$erp" estimate --volume-size 32 --units none --sweep pes=1,2 --slurm \
  --out none.json >/dev/null 2>none.err
same "no sbatch on the PATH: exit 2" "$?" 2
same "no sbatch on the PATH: one line naming it" "$(wc -l <none.err) $(grep -c sbatch none.err)" \
  "1 1"
check "no sbatch on the PATH: no file" test ! -e none.json -a ! -e none.sweep
bash "$root/scripts/slurm_local.sh" stop >/dev/null
start=$(date +%s)
"$erp" estimate --volume-size 32 --units none --sweep pes=1,2 --slurm --out down.json \
  >/dev/null 2>down.err
same "no controller: exit 2" "$?" 2
same "no controller: one line from sbatch" "$(wc -l <down.err) $(grep -c "sbatch failed" down.err)" \
  "1 1"
check "no controller: no file" test ! -e down.json -a ! -e down.sweep
check "no controller: within 90 s" test $(($(date +%s) - start)) -le 90

finish
