#!/usr/bin/env bash
# Installs what is missing, builds texstitch, and runs it on the bundled sample: until the editor
# lands, that is `texstitch bake` of resources/samples/cesium-man/tattoo.json into out/sample/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build --target texstitch
./build/app/texstitch bake resources/samples/cesium-man/tattoo.json -o out/sample
echo "texstitch: the stitched texture is in out/sample/ (the sample's sources are untouched)"
