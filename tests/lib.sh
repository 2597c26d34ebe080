# Shared by the CLI test scripts: a scratch folder removed on exit, `check NAME COMMAND...`
# counting passes and failures, `expect_error` for refused input, and the closing
# "N passed, N failed" line.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
cases=0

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

finish() {
  echo "$((cases - failures)) passed, $failures failed"
  [ "$failures" -eq 0 ]
}
