#!/usr/bin/env bash
# Ctrl-C in the middle of a long gaze-sim --out: the process ends by the signal, and neither a
# .partial trace nor a trace cut short is left in the folder.
# Usage: interrupt_leaves_no_partial.sh MESEN SCRATCH_DIR
set -uo pipefail
mesen=$1 dir=$2
rm -rf "$dir" && mkdir -p "$dir"
"$mesen" gaze-sim --minutes 600 --preset paper --quiet --out "$dir" > "$dir.log" 2>&1 &
pid=$!
# Wait (up to 60 s) for the trace to be under way: the partial file holds rows.
for _ in $(seq 600); do
  [[ -s $dir/trace_paper.csv.partial ]] && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.1
done
if [[ ! -s $dir/trace_paper.csv.partial ]]; then echo "the trace never started"; cat "$dir.log"; kill $pid 2>/dev/null; exit 1; fi
kill -INT $pid
wait $pid
rc=$?
left=$(ls -A "$dir")
echo "exit $rc; left in the folder: '${left}'"
[[ $rc -eq 130 && -z $left ]]
