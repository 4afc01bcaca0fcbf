#!/usr/bin/env bash
# cmake --install into a fresh prefix, then the installed mesen from another folder, with the
# build folder out of its sight: it finds its assets and its simulated runtime beside itself.
# Usage: installed_runs.sh BUILD_DIR SCRATCH_DIR
set -euo pipefail
build=$1 scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch/elsewhere"
prefix=$scratch/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
cd "$scratch/elsewhere"
fail() { echo "FAILED: $*"; exit 1; }
[[ -x $prefix/bin/mesen ]] || fail "no $prefix/bin/mesen"
[[ -f $prefix/share/mesen/assets/set/studio.glb && -f $prefix/share/mesen/assets/conversation/two_mics.flac ]] ||
  fail "the assets are not in $prefix/share/mesen/assets"
manifest=$("$prefix/bin/mesen" sim-runtime --print-manifest)
[[ $manifest == "$prefix/share/mesen/simxr/mesen_simxr.json" ]] || fail "the manifest is '$manifest', not the installed one"
grep -q '"library_path": "../../../lib/mesen/' "$manifest" || fail "the installed manifest names its library by an absolute path"
# The default set, avatars and conversation are the installed ones.
help=$("$prefix/bin/mesen" render --help)
grep -qF "$prefix/share/mesen/assets/set/studio.glb" <<<"$help" || fail "render's default set is not the installed one"
"$prefix/bin/mesen" render --time 2 --size 64x36 --out "$scratch/elsewhere/still.png" >/dev/null
[[ -s still.png ]] || fail "render wrote nothing"
# A performer on the installed runtime (the loader reads the installed manifest).
output=$(XR_RUNTIME_JSON=$manifest "$prefix/bin/mesen" participant --solo --frames 5 --resolution-scale 0.1 2>&1) ||
  fail "participant on the installed runtime: $output"
grep -q "frames: 4 drawn of 5" <<<"$output" || fail "participant drew: $output"
# Speech from the installed espeak helper (PREFIX/lib/mesen/mesen-espeak).
[[ -x $prefix/lib/mesen/mesen-espeak ]] || fail "no $prefix/lib/mesen/mesen-espeak"
"$prefix/bin/mesen" make-conversation --out-audio talk.flac --out-labels talk.rttm --minutes 0.1 --seed 2 >/dev/null 2>&1 ||
  fail "make-conversation with the installed helper"
[[ -s talk.flac ]] || fail "make-conversation wrote nothing"
echo "the installed mesen ran from $PWD: render, sim-runtime, participant, make-conversation"
