#!/usr/bin/env bash
# Runs perrt on every bad input of docs/reliability.md and prints one Markdown table row a
# case: what was tried, the exit code, the first error line, and whether any output file
# was left behind. PERRT selects the program (default build/bin/perrt; the table in the
# docs was made with the sanitized build-asan/bin/perrt).
#   scripts/bad-inputs.sh            # or: PERRT=build-asan/bin/perrt scripts/bad-inputs.sh
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
perrt="${PERRT:-$root/build/bin/perrt}"
work="$(mktemp -d)"
trap 'chmod -R u+rwX "$work"; rm -rf "$work"' EXIT

"$perrt" scene --preset flat_grass --seed 2 --size 12 12 --resolution 0.05 --out "$work/s" >/dev/null 2>&1 ||
  { echo "cannot generate the scene" >&2; exit 1; }
"$perrt" scene --preset garden --seed 1 --size 12 12 --resolution 0.05 --out "$work/g" >/dev/null 2>&1 ||
  { echo "cannot generate the garden scene" >&2; exit 1; }
"$perrt" scene --preset flat_grass --seed 2 --size 12 12 --resolution 0.05 --origin 512000 5403000 200 \
  --out "$work/utm" >/dev/null 2>&1 || { echo "cannot generate the UTM scene" >&2; exit 1; }
"$perrt" scene --preset flat_grass --seed 2 --size 12 12 --resolution 0.2 --out "$work/sparse" >/dev/null 2>&1 ||
  { echo "cannot generate the sparse scene" >&2; exit 1; }
cfg="$work/s/scene.cfg"
map="$work/s/map.pcd"
tum="$work/s/trajectory.tum"

# Bad clouds.
size=$(stat -c %s "$map")
head -c $((size / 2)) "$map" >"$work/truncated.pcd"
{ head -c 200 "$map"; head -c 4000 /dev/urandom; } >"$work/corrupt_data.pcd"
head -c 4096 /dev/urandom >"$work/random.pcd"
cp "$map" "$work/unreadable.pcd" && chmod 000 "$work/unreadable.pcd"
printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\nnan nan nan\nnan 1 2\n1 nan 2\n' >"$work/nan.pcd"
printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA ascii\n' >"$work/empty.pcd"
: >"$work/zero_bytes.pcd"
python3 - "$work" <<'PY'
import struct, sys
w = sys.argv[1]
pts = [(-6 + 0.04 * i, -6 + 0.04 * j, 0.0) for i in range(301) for j in range(301)]
head = lambda n: ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\nend_header\n" % n).encode()
body = b"".join(struct.pack("<3f", *p) for p in pts)
open(w + "/good.ply", "wb").write(head(len(pts)) + body)
open(w + "/truncated.ply", "wb").write(head(len(pts)) + body[: len(body) // 3])
open(w + "/corrupt.ply", "wb").write(b"ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty flaot x\nend_header\n" + body[:120])
open(w + "/corrupt_list.ply", "wb").write(b"ply\nformat ascii 1.0\nelement vertex 2\nproperty list uchar float x\nproperty float y\nproperty float z\nend_header\n3 1 2\n9 9\n")
# A wall of dense tall points across the whole map at x = 0: the goal side is unreachable.
wall = [(-0.1 + 0.02 * i, -6 + 0.02 * j, 0.05 * k) for i in range(11) for j in range(601) for k in range(0, 30)]
open(w + "/wall.ply", "wb").write(head(len(pts) + len(wall)) + body + b"".join(struct.pack("<3f", *p) for p in wall))
PY

# Plugin directories without a plugin, a broken configuration.
mkdir -p "$work/notplugin" "$work/textso"
cp "$(dirname "$perrt")/../lib/libpe_rrtstar_core.so" "$work/notplugin/libnot_a_plugin.so"
echo "not a library" >"$work/textso/libfake.so"
printf '[problem]\nmap = map.pcd\nstart.x\n' >"$work/syntax.cfg"

# Bad trajectories (edited copies of the scene's).
good_line() { sed -n "$1p" "$tum"; }
{ head -20 "$tum"; echo "0.5 1 2 3 0 0 0"; } >"$work/malformed.tum"
{ head -20 "$tum"; echo "9 1 2 zwei 0 0 0 1"; } >"$work/malformed_field.tum"
head -2 "$tum" >"$work/one_pose.tum"
{ head -20 "$tum"; echo "99 1 2 3 0 0 0 2"; } >"$work/non_unit.tum"
{ head -20 "$tum"; echo "99 nan 2 3 0 0 0 1"; } >"$work/nan.tum"
{ head -20 "$tum"; good_line 21 | awk '{ $1 = "1.8"; print }'; } >"$work/duplicate_t.tum"
{ head -20 "$tum"; good_line 21 | awk '{ $1 = "0.5"; print }'; } >"$work/decreasing_t.tum"
awk 'NR == 1 { print; next } { printf "%s 1.5 3.6 0.15 0 0 0 1\n", $1 }' "$tum" >"$work/one_spot.tum"

row() {  # row DESCRIPTION ARGS...: runs perrt ARGS with output.dir set, prints a table row
  local what="$1"; shift
  local out="$work/out_$RANDOM$RANDOM"
  [ -n "${OUT_DIR:-}" ] && out="$OUT_DIR"
  "$perrt" "$@" --set "output.dir=$out" >"$work/stdout" 2>"$work/stderr" </dev/null
  local rc=$?
  local msg
  msg=$(grep -av '^\[pcl' "$work/stderr" | grep -av '^$' | head -1 | sed "s#$work#…#g; s#|#\\\\|#g")
  grep -aqE 'Sanitizer|runtime error' "$work/stderr" && msg="$msg **SANITIZER REPORT**"
  local left="none"
  [ -d "$out" ] && left=$(cd "$out" && ls | tr '\n' ' ')
  [ -f "$out" ] && left="(a file)"
  echo "| $what | $rc | $msg | $left |"
}
plan() { row "$1" plan "$cfg" --quiet --set planner.time_limit=0.5 "${@:2}"; }

echo "| input | exit | first line on stderr | output files left |"
echo "| --- | --- | --- | --- |"
plan "map missing" --set "problem.map=$work/missing.pcd"
plan "map unreadable (chmod 000)" --set "problem.map=$work/unreadable.pcd" --set planner.time_limit=3
plan "map is a directory" --set "problem.map=$work"
plan "map too sparse for the plane radius (0.2 m scene)" --set "problem.map=$work/sparse/map.pcd" \
  --set estimator.map_resolution=0.2
plan "map_resolution finer than the map (2 cm on the 5 cm scene)" --set estimator.map_resolution=0.02
plan "map 0 bytes" --set "problem.map=$work/zero_bytes.pcd"
plan "PCD truncated (half the file)" --set "problem.map=$work/truncated.pcd"
plan "PCD header then random bytes" --set "problem.map=$work/corrupt_data.pcd"
plan "PCD of random bytes" --set "problem.map=$work/random.pcd"
plan "PLY truncated (a third of the vertices)" --set "problem.map=$work/truncated.ply"
plan "PLY corrupt header (type 'flaot')" --set "problem.map=$work/corrupt.ply"
plan "PLY list property as a coordinate" --set "problem.map=$work/corrupt_list.ply"
plan "cloud of only NaNs" --set "problem.map=$work/nan.pcd"
plan "empty cloud (POINTS 0)" --set "problem.map=$work/empty.pcd"
row "UTM coordinates (origin 512000 5403000 200)" plan "$work/utm/scene.cfg" --quiet --set planner.time_limit=3
plan "trajectory missing" --set "problem.trajectory=$work/missing.tum"
plan "trajectory line with 7 fields" --set "problem.trajectory=$work/malformed.tum"
plan "trajectory field not a number" --set "problem.trajectory=$work/malformed_field.tum"
plan "trajectory with 1 pose" --set "problem.trajectory=$work/one_pose.tum"
plan "quaternion of norm 2" --set "problem.trajectory=$work/non_unit.tum"
plan "NaN position" --set "problem.trajectory=$work/nan.tum"
plan "duplicate timestamp" --set "problem.trajectory=$work/duplicate_t.tum"
plan "decreasing timestamp" --set "problem.trajectory=$work/decreasing_t.tum"
plan "all poses at one spot" --set "problem.trajectory=$work/one_spot.tum"
plan "start outside the map" --set problem.start.x=50
plan "goal outside the map" --set problem.goal.y=-50
plan "start NaN" --set problem.start.x=nan
row "start on an obstacle (garden tree trunk)" plan "$work/g/scene.cfg" --quiet --set planner.time_limit=0.5 \
  --set problem.start.x=-2.676 --set problem.start.y=-0.047
row "start beside a tree (the padded body over the trunk)" plan "$work/g/scene.cfg" --quiet \
  --set planner.time_limit=0.5 --set problem.start.x=1.523 --set problem.start.y=-1.512
row "the same with start_escape 0" plan "$work/g/scene.cfg" --quiet --set planner.time_limit=0.5 \
  --set problem.start.x=1.523 --set problem.start.y=-1.512 --set problem.start_escape=0
plan "start_escape 2" --set problem.start_escape=2
plan "start_retrace 12" --set problem.start_retrace=12
row "goal beside a tree, goal threshold 0.05" plan "$work/g/scene.cfg" --quiet --set planner.time_limit=0.5 \
  --set problem.goal.x=1.523 --set problem.goal.y=-1.512 --set problem.threshold=0.05
row "goal unreachable (wall across the map)" plan "$cfg" --quiet --set planner.time_limit=1 \
  --set "problem.map=$work/wall.ply" --set problem.start.x=-3 --set problem.start.y=0 \
  --set problem.goal.x=3 --set problem.goal.y=0
plan "plane radius 0" --set estimator.plane_radius=0
plan "plane radius -1" --set estimator.plane_radius=-1
plan "goal threshold 0" --set problem.threshold=0
plan "goal threshold -0.3" --set problem.threshold=-0.3
plan "robot length 0" --set robot.length=0
plan "robot width -1" --set robot.width=-1
plan "planner range -1" --set planner.range=-1 --set planner.time_limit=3
plan "planner goal_bias 2" --set planner.goal_bias=2
plan "planner rewire_factor -1" --set planner.rewire_factor=-1
plan "planner number_sampling_attempts -1" --set planner.number_sampling_attempts=-1
plan "planner prefetch_estimates yes" --set planner.prefetch_estimates=yes
plan "alphas 0.9 + 0.3 + 0.3" --set estimator.alpha_slope=0.9
plan "unknown planner" --set planner.name=RRTsharp
plan "unknown planner parameter" --set planner.rnage=0.5
plan "unknown estimator parameter" --set estimator.radius=0.5
plan "unknown section" --set extra.key=1
plan "plugin_path does not exist" --set planner.plugin_path=/nope
plan "plugin_path is a file" --set "planner.plugin_path=$perrt"
plan "plugin_path holds a library that is not a plugin" --set "planner.plugin_path=$work/notplugin"
plan "plugin_path holds a .so that is not a library" --set "planner.plugin_path=$work/textso"
plan "time limit 0" --set planner.time_limit=0
plan "time limit -1" --set planner.time_limit=-1
plan "time limit nan" --set planner.time_limit=nan
row "configuration missing" plan "$work/missing.cfg" --quiet
row "configuration with a syntax error" plan "$work/syntax.cfg" --quiet
OUT_DIR="$work/s/map.pcd" row "output dir is a file" plan "$cfg" --quiet --set planner.time_limit=0.5
