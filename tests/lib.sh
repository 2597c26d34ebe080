# Shared by the CLI test scripts: a scratch folder removed on exit, `check NAME COMMAND...`
# counting passes and failures, `run_ok` for commands that must succeed, `same` for values
# that must be present and equal, image and JSON checks, `expect_error` for refused input,
# and the closing "N passed, N failed" line.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
cases=0
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

check() {
  local name=$1
  shift
  cases=$((cases + 1))
  if "$@"; then
    echo "ok   $name"
  else
    echo "FAIL $name"
    failures=$((failures + 1))
  fi
}

# run_ok NAME COMMAND...: the command must exit 0; its stderr goes to $work/log and, on a
# failure, its last lines are shown. Returns the command's status, so a caller can skip the
# checks of a run that did not happen (they would fail anyway).
run_ok() {
  local name=$1
  shift
  cases=$((cases + 1))
  local err="$work/run.stderr"
  "$@" 2>"$err"
  local status=$?
  cat "$err" >>"$work/log"
  if [ "$status" -ne 0 ]; then
    echo "FAIL $name: exit status $status"
    tail -n 3 "$err" | sed 's/^/    | /'
    failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
  return "$status"
}

# same NAME A B: A and B are both non-empty and equal (a missing value never matches).
same() {
  local name=$1 a=$2 b=$3
  cases=$((cases + 1))
  if [ -n "$a" ] && [ -n "$b" ] && [ "$a" = "$b" ]; then
    echo "ok   $name"
  else
    echo "FAIL $name: '${a}' vs '${b}'"
    failures=$((failures + 1))
  fi
}

# json FILE PATH: the value at a dotted PATH (list indices as numbers) of a JSON file, printed
# as JSON for objects and lists, as text otherwise; nothing (and status 1) when missing.
json() { python3 "$here/json_get.py" "$@"; }

# The content hash of a golden, sim or cosim frame ("" when the file or key is missing).
hash_of() { json "$1" content_hash.baseplane_fnv1a64 2>/dev/null; }

# image_is W H FILE: the image has that size and is not one constant colour.
image_is() {
  local w=$1 h=$2 file=$3
  oiiotool --info "$file" 2>/dev/null | grep -qE ":[[:space:]]+$w x[[:space:]]+$h," &&
    oiiotool "$file" --printstats 2>/dev/null | grep -q "Constant: No"
}

# expect_error NAME PATTERN ARGS...: `erp ARGS` must exit 2 with one stderr line matching the
# grep -E PATTERN, and leave nothing in $work/out (point outputs there).
expect_error() {
  local name=$1 pattern=$2
  shift 2
  cases=$((cases + 1))
  local out="$work/out" err="$work/stderr"
  rm -rf "$out" && mkdir -p "$out"
  "$erp" "$@" >/dev/null 2>"$err" </dev/null
  local status=$?
  local lines
  lines=$(wc -l <"$err")
  local left
  left=$(ls -A "$out")
  if [ "$status" -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -qE "^erp: error: .*($pattern)" "$err" ||
    [ -n "$left" ]; then
    echo "FAIL $name: status $status, $lines stderr line(s), files left: '${left}'"
    sed 's/^/    | /' "$err"
    failures=$((failures + 1))
  else
    echo "ok   $name: $(cat "$err")"
  fi
}

# page_screenshot NAME PAGE: headless Chromium draws the page; a blank or failed page gives a
# screenshot of one colour.
page_screenshot() {
  local name=$1 page=$2
  if ! command -v chromium >/dev/null; then
    echo "FAIL $name: chromium missing: install Debian's chromium (scripts/setup.sh does)"
    cases=$((cases + 1))
    failures=$((failures + 1))
    return
  fi
  run_ok "$name: headless Chromium screenshot" timeout 120 chromium --headless --no-sandbox \
    --disable-gpu --hide-scrollbars --window-size=1200,2400 --screenshot="$work/shot.png" \
    "file://$page" || return
  check "$name: the screenshot is not blank" python3 -c "
import subprocess, sys
out = subprocess.run(['oiiotool', '--stats', sys.argv[1]], capture_output=True, text=True).stdout
dev = [float(x) for x in out.split('Stats StdDev:')[1].split('(')[0].split()]
assert max(dev) > 10, dev  # of 255
" "$work/shot.png"
}

# cycles_agree NAME RTL_JSON SIM_JSON FRAME_PCT SLICE_PCT: erp sim's report (SIM_JSON) within
# FRAME_PCT% of the RTL array's frame cycles (RTL_JSON), and its median slice
# (frame.slice_end_cycles) within SLICE_PCT% of the RTL's time for it.
cycles_agree() {
  local name=$1 rtl=$2 sim=$3 frame_pct=$4 slice_pct=$5
  check "$name: erp sim within $frame_pct% of the RTL's frame cycles, $slice_pct% the median slice" \
    python3 -c "
import json, statistics, sys
rtl = json.load(open(sys.argv[1]))['frame']
tlm = json.load(open(sys.argv[2]))['frame']
def times(ends):
    return [e - (ends[k - 1] if k else 0) for k, e in enumerate(ends)]
a, b = times(rtl['slice_end_cycles']), times(tlm['slice_end_cycles'])
ok = len(a) == len(b) > 0 and min(a) > 0 and min(b) > 0
median = statistics.median(abs(y - x) / x for x, y in zip(a, b)) if ok else 1
frame = tlm['cycles'] / rtl['cycles'] - 1
print(f'     RTL {rtl[\"cycles\"]}, TLM {tlm[\"cycles\"]} ({100 * frame:+.2f}%), {len(a)} slices, '
      f'median slice {100 * median:.2f}% apart')
sys.exit(0 if ok and abs(frame) <= $frame_pct / 100 and median <= $slice_pct / 100 else 1)" \
    "$rtl" "$sim"
}

finish() {
  echo "$((cases - failures)) passed, $failures failed"
  [ "$failures" -eq 0 ] && [ "$cases" -gt 0 ]
}
