#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite.
# Arguments go to ctest, e.g. `scripts/test.sh -LE slow` for the quick loop.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
"$root/scripts/build.sh"
ctest --test-dir "$build_dir" --output-on-failure --parallel "$(nproc)" "$@"
