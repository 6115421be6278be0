#!/usr/bin/env bash
# Installs what texstitch needs on Debian 12 from Debian's own packages (only what is missing).
# Runs apt-get through sudo when not root.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libtinyobjloader-dev libassimp-dev libopenimageio-dev openimageio-tools
  libglfw3-dev libimgui-dev libosmesa6-dev libegl-dev libopengl-dev xvfb xdotool fonts-dejavu-core
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
)
# Only for scripts/farm-test.sh (`scripts/deps.sh --farm`): a single-node Slurm on this machine.
FARM_PACKAGES=(slurm-wlm munge)
if [ "${1:-}" = "--farm" ]; then PACKAGES=("${FARM_PACKAGES[@]}"); fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "texstitch: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
