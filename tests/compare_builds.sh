#!/usr/bin/env bash
# Compares the outputs of two builds of salto byte for byte on every shipped example: a build
# for this processor (-DSALTO_NATIVE=ON) against the portable default, or a build against one
# of an earlier commit. Not run by ctest (it needs two builds); docs/install.md says when to.
#
#   tests/compare_builds.sh BUILD_A BUILD_B      # folders holding apps/salto
#
# Each example: simulate's JSON (default options, 200 samples with their CSV, every integrator,
# rigid stages integrated) and summary, expand, body --json and report. Prints one line per
# difference and exits 1 if there is any.
set -euo pipefail
cd "$(dirname "$0")/.."
[[ $# -eq 2 ]] || { echo "usage: tests/compare_builds.sh BUILD_A BUILD_B" >&2; exit 2; }
a=$1/apps/salto b=$2/apps/salto
for s in "$a" "$b"; do [[ -x $s ]] || { echo "compare_builds: no $s" >&2; exit 2; }; done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/salto-compare.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# run NAME ARGS...: runs both commands, FILE in ARGS stands for the output file of each
compared=0 differ=0
run() {
  local name=$1; shift
  local side salto out
  for side in a b; do
    salto=$a; [[ $side == b ]] && salto=$b
    out=$tmp/$side.$name
    "$salto" "${@//FILE/$out}" > "$out.stdout" 2> "$out.stderr" || echo "exit $?" >> "$out.stdout"
  done
  for f in "$tmp/a.$name"*; do
    compared=$((compared + 1))
    if ! cmp -s "$f" "$tmp/b.${f#"$tmp/a."}"; then
      echo "differs: ${f#"$tmp/a."}"
      differ=$((differ + 1))
    fi
  done
}

for x in examples/*.yaml; do
  n=$(basename "$x" .yaml)
  run "$n.simulate" simulate "$x" --json FILE.json
  run "$n.samples" simulate "$x" --samples 200 --json FILE.json --csv FILE.csv
  for integrator in cash_karp54 dopri5 bulirsch_stoer; do
    run "$n.$integrator" simulate "$x" --integrator "$integrator" --json FILE.json -q
  done
  run "$n.rigid" simulate "$x" --integrate-rigid --json FILE.json -q
  run "$n.expand" expand "$x"
  run "$n.body" body "$x" --json
  run "$n.report" report "$x"
done
echo "compare_builds: $compared files compared, $differ differ ($a against $b)"
[[ $differ -eq 0 ]]
