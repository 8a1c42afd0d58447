#!/usr/bin/env bash
# Installs the Debian 12 packages csph needs, if any is missing. Idempotent; quiet when all is there.
set -euo pipefail
PKGS=(build-essential cmake pkg-config
      libvtk9-dev libeigen3-dev libcli11-dev nlohmann-json3-dev catch2
      libosmesa6-dev libpng-dev libgsl-dev libomp-dev ffmpeg fonts-dejavu-core)
# `setup.sh --fuzz`: also clang and its libFuzzer runtime (scripts/fuzz.sh).
[ "${1:-}" = "--fuzz" ] && PKGS+=(clang libclang-rt-14-dev)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "csph setup: installing ${missing[*]}" >&2
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
