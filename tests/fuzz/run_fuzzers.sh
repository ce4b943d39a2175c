#!/usr/bin/env bash
# Runs the libFuzzer targets, each for SECONDS, seeded from the bad-input corpus (its fixtures
# and the inputs of its reader cases). New inputs the fuzzers find are kept in WORK/found/,
# crashes in WORK/crashes/; any finding fails the run. Two targets run at a time.
# usage: tests/fuzz/run_fuzzers.sh FUZZ_BIN_DIR MJNAV WORK SECONDS [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/../.."
[ $# -ge 4 ] || { sed -n 2,6p "$0" >&2; exit 2; }
bin=$(realpath "$1") mjnav=$(realpath "$2") work=$(realpath -m "$3") seconds=$4
shift 4
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene_json navgraph_json split_json tasks_json java_properties avd_annotations study_json texture
                                  join_record)
jobs="${MJNAV_FUZZ_JOBS:-2}"

/usr/bin/python3 tests/corpus/corpus.py "$mjnav" "$work" --seeds "$work/seeds"
export MJNAV_FUZZ_FIXTURES="$work/fixtures"
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=0:halt_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
mkdir -p "$work/crashes"

fuzz() {
  local t=$1
  mkdir -p "$work/found/$t"
  if "$bin/fuzz_$t" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=4096 \
       -print_final_stats=1 -artifact_prefix="$work/crashes/$t-" "$work/found/$t" "$work/seeds/$t" \
       > "$work/$t.log" 2>&1; then
    local runs cov units
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$t.log")
    units=$(sed -n 's/^stat::new_units_added: *//p' "$work/$t.log")
    cov=$(grep -o 'cov: [0-9]*' "$work/$t.log" | tail -1)
    printf 'fuzz: %-16s ok: %s executions in %s s, %s, %s new inputs\n' "$t" "$runs" "$seconds" "$cov" "$units"
  else
    printf 'fuzz: %-16s FINDING (see %s and %s)\n' "$t" "$work/$t.log" "$work/crashes/"
    grep -E 'ERROR|runtime error|invariant broken|terminate called|what\(\)' "$work/$t.log" | head -5 | sed 's/^/    /'
    return 1
  fi
}

pids=() failed=0
for t in "${targets[@]}"; do
  fuzz "$t" & pids+=($!)
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
[ "$failed" -eq 0 ] && echo "fuzz: no findings in ${#targets[@]} targets" || { echo "fuzz: findings, see above"; exit 1; }
