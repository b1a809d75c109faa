#!/usr/bin/env bash
# Planner soak (docs/reliability.md): RUNS seeded `perrt plan` runs of PERRTstar spread over
# the scene presets. Fails on a crash (exit other than 0 or 1) or on an INVALID path
# reported as exact:
#  - its first waypoint is not the start, or its last is farther than the goal threshold;
#  - it fails the space's PathGeometric::check() with the obstacles the planner found
#    (report.json's path_valid; a start that an obstacle found later puts inside its
#    inflation disc is judged as the planner judges it, ompl_layer::solutionPassesChecks);
#  - a location the planner's own motion validation judged is an obstacle or has tau >= 1
#    when re-estimated independently with `perrt estimate`: as TerrainMotionValidator
#    does, a segment's end where it is and the node of every cell of the lattice of side
#    sqrt(2) plane_radius that it crosses.
# Counts, without failing (issue 6's safety, reported for the record):
#  - runs with no exact path within TIME_LIMIT (listed NOT EXACT with how many points of the
#    goal region pass the checks at the end, report.json's goal_region: none means the
#    region is closed to every path; or NO PATH, with the planner's last line, when it wrote
#    no report), each with the truth's answer (`perrt reachable`: whether the ground truth
#    holds a walk from the start to the goal region by the scene's s_crit, h_crit and half
#    the robot's width, and the gentlest walk's steepest slope); those with a true walk are
#    counted apart, as the planner's misses; and exact runs planned from an escaped start
#    (START ESCAPE: the start failed the checks, [problem] start_escape);
#  - runs skipped because the generator refused their scene (NO SCENE, with its message:
#    e.g. no drivable drive on a small, cluttered scene);
#  - UNSAFE exact paths against the scene's ground truth (`perrt eval`): an obstacle lies
#    closer to the path than SOAK_ROBOT_RADIUS (default 0.3 m: half the robot's 0.4 m width
#    plus the body check's 0.1 m padding, the strip its padded box sweeps), the vegetation
#    crossed is above h_crit, or the true slope crossed exceeds s_crit + 5 degrees (the
#    scene planning test's margin);
#  - paths with points of tau >= 1 only between those nodes (every 5 cm): the
#    estimate's cm-scale scatter, which no finite check step removes.
#   scripts/planner-soak.sh [RUNS=200] [TIME_LIMIT=0.3]   (PERRT selects the program, SOAK_ROBOT_RADIUS the radius,
#   SOAK_SET space-separated extra `--set section.key=value` overrides, e.g. planner.path_bias_radius=1,
#   SOAK_SCENES the number of scene seeds per preset, default 1: run i plans on preset i mod 4 with
#   scene seed SOAK_FIRST_SCENE + (i div 4) mod SOAK_SCENES (SOAK_FIRST_SCENE default 1) and planner
#   seed i + 1, so with more than one the runs also meet scenes that no other run saw;
#   SOAK_SCENE_ARGS the scenes' size and resolution as `perrt scene` options, default
#   "--size 16 16 --resolution 0.05"; empty for each preset's own, e.g. 30 m x 30 m at 2 cm)
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
perrt="${PERRT:-$root/build/bin/perrt}"
runs="${1:-200}"
limit="${2:-0.3}"
robot_radius="${SOAK_ROBOT_RADIUS:-0.3}"
scenes="${SOAK_SCENES:-1}"
first_scene="${SOAK_FIRST_SCENE:-1}"
[[ "$scenes" =~ ^[1-9][0-9]*$ ]] || { echo "SOAK_SCENES must be a whole number >= 1 (got '$scenes')" >&2; exit 2; }
[[ "$first_scene" =~ ^[0-9]+$ ]] || { echo "SOAK_FIRST_SCENE must be a whole number >= 0 (got '$first_scene')" >&2; exit 2; }
read -r -a scene_args <<<"${SOAK_SCENE_ARGS---size 16 16 --resolution 0.05}"
extra=() estimator_sets=()
# Estimator overrides reach the re-estimates too (perrt estimate); without them the
# re-check would judge another estimator. The lattice the check points are walked on is
# the plane radius the planner used (report.json's plane_radius).
for kv in ${SOAK_SET:-}; do
  extra+=(--set "$kv")
  case "$kv" in
    estimator.*) estimator_sets+=(--set "$kv") ;;
  esac
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
presets=(hillside garden park flat_grass)
crashes=0 bad=0 exact=0 failed=0 missed=0 between=0 unsafe=0 escapes=0 skipped=0
# The truth's answer for scene $1 (perrt reachable), one phrase; counts a miss when it has a walk.
truth() {
  local answer
  answer=$("$perrt" reachable --scene "$work/$1" 2>&1 | python3 -c '
import json, sys
try:
    j = json.load(sys.stdin)
except ValueError:
    print("truth: unknown"); sys.exit()
b = j["bottleneck_slope_deg"]
steepest = "closed by vegetation or obstacles" if b is None else "steepest %.1f deg" % b
print(("a true walk" if j["reachable"] else "no true walk") + ", " + steepest)')
  case "$answer" in "a true walk"*) missed=$((missed + 1)) ;; esac
  truth_answer="$answer"
}
for ((i = 0; i < runs; ++i)); do
  preset="${presets[$((i % ${#presets[@]}))]}"
  scene_seed=$((first_scene + (i / ${#presets[@]}) % scenes))
  p="$preset-$scene_seed"
  seed=$((i + 1))
  if [ -f "$work/$p.refused" ]; then skipped=$((skipped + 1)); continue; fi
  if [ ! -d "$work/$p" ]; then
    # The generator may refuse a seed (e.g. no drivable drive on a small, cluttered scene):
    # its runs are skipped and counted, the soak goes on.
    if ! "$perrt" scene --preset "$preset" --seed "$scene_seed" "${scene_args[@]}" --out "$work/$p" >/dev/null 2>"$work/log"; then
      echo "NO SCENE: $p: $(tail -1 "$work/log")"; touch "$work/$p.refused"; rm -rf "$work/$p"
      skipped=$((skipped + 1)); continue
    fi
  fi
  out="$work/run$i"
  "$perrt" plan "$work/$p/scene.cfg" --quiet --set planner.time_limit="$limit" --set planner.seed="$seed" \
    --set "output.dir=$out" "${extra[@]}" >"$work/log" 2>&1
  rc=$?
  if [ $rc -ne 0 ] && [ $rc -ne 1 ]; then
    echo "CRASH: $p seed $seed exit $rc"; tail -5 "$work/log"; crashes=$((crashes + 1)); continue
  fi
  if [ ! -f "$out/report.json" ]; then
    truth "$p"
    echo "NO PATH: $p seed $seed: $(tail -1 "$work/log") [$truth_answer]"; failed=$((failed + 1)); continue
  fi
  verdict=$(python3 - "$out/report.json" "$work/$p/scene.cfg" "$out" <<'PY'
import configparser, json, math, sys
r = json.load(open(sys.argv[1]))
if not r["exact"]:
    g = r.get("goal_region") or {}
    print("not-exact: %s of %s goal-region points pass%s" % (g.get("passing"), g.get("points"),
          "; the goal " + g["goal_problem"] if g.get("goal_problem") else "")); sys.exit()
if not r["path_valid"]:
    print("invalid: fails the space's check() with the obstacles the planner found"); sys.exit()
c = configparser.ConfigParser(); c.read(sys.argv[2]); pr = c["problem"]
start = (float(pr["start.x"]), float(pr["start.y"])); goal = (float(pr["goal.x"]), float(pr["goal.y"]))
thr = float(pr.get("threshold", "0.3"))
step = r["plane_radius"]  # the estimator's (with a SOAK_SET override), the motion resolution
pts = [(w["x"], w["y"]) for w in r["path"]]
if math.dist(pts[0], start) > 1e-6: print("start-mismatch"); sys.exit()
if math.dist(pts[-1], goal) > thr + 1e-9: print("goal-missed %.3f" % math.dist(pts[-1], goal)); sys.exit()
# After a start escape (report.json's start_escape) the move from the start is not checked:
# the planner's path begins after the start and the escape's via points (a retrace).
escape = r.get("start_escape")
escaped = bool(escape)
planned = r["path"][1 + len(escape.get("via", [])):] if escaped else r["path"]
pts = [(w["x"], w["y"]) for w in planned]
if any(w["tau"] >= 1 for w in planned): print("waypoint-tau>=1"); sys.exit()
side = step * math.sqrt(2.0)
def cells(a, b):  # TerrainMotionValidator::cellsCrossed, step for step in the same doubles
    ua = (a[0] / side + 0.5, a[1] / side + 0.5); ub = (b[0] / side + 0.5, b[1] / side + 0.5)
    cell = [math.floor(ua[0]), math.floor(ua[1])]; last = [math.floor(ub[0]), math.floor(ub[1])]
    sign, nxt, delta = [], [], []
    for ax in (0, 1):
        du = ub[ax] - ua[ax]
        sign.append(1 if last[ax] > cell[ax] else -1)
        boundary = float(cell[ax] + (1 if sign[ax] > 0 else 0))
        nxt.append((boundary - ua[ax]) / du if du != 0.0 else math.inf)
        delta.append(abs(1.0 / du) if du != 0.0 else math.inf)
    out = [(cell[0] * side, cell[1] * side)]
    for _ in range(abs(last[0] - cell[0]) + abs(last[1] - cell[1])):
        ax = 1 if cell[0] == last[0] else 0 if cell[1] == last[1] else (0 if nxt[0] <= nxt[1] else 1)
        cell[ax] += sign[ax]; nxt[ax] += delta[ax]
        out.append((cell[0] * side, cell[1] * side))
    return out
def write(name, judged):  # judged(a, b): the locations asked for segment a -> b
    with open(sys.argv[3] + "/" + name, "w") as q:
        q.write("x,y\n")
        for a, b in zip(pts, pts[1:]):
            for x, y in judged(a, b):
                q.write("%r,%r\n" % (x, y))  # repr() round-trips the doubles
def dense(a, b):  # every 5 cm, the end included
    n = max(1, math.ceil(math.sqrt((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2) / 0.05))
    return [(a[0] + (b[0] - a[0]) * (k / n), a[1] + (b[1] - a[1]) * (k / n)) for k in range(1, n + 1)]
write("q_check.csv", lambda a, b: cells(a, b) + [b])
write("q_dense.csv", dense)
print("check-escaped" if escaped else "check")
PY
)
  case "$verdict" in
    not-exact*) truth "$p"; echo "NOT EXACT: $p seed $seed (${verdict#not-exact: }) [$truth_answer]"; failed=$((failed + 1)); continue ;;
    check) ;;
    check-escaped) echo "START ESCAPE: $p seed $seed"; escapes=$((escapes + 1)) ;;
    *) echo "INVALID EXACT PATH: $p seed $seed: $verdict"; bad=$((bad + 1)); continue ;;
  esac
  exact=$((exact + 1))
  problem=""
  for q in check dense; do
    "$perrt" estimate --config "$work/$p/scene.cfg" --map "$work/$p/map.pcd" --trajectory "$work/$p/trajectory.tum" \
      --queries "$out/q_$q.csv" --out "$out/e_$q.csv" "${estimator_sets[@]}" >/dev/null 2>&1 || problem="perrt estimate failed"
  done
  "$perrt" eval --scene "$work/$p" --path "$out/path.csv" --robot-radius "$robot_radius" >"$out/eval.json" 2>/dev/null ||
    problem="perrt eval failed"
  if [ -z "$problem" ]; then
    problem=$(python3 - "$out" "$work/$p/scene.cfg" <<'PY'
import configparser, csv, json, math, sys
d = sys.argv[1]
def bad(name):
    rows = list(csv.DictReader(open(d + "/" + name)))
    return rows, [r for r in rows if r["obstacle"] not in ("0", "false") or not float(r["tau"]) < 1]
rows, b = bad("e_check.csv")
c = configparser.ConfigParser(); c.read(sys.argv[2])
est = c["estimator"] if c.has_section("estimator") else {}
h_crit = float(est.get("h_crit", "0.3")); s_crit = math.degrees(float(est.get("s_crit", "0.5235987755982988")))
e = json.load(open(d + "/eval.json"))
out = []
if b:
    print("invalid: %d of %d check points obstacle or tau>=1" % (len(b), len(rows))); sys.exit()
if e["collision"]: out.append("a %s within the robot radius (clearance %.2f m)" % (e["nearest_obstacle"]["kind"], e["min_clearance"]))
if e["max_vegetation"] > h_crit: out.append("true vegetation %.2f m > h_crit" % e["max_vegetation"])
if e["max_slope_deg"] > s_crit + 5: out.append("true slope %.1f deg > s_crit + 5" % e["max_slope_deg"])
dense_rows, dense_bad = bad("e_dense.csv")
print("unsafe: " + "; ".join(out) if out else ("ok %d" % len(dense_bad)))
PY
)
  fi
  case "$problem" in
    "ok 0") ;;
    ok*) between=$((between + 1)) ;;
    unsafe*) echo "UNSAFE EXACT PATH: $p seed $seed: ${problem#unsafe: }"; unsafe=$((unsafe + 1)) ;;
    *) echo "INVALID EXACT PATH: $p seed $seed: ${problem#invalid: }"; bad=$((bad + 1)) ;;
  esac
  case "$problem" in
    ok*) ;;
    *) if [ -n "${SOAK_KEEP:-}" ]; then mkdir -p "$SOAK_KEEP" && cp -r "$out" "$SOAK_KEEP/$p-seed$seed"; fi ;;
  esac
  rm -rf "$out"
done
echo "runs $runs (skipped for want of a scene $skipped): exact $exact (from an escaped start $escapes), not exact $failed (with a true walk $missed), crashes $crashes, invalid exact paths $bad;" \
  "unsafe against the ground truth $unsafe, tau >= 1 only between check points $between"
[ $crashes -eq 0 ] && [ $bad -eq 0 ]
