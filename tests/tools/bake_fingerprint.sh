#!/usr/bin/env bash
# Bakes a fixed set of stitches into every shared model through `texstitch bake` and prints one
# SHA-256 line per output file. Two builds that print the same lines bake byte-identically: run it
# before and after a change that must not change the output (a refactor, a speed-up) and diff.
#
#   tests/tools/bake_fingerprint.sh [TEXSTITCH] [ASSETS] > fingerprint.txt
#
# The stitches cover every code path of a bake: each target channel (colour, normal, data,
# occlusion, emissive), height into a normal map, a detail material with a mask, blend modes, angle
# and depth fades, padding 0 / default / fill, facing and occlusion switched off, turned boxes,
# the glTF copy (.gltf and .glb). Boxes are placed from each model's bounds (`texstitch info --json`).
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${1:-$here/build/app/texstitch}"
assets="${2:-$here/../shared/assets}"
details="$assets/details"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

models=(
  "Avocado/glTF/Avocado.gltf"
  "BoxTextured/BoxTextured.gltf"
  "CesiumMan/glTF/CesiumMan.gltf"
  "CesiumMan/glTF-Binary/CesiumMan.glb"
  "DamagedHelmet/glTF/DamagedHelmet.gltf"
  "DamagedHelmet/glTF-Binary/DamagedHelmet.glb"
  "Duck/Duck.glb"
  "WaterBottle/glTF/WaterBottle.gltf"
)

# Box centre, size and rotation from the bounds: FX,FY,FZ are fractions of the bounds (0..1) for
# the centre, S the box's width and height as a fraction of the largest extent, D its depth.
box_args() {
  local model="$1" fx="$2" fy="$3" fz="$4" s="$5" d="$6"
  "$bin" info "$model" --json | python3 -c '
import json, sys
j = json.load(sys.stdin)
lo, hi = j["boundsMin"], j["boundsMax"]
f = [float(a) for a in sys.argv[1:4]]
c = [lo[i] + f[i] * (hi[i] - lo[i]) for i in range(3)]
ext = max(hi[i] - lo[i] for i in range(3))
s, d = float(sys.argv[4]) * ext, float(sys.argv[5]) * ext
print("--center %.6f,%.6f,%.6f --size %.6f,%.6f,%.6f" % (c[0], c[1], c[2], s, s, d))
' "$fx" "$fy" "$fz" "$s" "$d"
}

n=0
bake() {  # bake MODEL NAME ARGS...
  local model="$1" name="$2"
  shift 2
  n=$((n + 1))
  local out="$work/$n-$name"
  mkdir -p "$out"
  if ! "$bin" bake --model "$model" "$@" -o "$out" >"$out.log" 2>&1; then
    echo "$name: bake failed: $(tail -n 1 "$out.log")"
    return
  fi
  (cd "$out" && find . -type f | LC_ALL=C sort | while read -r f; do
    echo "$name ${f#./} $(sha256sum "$f" | cut -d' ' -f1)"
  done)
}

for rel in "${models[@]}"; do
  model="$assets/$rel"
  m="$(basename "$rel")"
  front=$(box_args "$model" 0.5 0.6 1.0 0.4 0.9)
  side=$(box_args "$model" 0.9 0.5 0.5 0.5 0.9)
  small=$(box_args "$model" 0.5 0.5 1.0 0.12 0.8)
  # 30 degrees about Z, then the box turned to look along -X (from the +X side)
  turned="0.0,0.2588190,0.0,0.9659258"
  side_rot="0.0,0.7071068,0.0,0.7071068"
  bake "$model" "$m:colour" --detail "$details/tattoo_rose.png" $front
  bake "$model" "$m:colour-turned-multiply" --detail "$details/orientation_F.png" $front \
    --rotation "$turned" --blend multiply --angle-fade 40,80 --depth-fade 0.3
  bake "$model" "$m:colour-side-fill" --detail "$details/TinyGrid.png" $side --rotation "$side_rot" \
    --padding fill --no-occlusion
  bake "$model" "$m:colour-everything" --detail "$details/crosshairs_tilesheet_white.png" $front \
    --no-facing --no-occlusion --padding 0 --opacity 0.6 --blend screen
  bake "$model" "$m:colour-small" --detail "$details/gameicon_wrench.png" $small --blend add
  bake "$model" "$m:normal" --detail "$details/scar_normal.png" --target normal $front --rotation "$turned"
  bake "$model" "$m:normal-height" --detail "$details/scar_height.png" --target normal --kind height \
    --strength 3 $small
  bake "$model" "$m:normal-directx" --detail "$details/RibsNormal.png" --target normal \
    --normal-convention directx $side --rotation "$side_rot"
  bake "$model" "$m:material" --detail "$details/scar_height.png" --target normal --kind height \
    --strength 2 --map "roughness=$details/scar_height.png" --map "baseColor=$details/tattoo_rose.png" \
    --mask "$details/scar_height.png" $front
  bake "$model" "$m:roughness" --detail "$details/scar_height.png" --target metallicRoughness \
    --kind roughness $front --blend max
  bake "$model" "$m:metallic" --detail "$details/TinyGrid.png" --target metallicRoughness \
    --kind metallic $side --rotation "$side_rot"
  bake "$model" "$m:occlusion" --detail "$details/scar_height.png" --target occlusion \
    --kind occlusion $front --blend min
  bake "$model" "$m:emissive" --detail "$details/tattoo_rose.png" --target emissive $front
  gltf_out="$work/copy-$n"
  mkdir -p "$gltf_out"
  for ext in gltf glb; do
    if "$bin" bake --model "$model" --detail "$details/tattoo_rose.png" $front -o "$gltf_out/t$ext" \
      --gltf "$gltf_out/copy.$ext" >/dev/null 2>&1; then
      echo "$m:copy.$ext $(sha256sum "$gltf_out/copy.$ext" | cut -d' ' -f1)"
    else
      echo "$m:copy.$ext: bake failed"
    fi
  done
done

# A project with several stitches (stack order, overlap): the bundled sample.
out="$work/sample"
if "$bin" bake "$here/resources/samples/cesium-man/tattoo.json" -o "$out" >/dev/null 2>&1; then
  (cd "$out" && find . -type f | LC_ALL=C sort | while read -r f; do
    echo "sample ${f#./} $(sha256sum "$f" | cut -d' ' -f1)"
  done)
else
  echo "sample: bake failed"
fi
