#!/usr/bin/env bash
# What each estimator makes of vegetation (docs/table1.md): N seeded query points uniform
# over a scene's planning bounds, estimated with `perrt estimate` in pe and in pf mode, binned
# by the ground truth's vegetation height there. Prints, per bin, the median tau of each
# mode, the share each calls an obstacle, their median var_z, and pe's median vegetation
# depth h and its median error against the truth (where h is finite). Points without a
# surface (z NaN) in either mode are left out.
#   scripts/tau-by-vegetation.sh [CONFIG=examples/hillside.cfg] [N=4000] [SEED=1]
# The scene is generated first if missing (`perrt plan` does that; PERRT selects the program).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
perrt="${PERRT:-$root/build/bin/perrt}"
config="$(realpath "${1:-$root/examples/hillside.cfg}")"
count="${2:-4000}"
seed="${3:-1}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
dir="$(dirname "$config")"

value() {  # value SECTION KEY: the first `KEY = VALUE` of [SECTION] in the configuration
  awk -v s="[$1]" -v k="$2" '$0 == s {in_s = 1; next} /^\[/ {in_s = 0}
    in_s && $1 == k && $2 == "=" {print $3; exit}' "$config"
}
map="$dir/$(value problem map)"
trajectory="$dir/$(value problem trajectory)"
vegetation="$dir/$(value scene vegetation_height)"
if [[ ! -f "$map" || ! -f "$vegetation" ]]; then
  (cd "$work" && "$perrt" plan "$config" --set planner.time_limit=0.1 >/dev/null)
fi
python3 - "$work/queries.csv" "$count" "$seed" "$(value problem bounds.low.x)" "$(value problem bounds.low.y)" \
  "$(value problem bounds.high.x)" "$(value problem bounds.high.y)" <<'EOF'
import random, sys
out, n, seed, lx, ly, hx, hy = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), *map(float, sys.argv[4:8])
rng = random.Random(seed)
with open(out, "w") as f:
    f.write("x,y\n")
    for _ in range(n):
        f.write("%.4f,%.4f\n" % (rng.uniform(lx, hx), rng.uniform(ly, hy)))
EOF
for mode in pe pf; do
  "$perrt" estimate --config "$config" --map "$map" --trajectory "$trajectory" --queries "$work/queries.csv" \
    --out "$work/$mode.csv" --mode "$mode" >/dev/null 2>&1
done
python3 - "$vegetation" "$work/pe.csv" "$work/pf.csv" <<'EOF'
import csv, math, statistics, sys
veg_path, pe_path, pf_path = sys.argv[1:4]
with open(veg_path) as f:
    header = {}
    for _ in range(6):
        key, value = f.readline().split()
        header[key.lower()] = float(value)
    grid = [list(map(float, line.split())) for line in f if line.strip()]
rows, cols, cell = int(header["nrows"]), int(header["ncols"]), header["cellsize"]
x0, y0 = header["xllcenter"], header["yllcenter"]
def vegetation(x, y):
    c, r = round((x - x0) / cell), rows - 1 - round((y - y0) / cell)
    return grid[r][c] if 0 <= r < rows and 0 <= c < cols else math.nan
pe, pf = list(csv.DictReader(open(pe_path))), list(csv.DictReader(open(pf_path)))
bins = [(0.0, 0.001), (0.001, 0.10), (0.10, 0.15), (0.15, 0.20), (0.20, 0.25), (0.25, 0.30), (0.30, 10.0)]
print("| true vegetation (m) | points | tau pe | tau pf | obstacle pe | obstacle pf | var_z pe (m²) | var_z pf (m²) "
      "| h pe (m) | h pe − true (m) |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for lo, hi in bins:
    sel = [i for i in range(len(pe)) if lo <= vegetation(float(pe[i]["x"]), float(pe[i]["y"])) < hi
           and math.isfinite(float(pe[i]["z"])) and math.isfinite(float(pf[i]["z"]))]
    if not sel:
        continue
    def med(table, key):  # over the finite values (h is NaN where pe has no Surf-Plane)
        values = [float(table[i][key]) for i in sel if math.isfinite(float(table[i][key]))]
        return statistics.median(values) if values else math.nan
    share = lambda table: sum(int(table[i]["obstacle"]) for i in sel) / len(sel)
    error = [float(pe[i]["h"]) - vegetation(float(pe[i]["x"]), float(pe[i]["y"])) for i in sel
             if math.isfinite(float(pe[i]["h"]))]
    label = "0" if hi <= 0.001 else ("> %.2f" % lo if hi > 1.0 else "%.2f–%.2f" % (lo, hi))
    print("| %s | %d | %.3f | %.3f | %.2f | %.2f | %.5f | %.5f | %.3f | %.3f |" % (
        label, len(sel), med(pe, "tau"), med(pf, "tau"), share(pe), share(pf), med(pe, "var_z"), med(pf, "var_z"),
        med(pe, "h"), statistics.median(error) if error else math.nan))
EOF
