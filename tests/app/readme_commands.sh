#!/usr/bin/env bash
# Runs every command line of the README's fenced blocks that starts with `build/mesen` or `./dev`
# (a `$ ` prompt allowed), so the README cannot drift from the program:
#   - long work is shortened (--minutes 0.1, --size 64x36, render-bench --frames 1, --seconds 1, demo always) and outputs go to
#     a scratch folder, never over the repository's files (a later command reads them there);
#   - a command shown as a transcript (`$ command` then its output) must print every line shown
#     (but "..."), and must fail if what it shows is a `mesen:` error; any other must succeed;
#   - `./dev demo ARGS` runs what dev would run (tools/demo-command); `./dev test` is not run here:
#     it is the command CI runs, and would run these tests inside themselves.
# Usage: readme_commands.sh README.md BUILD_DIR SCRATCH_DIR  (from the repository's root)
set -uo pipefail
readme=$1 build=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
failures=0 ran=0

# Records "command<TAB>expected line 1<TAB>…" per command, from the fenced blocks.
mapfile -t records < <(awk '
  /^```/ { if (fenced && cmd != "") print cmd expect; fenced = !fenced; cmd = ""; expect = ""; next }
  !fenced { next }
  /^(\$ )?(build\/mesen|\.\/dev)/ {
    if (cmd != "") print cmd expect
    line = $0; transcript = sub(/^\$ /, "", line)
    sub(/[ \t]+#.*$/, "", line)
    cmd = line; expect = ""; in_transcript = transcript; next
  }
  in_transcript && cmd != "" { expect = expect "\t" $0 }
' "$readme")

shorten() {  # the command's words, shortened and with outputs moved to the scratch folder
  local -a words out=()
  read -r -a words <<<"$1"
  local i=0 bench=0 frames=0 demo=0 seconds=0 out_given=0
  for w in "${words[@]}"; do
    [[ $w == render-bench ]] && bench=1; [[ $w == --frames ]] && frames=1
    [[ $w == demo ]] && demo=1; [[ $w == --seconds ]] && seconds=1; [[ $w == --out ]] && out_given=1
  done
  while ((i < ${#words[@]})); do
    local w=${words[i]}
    case $w in
      --minutes) out+=(--minutes 0.1); i=$((i + 2)); continue ;;
      --size) out+=(--size 64x36); i=$((i + 2)); continue ;;
      --frames) out+=(--frames 1); i=$((i + 2)); continue ;;
      --seconds) out+=(--seconds 1); i=$((i + 2)); continue ;;
      --out|--out-audio|--out-labels|--dry-dir) out+=("$w" "$scratch/$(basename "${words[i + 1]}")"); i=$((i + 2)); continue ;;
      build/mesen) out+=("$build/mesen") ;;
      # A file an earlier command wrote (to the scratch folder) and this one reads.
      *) if [[ $w == *.* && $w != -* && ! -e $w && -e $scratch/$(basename "$w") ]]; then out+=("$scratch/$(basename "$w")"); else out+=("$w"); fi ;;
    esac
    i=$((i + 1))
  done
  ((bench && !frames)) && out+=(--frames 1)
  ((demo && !seconds)) && out+=(--seconds 1)
  ((demo && !out_given)) && out+=(--out "$scratch/demo")
  printf '%s\n' "${out[@]}"
}

for record in "${records[@]}"; do
  IFS=$'\t' read -r -a parts <<<"$record"
  command=${parts[0]}
  expected=("${parts[@]:1}")
  if [[ $command == "./dev test"* ]]; then
    echo "not run here: $command (CI runs it: .ci/run)"
    continue
  fi
  if [[ $command == "./dev demo"* ]]; then
    mapfile -t demo < <(tools/demo-command ${command#./dev demo})
    command="${demo[*]}"
  fi
  mapfile -t argv < <(shorten "$command")
  output=$(timeout 600 "${argv[@]}" 2>&1)
  rc=$?
  ran=$((ran + 1))
  wants_failure=0
  for line in "${expected[@]}"; do [[ $line == mesen:* ]] && wants_failure=1; done
  if ((wants_failure ? rc == 0 || rc > 125 : rc != 0)); then
    echo "FAILED (exit $rc): ${argv[*]}"; echo "$output" | head -20; failures=$((failures + 1)); continue
  fi
  for line in "${expected[@]}"; do
    [[ -z $line || $line == "..." ]] && continue
    if ! grep -qxF -- "$line" <<<"$output"; then
      echo "DRIFT: ${argv[*]}"; echo "  the README shows: $line"; echo "  it printed:"; echo "$output" | head -20 | sed 's/^/    /'
      failures=$((failures + 1))
    fi
  done
  echo "ok (exit $rc): ${argv[*]}"
done
echo "$ran README commands run, $failures failed"
((ran > 0 && failures == 0))
