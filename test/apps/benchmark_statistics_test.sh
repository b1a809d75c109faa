#!/usr/bin/env bash
# perrt benchmark's logs load with ompl_benchmark_statistics (Debian ompl-demos) into the
# SQLite database that Planner Arena reads.  benchmark_statistics_test.sh PERRT WORK_DIR
set -euo pipefail
perrt="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
"$perrt" scene --preset flat_grass --seed 3 --size 12 12 --resolution 0.04 --out "$work/scene" >/dev/null
"$perrt" benchmark "$work/scene/scene.cfg" --set benchmark.planners="PERRTstar RRTstar" \
  --set benchmark.run_count=2 --set benchmark.time_limit=0.3 --set "benchmark.output=$work/out/bench.log" >/dev/null
ompl_benchmark_statistics "$work"/out/bench.*.log -d "$work/results.db" >/dev/null
python3 - "$work/results.db" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
planners = sorted(n for (n,) in db.execute("select name from plannerConfigs"))
assert planners == ["geometric_PERRTstar", "geometric_RRTstar"], planners
runs = db.execute("select count(*) from runs").fetchone()[0]
assert runs == 4, runs
columns = [r[1] for r in db.execute("pragma table_info(runs)")]
for c in ("path_cost", "safety_degree", "collision", "estimation_time"):
    assert c in columns, (c, columns)
solved = db.execute("select count(*) from runs where solved = 1 and path_cost is not null").fetchone()[0]
assert solved >= 1, solved
print("planner arena database:", runs, "runs,", solved, "with a path cost")
PY
test -s "$work/out/table1.md"
