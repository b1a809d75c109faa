#!/usr/bin/env bash
# Planner soak (docs/reliability.md): RUNS seeded `perrt plan` runs of PERRTstar spread over
# the scene presets; fails on a crash (exit other than 0 or 1) or on a path reported as
# exact that is not: its first waypoint is not the start, its last is farther than the goal
# threshold from the goal, or a point every 5 cm along it is an obstacle or has tau >= 1
# for the same estimator (re-evaluated with `perrt estimate`, mode pe).
#   scripts/planner-soak.sh [RUNS=200] [TIME_LIMIT=0.3]      (PERRT selects the program)
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
perrt="${PERRT:-$root/build/bin/perrt}"
runs="${1:-200}"
limit="${2:-0.3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
presets=(hillside garden park flat_grass)
for p in "${presets[@]}"; do
  "$perrt" scene --preset "$p" --seed 1 --size 16 16 --resolution 0.05 --out "$work/$p" >/dev/null 2>&1 ||
    { echo "cannot generate $p" >&2; exit 1; }
done
crashes=0 bad=0 exact=0 failed=0
for ((i = 0; i < runs; ++i)); do
  p="${presets[$((i % ${#presets[@]}))]}"
  seed=$((i + 1))
  out="$work/run$i"
  "$perrt" plan "$work/$p/scene.cfg" --quiet --set planner.time_limit="$limit" --set planner.seed="$seed" \
    --set "output.dir=$out" >"$work/log" 2>&1
  rc=$?
  if [ $rc -ne 0 ] && [ $rc -ne 1 ]; then
    echo "CRASH: $p seed $seed exit $rc"; tail -5 "$work/log"; crashes=$((crashes + 1)); continue
  fi
  [ -f "$out/report.json" ] || { failed=$((failed + 1)); continue; }
  verdict=$(python3 - "$out/report.json" "$work/$p/scene.cfg" "$out/q.csv" <<'PY'
import configparser, json, math, sys
r = json.load(open(sys.argv[1]))
if not r["exact"]:
    print("not-exact"); sys.exit()
c = configparser.ConfigParser(); c.read(sys.argv[2]); pr = c["problem"]
start = (float(pr["start.x"]), float(pr["start.y"])); goal = (float(pr["goal.x"]), float(pr["goal.y"]))
thr = float(pr.get("threshold", "0.3"))
pts = [(w["x"], w["y"]) for w in r["path"]]
if math.dist(pts[0], start) > 1e-6: print("start-mismatch"); sys.exit()
if math.dist(pts[-1], goal) > thr + 1e-9: print("goal-missed %.3f" % math.dist(pts[-1], goal)); sys.exit()
if any(w["tau"] >= 1 for w in r["path"]): print("waypoint-tau>=1"); sys.exit()
with open(sys.argv[3], "w") as q:
    q.write("x,y\n")
    for a, b in zip(pts, pts[1:]):
        n = max(1, math.ceil(math.dist(a, b) / 0.05))
        for k in range(n + 1):
            t = k / n; q.write("%.9f,%.9f\n" % (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
print("check")
PY
)
  case "$verdict" in
    not-exact) failed=$((failed + 1)); continue ;;
    check) ;;
    *) echo "INVALID EXACT PATH: $p seed $seed: $verdict"; bad=$((bad + 1)); continue ;;
  esac
  exact=$((exact + 1))
  "$perrt" estimate --config "$work/$p/scene.cfg" --map "$work/$p/map.pcd" --trajectory "$work/$p/trajectory.tum" \
    --queries "$out/q.csv" --out "$out/e.csv" >/dev/null 2>&1 || { echo "estimate failed: $p seed $seed"; bad=$((bad + 1)); continue; }
  v=$(python3 -c "
import csv,sys
rows=list(csv.DictReader(open('$out/e.csv')))
badp=[r for r in rows if r['obstacle'] not in ('0','false') or not (float(r['tau'])<1)]
print(len(rows), len(badp))")
  if [ "${v#* }" != "0" ]; then
    echo "INVALID EXACT PATH: $p seed $seed: ${v#* } of ${v% *} samples obstacle or tau>=1"; bad=$((bad + 1))
    if [ -n "${SOAK_KEEP:-}" ]; then mkdir -p "$SOAK_KEEP" && cp -r "$out" "$SOAK_KEEP/$p-seed$seed"; fi
  fi
  rm -rf "$out"
done
echo "runs $runs: exact $exact, not exact $failed, crashes $crashes, invalid exact paths $bad"
[ $crashes -eq 0 ] && [ $bad -eq 0 ]
