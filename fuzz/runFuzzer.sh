#!/usr/bin/env bash
# runFuzzer.sh FUZZER TARGET SECONDS: runs one libFuzzer target for SECONDS
# from its seeds and regression inputs; exit 1 (and the input's path) on a
# crash, a sanitizer report, a leak, a timeout or an out-of-memory.
set -euo pipefail
fuzzer=$1 target=$2 seconds=$3
here=$(cd "$(dirname "$0")" && pwd)
work=$(pwd)/corpus/$target
artifacts=$(pwd)/artifacts
mkdir -p "$work" "$artifacts"
seeds=("$here/seeds/$target")
[ -d "$here/regressions/$target" ] && seeds+=("$here/regressions/$target")
if [ "$target" = dictionary ]; then
    # Every dictionary of the tutorials is a seed.
    tut="$work.tutorials"
    mkdir -p "$tut"
    find "$here/../tutorials" -path '*/system/*' -o -path '*/constant/*' | while read -r f; do
        [ -f "$f" ] && cp "$f" "$tut/$(echo "${f#"$here/../tutorials/"}" | tr / _)"
    done
    seeds+=("$tut")
fi
echo "fuzzing $target for $seconds s (seeds: ${seeds[*]})"
# A fixed seed (FUZZ_SEED, default 1) makes a run repeat its inputs: CI fails
# on a finding of the code, not on a lucky draw. FUZZ_SEED=0 draws one.
exec "$fuzzer" "$work" "${seeds[@]}" -seed="${FUZZ_SEED:-1}" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/$target-"
