#!/usr/bin/env bash
# scripts/planner-ab.sh: two sittings with the cores swapped and their geometric means, on
# a small scene (the same build as A and B); a usage error for a missing or bad program.
#   planner_ab_test.sh SCRIPT BENCH_PLANNER
set -uo pipefail
script="$1"; bench="$2"
[ "$(nproc)" -ge 2 ] || { echo "one core: skipped"; exit 77; }
out="$("$script" "$bench" "$bench" --size 16 --resolution 0.05 --runs 1 --time 0.3 --compare 0)" ||
  { echo "planner-ab.sh failed: $out"; exit 1; }
echo "$out"
[ "$(grep -c '^sitting [12] (A on core [01], B on core [01]): within 2%: A [0-9.]* ms, B [0-9.]* ms; iterations: A [0-9.]*, B [0-9.]*$' <<< "$out")" -eq 2 ] ||
  { echo "expected two sitting lines"; exit 1; }
grep -q '^B against A, geometric mean of the two sittings: within 2% x[0-9.]*, iterations x[0-9.]*$' <<< "$out" ||
  { echo "expected the geometric means"; exit 1; }
"$script" /nonexistent "$bench" > /dev/null 2>&1
[ $? -eq 2 ] || { echo "a missing program must be a usage error (2)"; exit 1; }
"$script" "$bench" > /dev/null 2>&1
[ $? -eq 2 ] || { echo "one program must be a usage error (2)"; exit 1; }
"$script" "$bench" "$bench" --bogus 1 > /dev/null 2>&1
[ $? -eq 1 ] || { echo "a bad bench_planner option must fail (1)"; exit 1; }
echo "planner-ab.sh: ok"
