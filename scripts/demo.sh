#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main demo: the Surf-Plane fitted at a
# point of the real airborne LiDAR sample in shared/data (radius scaled to ~1 pt/m²).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
"$root/scripts/build.sh"
map="${1:-$root/../shared/data/isprs/samp11-utm.pcd}"
ground="${2:-$root/../shared/data/isprs/samp11-utm-ground.pcd}"
# Airborne data, about 1 pt/m²: the disc is 4 m, the inlier band 0.3 m.
echo "Surf-Plane of the full cloud (vegetation, buildings, ground):"
"$build_dir/bin/perrt" surf --map "$map" --x 512800 --y 5403800 --radius 4 --inlier-threshold 0.3
echo "Surf-Plane of the ground-only reference cloud at the same point:"
"$build_dir/bin/perrt" surf --map "$ground" --x 512800 --y 5403800 --radius 4 --inlier-threshold 0.3
