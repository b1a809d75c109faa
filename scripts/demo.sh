#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main demo: PE-RRT* plans across a
# generated 30 m × 30 m vegetated hillside. Outputs (path.csv, report.json, map.png,
# path.ply) go to demo-output/ (or the directory given as the first argument).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
"$root/scripts/build.sh"
out="${1:-$root/demo-output}"
mkdir -p "$out"
cd "$out"
"$build_dir/bin/perrt" plan
