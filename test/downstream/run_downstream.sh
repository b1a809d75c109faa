#!/usr/bin/env bash
# run_downstream.sh BUILD_DIR PROJECT_DIR WORK_DIR
set -euo pipefail
build="$1"; project="$2"; work="$3"
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$project" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" --parallel 2
plugins=$(find "$work/prefix" -type d -path "*pe_rrtstar/plugins")
test -n "$plugins"
"$work/build/downstream_demo" "$plugins"
test -x "$work/prefix/bin/perrt"
"$work/prefix/bin/perrt" --version
# The installed program finds the installed plugin by itself.
"$work/prefix/bin/perrt" planners | grep -q "PERRTstar"
