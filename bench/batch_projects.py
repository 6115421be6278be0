#!/usr/bin/env python3
"""Writes N texstitch projects over the shared models (../shared/assets) for the batch benchmark
and the farm test: project_000.json ... in OUT_DIR, and OUT_DIR/list.txt naming them in order.

usage: bench/batch_projects.py N OUT_DIR [ASSETS_DIR] [--light]

--light: only the models with small textures (Duck, BoxTextured, CesiumMan), for quick tests.

Each project is one stitch on one of five models (Duck, BoxTextured, WaterBottle, CesiumMan,
Avocado, in turn), its box nudged a little per project so no two bakes are the same; the models and
details repeat, as they do when a studio re-bakes its assets after a logo change.
"""
import json
import os
import sys

MODELS = [
    # model, detail, center, size
    ("Duck/Duck.glb", "details/orientation_F.png", (0.1, 0.9, 0.5), (0.5, 0.5, 0.8)),
    ("BoxTextured/BoxTextured.gltf", "details/tattoo_rose.png", (0.0, 0.0, 0.5), (1.0, 1.0, 0.2)),
    ("WaterBottle/glTF/WaterBottle.gltf", "details/tattoo_rose.png", (0.0, 0.0, 0.06),
     (0.08, 0.08, 0.05)),
    ("CesiumMan/glTF/CesiumMan.gltf", "details/tattoo_rose.png", (0.0, 1.04, 0.15),
     (0.2, 0.2, 0.3)),
    ("Avocado/glTF/Avocado.gltf", "details/gameicon_wrench.png", (0.0, 0.03, 0.014),
     (0.02, 0.02, 0.02)),
]


def main():
    args = [a for a in sys.argv[1:] if a != "--light"]
    models = MODELS
    if "--light" in sys.argv[1:]:
        models = [m for m in MODELS if m[0].split("/")[0] in ("Duck", "BoxTextured", "CesiumMan")]
    if len(args) < 2:
        sys.exit(__doc__)
    n = int(args[0])
    out = os.path.abspath(args[1])
    here = os.path.dirname(os.path.abspath(__file__))
    assets = os.path.abspath(args[2] if len(args) > 2 else
                             os.path.join(here, "..", "..", "shared", "assets"))
    os.makedirs(out, exist_ok=True)
    names = []
    for i in range(n):
        model, detail, center, size = models[i % len(models)]
        k = i // len(models)
        scale = 1.0 + 0.02 * (k % 5)  # a little larger every round, back after five
        project = {
            "version": 1,
            "model": os.path.join(assets, model),
            "stitches": [{
                "name": "logo %d" % i,
                "detail": os.path.join(assets, detail),
                "center": list(center),
                "rotation": [0, 0, 0, 1],
                "size": [s * scale for s in size],
            }],
        }
        name = "project_%03d.json" % i
        with open(os.path.join(out, name), "w") as f:
            json.dump(project, f, indent=1)
        names.append(name)
    with open(os.path.join(out, "list.txt"), "w") as f:
        f.write("".join(name + "\n" for name in names))


if __name__ == "__main__":
    main()
