#!/usr/bin/env python3
"""How far the pe support lies above the ground's own returns (docs/accuracy.md).

For seeds 1..N of each preset (16 m x 16 m scenes at 5 cm, as the planner soak's), queries
every 0.5 m where the true vegetation is taller than 0.1 m, estimates them with
`perrt estimate --set support_floor_rank=0` (the bound off), and replays the bound offline
for ranks 3 and 5 and margins 0.03 and 0.05 m: the k-th lowest return of the plane's disc,
its height along the vertical above the S-Plane, and the S-Plane lowered to the margin above
it when it lies lower than that. Prints the support height RMSE against the truth for each
setting, over all points and over vegetation taller than 0.3 m, and how many it moved.

  scripts/support-floor-study.py [PRESETS=hillside,garden,park] [SEEDS=40]
  (PERRT selects the program; the scenes are kept in SUPPORT_STUDY_DIR, default /tmp/support-floor-study)
"""
import array
import collections
import csv
import math
import os
import subprocess
import sys

PERRT = os.environ.get("PERRT", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "bin", "perrt"))
WORK = os.environ.get("SUPPORT_STUDY_DIR", "/tmp/support-floor-study")
RADIUS = 0.15  # the default plane radius
SETTINGS = [(k, margin) for k in (3, 5) for margin in (0.03, 0.05)]


def read_asc(path):
    """A lookup into an ESRI ASCII grid (cell centres), None outside it."""
    with open(path) as f:
        header = {}
        for _ in range(6):
            key, value = f.readline().split()
            header[key.lower()] = float(value)
        rows = [list(map(float, line.split())) for line in f]
    ncols, nrows, cell = int(header["ncols"]), int(header["nrows"]), header["cellsize"]

    def at(x, y):
        i = int(round((x - header["xllcenter"]) / cell))
        j = int(round((y - header["yllcenter"]) / cell))
        return rows[nrows - 1 - j][i] if 0 <= i < ncols and 0 <= j < nrows else None
    return at


def read_pcd_grid(path):
    """The binary x y z float32 PCD's points, binned by plane-radius cells."""
    with open(path, "rb") as f:
        header = {}
        while True:
            words = f.readline().decode().split()
            header[words[0]] = words[1:]
            if words[0] == "DATA":
                break
        n = int(header["POINTS"][0])
        xyz = array.array("f")
        xyz.frombytes(f.read(n * 12))
    grid = collections.defaultdict(list)
    for i in range(n):
        x, y, z = xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]
        grid[(math.floor(x / RADIUS), math.floor(y / RADIUS))].append((x, y, z))
    return grid


def disc(grid, x, y):
    cx, cy = math.floor(x / RADIUS), math.floor(y / RADIUS)
    return [p for i in (cx - 1, cx, cx + 1) for j in (cy - 1, cy, cy + 1) for p in grid.get((i, j), ())
            if (p[0] - x) ** 2 + (p[1] - y) ** 2 <= RADIUS * RADIUS]


def run(cmd):
    subprocess.run(cmd, check=True, capture_output=True)


def study_scene(preset, seed, rows):
    d = os.path.join(WORK, "%s-%d" % (preset, seed))
    if not os.path.isdir(d):
        run([PERRT, "scene", "--preset", preset, "--seed", str(seed), "--size", "16", "16", "--resolution", "0.05",
             "--out", d])
    vegetation = read_asc(os.path.join(d, "truth", "vegetation_height.asc"))
    ground = read_asc(os.path.join(d, "truth", "ground_height.asc"))
    steps = [-7.5 + 0.5 * k for k in range(30)]
    queries = [(x, y) for x in steps for y in steps if (vegetation(x, y) or 0.0) > 0.1]
    with open(os.path.join(d, "q.csv"), "w") as q:
        q.write("x,y\n")
        for x, y in queries:
            q.write("%r,%r\n" % (x, y))
    run([PERRT, "estimate", "--config", os.path.join(d, "scene.cfg"), "--map", os.path.join(d, "map.pcd"),
         "--trajectory", os.path.join(d, "trajectory.tum"), "--queries", os.path.join(d, "q.csv"),
         "--out", os.path.join(d, "e.csv"), "--set", "support_floor_rank=0"])
    grid = read_pcd_grid(os.path.join(d, "map.pcd"))
    for r in csv.DictReader(open(os.path.join(d, "e.csv"))):
        x, y, z = float(r["x"]), float(r["y"]), float(r["z"])
        if math.isnan(z) or r["obstacle"] not in ("0", "false"):
            continue
        roll, pitch = float(r["roll"]), float(r["pitch"])
        n = (math.sin(pitch) * math.cos(roll), -math.sin(roll), math.cos(pitch) * math.cos(roll))  # REP-103, yaw 0
        heights = sorted(((px - x) * n[0] + (py - y) * n[1]) / n[2] + (pz - z) for px, py, pz in disc(grid, x, y))
        truth = ground(x, y)
        moved = {}
        for k, margin in SETTINGS:
            low = heights[k - 1] if len(heights) >= k else 0.0
            moved[(k, margin)] = z + (low + margin if low < -margin else 0.0) - truth
        rows.append((preset, vegetation(x, y), z - truth, moved))


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else float("nan")


def main():
    presets = (sys.argv[1] if len(sys.argv) > 1 else "hillside,garden,park").split(",")
    seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    rows = []
    for preset in presets:
        for seed in range(1, seeds + 1):
            study_scene(preset, seed, rows)
    print("| presets | points (> 0.3 m) | off: z RMSE (cm), all / > 0.3 m | "
          + " | ".join("k %d, margin %.2f m: all / > 0.3 m (moved)" % s for s in SETTINGS) + " |")
    print("| --- " * (3 + len(SETTINGS)) + "|")
    for group in presets + ["all"]:
        rs = [r for r in rows if group in ("all", r[0])]
        deep = [r for r in rs if r[1] > 0.3]
        cells = ["%.2f / %.2f (%d)" % (100 * rms([r[3][s] for r in rs]), 100 * rms([r[3][s] for r in deep]),
                                       sum(1 for r in rs if r[3][s] != r[2])) for s in SETTINGS]
        print("| %s | %d (%d) | %.2f / %.2f | %s |" % (group, len(rs), len(deep), 100 * rms([r[2] for r in rs]),
                                                      100 * rms([r[2] for r in deep]), " | ".join(cells)))


if __name__ == "__main__":
    main()
