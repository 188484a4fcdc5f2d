#!/usr/bin/env bash
# Runs the libFuzzer targets of a SALTO_FUZZ build, one after the other, each for SECONDS.
#   fuzz/run.sh BUILD_DIR SECONDS
# The corpus grows in BUILD_DIR/corpus/<target>/ (kept between runs); the seeds are read from
# examples/, tests/bad/, tests/data/ and fuzz/command_line_seeds/. A crash, a sanitizer report,
# a leak or an input slower than 10 s stops the run with a non-zero status and leaves the input
# in BUILD_DIR/artifacts/ (docs/robustness.md: make each one a regression case).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: fuzz/run.sh BUILD_DIR SECONDS}
seconds=${2:?usage: fuzz/run.sh BUILD_DIR SECONDS}
mkdir -p "$build/artifacts"

run() {
  local name=$1 max_len=$2
  shift 2
  mkdir -p "$build/corpus/$name" "$build/logs"
  local log="$build/logs/$name.log" status=0
  # libFuzzer writes new inputs into the first folder only: the corpus, never the seed folders
  echo "fuzz: $name for ${seconds} s (log: $log)"
  "$build/fuzz/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$build/artifacts/$name-" \
    "$build/corpus/$name" "$@" >"$log" 2>&1 || status=$?
  if ((status)); then
    # the report, without libFuzzer's progress lines and its recommended dictionary
    sed -e '/Recommended dictionary/,/End of recommended dictionary/d' -e '/^#[0-9]/d' "$log" |
      tail -n 60
    echo "fuzz: $name FAILED (status $status); the input is in $build/artifacts/"
    return "$status"
  fi
  grep -E '^(Done|INFO: (Seed|Running with)|stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb))' "$log" |
    sed "s/^/  /"
  echo "  corpus: $(find "$build/corpus/$name" -type f | wc -l) inputs"
}

run dive_file_fuzzer 16384 -dict=fuzz/dive_file.dict examples tests/bad tests/data
run command_line_fuzzer 512 fuzz/command_line_seeds
run biomod_fuzzer 65536 examples/bodies tests/bad/biomod
run yeadon_file_fuzzer 16384 examples/bodies tests/bad/yeadon
