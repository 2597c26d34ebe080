# Shared by the CLI test scripts: a scratch folder removed on exit, `check NAME COMMAND...`
# counting passes and failures, and the closing "N passed, N failed" line.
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

finish() {
  echo "$((cases - failures)) passed, $failures failed"
  [ "$failures" -eq 0 ]
}
