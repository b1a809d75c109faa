#!/usr/bin/env bash
# Installs exactly the Debian bookworm packages the build and the tests need, when any is
# missing. Idempotent and non-interactive; needs root (or sudo) only when it installs.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libboost-dev libboost-program-options-dev libboost-filesystem-dev
  libpcl-dev libompl-dev libfcl-dev
  liblbfgspp-dev nlohmann-json3-dev
  ompl-demos python3
  libgtest-dev libbenchmark-dev
  libcairo2-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
