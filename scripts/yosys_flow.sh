# shellcheck shell=bash
# Sourced by the netlist scripts: one design through the memory kernels' Yosys flow
# (constraints/yosys/synth_memories.ys.in: memories kept as $mem cells, the rest generic gates,
# one ABC pass), with chosen parameters, as <top>_netlist.
# synth_memories_flow TOP "CHPARAM ARGS" "SOURCES" "EXTRA READ LINE" NETLIST STAT LOG
# writes NETLIST (through NETLIST.tmp, so that a failed run leaves none), STAT and LOG, and
# prints the cells and the seconds it took on stderr.
synth_memories_flow() {
  local top=$1 params=$2 sources=$3 extra=$4 netlist=$5 stat=$6 log=$7
  local script=${netlist%.v}.ys
  sed -e "s#@PACKAGE@ @SOURCE@#$sources${extra:+\\n$extra}#" \
      -e "s#^hierarchy -top @KERNEL@#chparam $params $top\nhierarchy -top $top#" \
      -e "s#^rename @KERNEL@ @KERNEL@_netlist#rename -top ${top}_netlist#" \
      -e "s#@STAT@#$stat#" -e "s#@NETLIST@#$netlist.tmp#" \
      constraints/yosys/synth_memories.ys.in > "$script"
  local start=$SECONDS
  yosys -q -l "$log" -s "$script" > /dev/null 2>&1 ||
    { echo "yosys failed on $top: see $log" >&2; return 1; }
  mv "$netlist.tmp" "$netlist"
  echo "synthesised $top: $(awk '/Number of cells:/ {print $4; exit}' "$stat") cells in" \
    "$((SECONDS - start)) s" >&2
}
