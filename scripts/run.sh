#!/usr/bin/env bash
# Installs what is missing, builds texstitch, and opens the editor on the bundled sample
# (resources/samples/cesium-man/tattoo.json). Without a display (a headless machine, CI), it
# renders the editor offscreen into out/editor.png instead and says so.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build --target texstitch
sample=resources/samples/cesium-man/tattoo.json
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec ./build/app/texstitch "$sample"
fi
mkdir -p out
./build/app/texstitch --screenshot out/editor.png --select 0 "$sample"
echo "texstitch: no display here, so the editor was rendered offscreen into out/editor.png"
echo "           (on a desktop this opens the window; or run: xvfb-run build/app/texstitch $sample)"
