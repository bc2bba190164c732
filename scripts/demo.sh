#!/usr/bin/env bash
# The demo until the renderer exists: compile every standard shader, then
# show what sltell says about one of them.
set -euo pipefail
build=${1:-build}
bin="$build/bin"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "== compiling the standard shaders with slc"
start=$(date +%s%N)
(cd "$out" && "$OLDPWD/$bin/slc" "$OLDPWD"/stdlib/*.sl)
end=$(date +%s%N)
ls "$out"
echo "compiled $(ls "$out" | wc -l) shaders in $(( (end - start) / 1000000 )) ms"
echo
echo "== sltell plastic"
"$bin/sltell" "$out/plastic.slo"
echo
echo "== sltell --json spotlight"
"$bin/sltell" --json "$out/spotlight.slo"
