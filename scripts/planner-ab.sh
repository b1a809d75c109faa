#!/usr/bin/env bash
# Issue 6's convergence figure for two builds of bench_planner, side by side with the cores
# swapped (docs/benchmarks.md, sixteenth session: on a shared machine one core can run a
# fifth faster than the other, so one side-by-side sitting favours whichever build has it).
# Sitting 1 runs A on core 0 and B on core 1 at once, sitting 2 the other way round; each
# prints the median time to within 2% of the run's final cost and the median iterations,
# and the last line their geometric means over the two sittings, B against A.
#   scripts/planner-ab.sh A_BENCH_PLANNER B_BENCH_PLANNER [bench_planner options...]
# The options default to issue 6's: --runs 21 --time 5 --compare 0.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 A_BENCH_PLANNER B_BENCH_PLANNER [bench_planner options...]" >&2
  exit 2
fi
a="$1" b="$2"
shift 2
for bin in "$a" "$b"; do
  [ -x "$bin" ] || { echo "$0: $bin is not an executable" >&2; exit 2; }
done
[ "$(nproc)" -ge 2 ] || { echo "$0: needs two cores (has $(nproc))" >&2; exit 2; }
options=("$@")
[ ${#options[@]} -gt 0 ] || options=(--runs 21 --time 5 --compare 0)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# "conv iterations" of one bench_planner output: the summary's 2% median, and the median
# of the rows' iteration column.
summarise() {
  local conv iterations
  conv="$(sed -n 's/.*within 2% of the [^ ]* cost \([0-9.]*\) ms.*/\1/p' "$1" | head -n 1)"
  iterations="$(awk '$1 ~ /^[0-9]+$/ && $5 ~ /^[0-9]+$/ { print $5 }' "$1" | sort -n |
    awk '{ v[NR] = $1 } END { if (NR) print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }')"
  if [ -z "$conv" ] || [ -z "$iterations" ]; then
    echo "$0: no convergence figure in $1:" >&2
    cat "$1" >&2
    exit 1
  fi
  echo "$conv $iterations"
}

sitting() {  # sitting N CORE_OF_A CORE_OF_B
  taskset -c "$2" "$a" "${options[@]}" > "$work/a$1" 2>&1 &
  local pid_a=$!
  taskset -c "$3" "$b" "${options[@]}" > "$work/b$1" 2>&1 || { cat "$work/b$1" >&2; exit 1; }
  wait "$pid_a" || { cat "$work/a$1" >&2; exit 1; }
  read -r conv_a iter_a <<< "$(summarise "$work/a$1")"
  read -r conv_b iter_b <<< "$(summarise "$work/b$1")"
  echo "sitting $1 (A on core $2, B on core $3): within 2%: A $conv_a ms, B $conv_b ms;" \
    "iterations: A $iter_a, B $iter_b"
  echo "$conv_a $conv_b $iter_a $iter_b" >> "$work/figures"
}

sitting 1 0 1
sitting 2 1 0
awk '{ c += log($2 / $1); i += log($4 / $3); n++ }
     END { printf "B against A, geometric mean of the two sittings: within 2%% x%.3f, iterations x%.3f\n", exp(c / n), exp(i / n) }' \
  "$work/figures"
