#!/usr/bin/env bash
# Fuzzes the front end for SECONDS, then the object-file reader for
# SECONDS/4, with libFuzzer, in a clang build with AddressSanitizer and
# UndefinedBehaviorSanitizer (build-fuzz).
#
#   scripts/fuzz.sh SECONDS
#
# The corpora grow in fuzz/corpus/{frontend,object} (git-ignored) and are
# reused by the next run. Crashing inputs land in fuzz/crashers/ as libFuzzer
# names them (crash-<sha1>, timeout-..., oom-...; git-ignored until renamed
# after triage); the script exits non-zero when either fuzzer found one.
# Set JOBS to build with more than one job.
set -euo pipefail

seconds=${1:?usage: scripts/fuzz.sh SECONDS}
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-fuzz
shared=$root/../shared
fuzz=$root/fuzz

# The libraries need the sanitizers and the coverage instrumentation too, so
# the flags go to the whole build; the fuzz targets add libFuzzer's main.
# UBSan would only print and carry on: make it abort, for the fuzzer to see.
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fsanitize=fuzzer-no-link"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DSHEEN_FUZZ=ON -DSHEEN_WERROR=OFF \
    "-DCMAKE_C_FLAGS=$sanitize" "-DCMAKE_CXX_FLAGS=$sanitize"
# stdlib_shaders: the standard shaders' objects, as seeds for object_fuzz.
# slc is instrumented too; leaks at its exit are not what this run looks for.
ASAN_OPTIONS=detect_leaks=0 cmake --build "$build" -j "${JOBS:-1}" --target frontend_fuzz object_fuzz stdlib_shaders

# libFuzzer reads every file of a seed directory, so gather just the shaders
# (and headers) and objects, named by origin so that equal names don't clash.
seeds=$build/seeds
rm -rf "$seeds"
mkdir -p "$seeds/frontend" "$seeds/object" "$fuzz/corpus/frontend" "$fuzz/corpus/object" "$fuzz/crashers"
copy_seeds() {  # copy_seeds DEST PREFIX FILE...
    local dest=$1 prefix=$2 f
    shift 2
    for f in "$@"; do
        [[ -f $f ]] && cp "$f" "$dest/$prefix-$(basename "$f")"
    done
    return 0
}
shopt -s nullglob
copy_seeds "$seeds/frontend" seed "$fuzz"/corpus-seed/*.sl
copy_seeds "$seeds/frontend" shared "$shared"/seed-shaders/*.sl "$shared"/seed-shaders/*.h
copy_seeds "$seeds/frontend" stdlib "$root"/stdlib/*.sl
copy_seeds "$seeds/object" seed "$fuzz"/corpus-seed/*.object
copy_seeds "$seeds/object" stdlib "$build"/shaders/*.slo

export UBSAN_OPTIONS=print_stacktrace=1
# In fork mode a crash ends only the job that found it: without it, one
# known bug (or a seed that trips one) would end every session in its first
# second. Running an artifact (build-fuzz/bin/frontend_fuzz FILE) shows its stack.
options=(-max_len=4096 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$fuzz/crashers/"
         -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
# Fork mode exits 0 even after ignored crashes, so look for new artifacts.
started=$(mktemp)
trap 'rm -f "$started"' EXIT
"$build/bin/frontend_fuzz" "${options[@]}" -max_total_time="$seconds" -dict="$fuzz/rsl.dict" \
    "$fuzz/corpus/frontend" "$seeds/frontend" || true
"$build/bin/object_fuzz" "${options[@]}" -max_total_time=$((seconds / 4 > 0 ? seconds / 4 : 1)) \
    -dict="$fuzz/object.dict" "$fuzz/corpus/object" "$seeds/object" || true
found=$(find "$fuzz/crashers" -maxdepth 1 -type f -newer "$started")
if [[ -n $found ]]; then
    echo "fuzz.sh: the fuzzers found bugs; reproduce one with build-fuzz/bin/frontend_fuzz FILE (or object_fuzz):" >&2
    echo "$found" >&2
    exit 1
fi
