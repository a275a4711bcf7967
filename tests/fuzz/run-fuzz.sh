#!/usr/bin/env bash
# Usage: tests/fuzz/run-fuzz.sh BINARY SECONDS
# Runs a libFuzzer binary (e.g. build/fuzz/tests/fuzz/project_fuzz) for at most SECONDS over a copy of the seed
# corpus in tests/fuzz/corpus plus the regression inputs, so the run never writes into the source tree.
# Fails (non-zero) on any crash, sanitizer report, leak or timeout; the input that caused it is left in
# the printed artifact directory: copy it to tests/fuzz/regressions/ with a name saying what it was.
# The run is reproducible: a fixed seed and a fixed number of inputs (SKETCHFORM_FUZZ_SEED, default 1;
# SKETCHFORM_FUZZ_RUNS, default 300000), so a test run cannot fail on one machine and pass on the next by
# luck. Exploratory fuzzing sets SKETCHFORM_FUZZ_SEED=0 (random) and a large SKETCHFORM_FUZZ_RUNS.
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: $0 BINARY SECONDS" >&2
  exit 2
fi
binary=$1
seconds=$2
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d "${TMPDIR:-/tmp}/sketchform-fuzz.XXXXXX")"
mkdir -p "$work/corpus" "$work/artifacts"
cp "$here"/corpus/* "$work/corpus/"
find "$here/regressions" -type f ! -name README.md -exec cp {} "$work/corpus/" \;

status=0
ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
  "$binary" "$work/corpus" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
    -dict="$here/project.dict" -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
    -seed="${SKETCHFORM_FUZZ_SEED:-1}" -runs="${SKETCHFORM_FUZZ_RUNS:-300000}" || status=$?

if [ $status -ne 0 ] || [ -n "$(ls -A "$work/artifacts")" ]; then
  echo "run-fuzz: the fuzzer failed (status $status); crash inputs are in $work/artifacts" >&2
  exit 1
fi
rm -rf "$work"
echo "run-fuzz: no crashes (seed ${SKETCHFORM_FUZZ_SEED:-1}, at most ${SKETCHFORM_FUZZ_RUNS:-300000} inputs or ${seconds}s)"
