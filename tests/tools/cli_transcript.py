#!/usr/bin/env python3
"""Runs `texstitch` through every path of its command line and prints what a pipeline script sees:
for each invocation its arguments, exit code, standard output and standard error.

    tests/tools/cli_transcript.py [TEXSTITCH] [ASSETS] > transcript.txt

Two builds that print the same transcript behave the same on the command line, byte for byte: run
it before and after a change that must not change a message, an exit code or the --json output (a
refactor of the parser, the printer or the loaders) and diff. The work folder, the assets folder
and the repository are printed as $WORK, $ASSETS and $REPO, so two runs compare.

The cases: `info` on every shared model (text and --json) and on glTF files broken in each way the
loader names; `bake` with every option's missing or bad value, the usage errors of both forms, bad
project files, and bakes that succeed, warn, write a model copy, stamp nothing, or cannot write.
"""
import copy
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
BIN = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(REPO, "build/app/texstitch"))
ASSETS = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else os.path.join(REPO, "..", "shared", "assets"))
DETAILS = os.path.join(ASSETS, "details")

MODELS = [
    "Avocado/glTF/Avocado.gltf",
    "BoxTextured/BoxTextured.gltf",
    "CesiumMan/glTF/CesiumMan.gltf",
    "CesiumMan/glTF-Binary/CesiumMan.glb",
    "DamagedHelmet/glTF/DamagedHelmet.gltf",
    "DamagedHelmet/glTF-Binary/DamagedHelmet.glb",
    "Duck/Duck.glb",
    "WaterBottle/glTF/WaterBottle.gltf",
]


def main():
    work = tempfile.mkdtemp(prefix="texstitch-transcript-")
    try:
        run_all(work)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def run_all(work):
    def clean(text):
        return text.replace(work, "$WORK").replace(ASSETS, "$ASSETS").replace(REPO, "$REPO")

    def run(*args):
        r = subprocess.run([BIN, *args], cwd=work, stdin=subprocess.DEVNULL, capture_output=True)
        print("$ texstitch " + clean(" ".join(args)))
        print("exit %d" % r.returncode)
        for name, data in (("stdout", r.stdout), ("stderr", r.stderr)):
            text = clean(data.decode("utf-8", "replace"))
            print("%s: %d lines" % (name, text.count("\n")))
            sys.stdout.write(text if text.endswith("\n") or not text else text + "\n")
        sys.stdout.flush()

    def w(*parts):
        return os.path.join(work, *parts)

    def a(rel):
        return os.path.join(ASSETS, rel)

    def d(rel):
        return os.path.join(DETAILS, rel)

    # The top level and `info`.
    run("--help")
    run("--version")
    run("info")
    run("info", "--frobnicate")
    run("info", "--help")
    run("info", w("absent.glb"))
    run("info", "")
    run("info", w("absent.glb"), "")
    run("info", w("absent.glb"), a("Duck/Duck.glb"))
    run("info", "--json", "--help")
    for rel in MODELS:
        run("info", a(rel))
        run("info", a(rel), "--json")

    # Broken models: BoxTextured (external buffer and image) and CesiumMan (a skin), copied into
    # the work folder and changed one way each.
    box_dir, man_dir = w("box"), w("man")
    shutil.copytree(os.path.dirname(a("BoxTextured/BoxTextured.gltf")), box_dir)
    shutil.copytree(os.path.dirname(a("CesiumMan/glTF/CesiumMan.gltf")), man_dir)
    with open(os.path.join(box_dir, "BoxTextured.gltf")) as f:
        box = json.load(f)
    with open(os.path.join(man_dir, "CesiumMan.gltf")) as f:
        man = json.load(f)

    def broken(name, base, folder, change):
        doc = copy.deepcopy(base)
        text = change(doc)  # a change returns a str to replace the whole file
        doc = text if isinstance(text, str) else doc
        path = os.path.join(folder, name)
        with open(path, "w") as f:
            f.write(doc if isinstance(doc, str) else json.dumps(doc))
        return path

    def setter(*path_and_value):
        *path, value = path_and_value

        def change(doc):
            node = doc
            for key in path[:-1]:
                node = node[key]
            node[path[-1]] = value

        return change

    def required(ext):
        def change(doc):
            doc["extensionsUsed"] = [ext]
            doc["extensionsRequired"] = [ext]

        return change

    def prim(doc):
        return doc["meshes"][0]["primitives"][0]

    def drop_attribute(name):
        return lambda doc: prim(doc)["attributes"].pop(name)

    def sparse(doc):
        doc["accessors"][1]["sparse"] = {
            "count": 1,
            "indices": {"bufferView": 0, "componentType": 5125},
            "values": {"bufferView": 0},
        }

    def image_in_view(length):
        def change(doc):
            doc["bufferViews"].append({"buffer": 0, "byteOffset": 8, "byteLength": length})
            doc["images"][0] = {"bufferView": len(doc["bufferViews"]) - 1, "mimeType": "image/png"}

        return change

    def unused_missing_image(doc):
        doc["images"].append({"uri": "nowhere.png"})

    def three_vertices(doc):  # POSITION and TEXCOORD_0 cut to 3 vertices; the indices reach 23
        doc["accessors"][2]["count"] = 3
        doc["accessors"][3]["count"] = 3

    def second_uv(doc):
        doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 1

    def texture_transform(doc):
        doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
            "KHR_texture_transform": {"offset": [0, 1], "rotation": 1.5, "scale": [0.5, 0.5]}}

    def no_scenes(doc):
        doc.pop("scenes")
        doc.pop("scene", None)

    def two_parents(doc):
        doc["nodes"].append({"children": [1]})
        doc["scenes"][0]["nodes"].append(len(doc["nodes"]) - 1)

    def cycle(doc):
        doc["nodes"].append({"children": [0]})
        doc["nodes"][0]["children"] = doc["nodes"][0].get("children", []) + [len(doc["nodes"]) - 1]

    def no_mesh_nodes(doc):
        for n in doc["nodes"]:
            n.pop("mesh", None)

    def mirrored(doc):
        doc["nodes"][0]["matrix"] = [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]

    def strip(doc):
        prim(doc)["mode"] = 5

    def fan(doc):
        prim(doc)["mode"] = 6

    def no_indices(doc):
        prim(doc).pop("indices")

    box_cases = [
        ("past-end.gltf", setter("accessors", 0, "count", 99999)),
        ("no-view.gltf", setter("accessors", 1, "bufferView", 9)),
        ("no-accessor.gltf", lambda doc: prim(doc)["attributes"].__setitem__("NORMAL", 42)),
        ("wrong-type.gltf", setter("accessors", 1, "type", "VEC2")),
        ("bad-component.gltf", setter("accessors", 1, "componentType", 5130)),
        ("absurd-count.gltf", setter("accessors", 1, "count", 4000000000)),
        ("sparse.gltf", sparse),
        ("indices-range.gltf", three_vertices),
        ("draco.gltf", required("KHR_draco_mesh_compression")),
        ("meshopt.gltf", required("EXT_meshopt_compression")),
        ("basisu.gltf", required("KHR_texture_basisu")),
        ("points.gltf", lambda doc: prim(doc).__setitem__("mode", 0)),
        ("lines.gltf", lambda doc: prim(doc).__setitem__("mode", 1)),
        ("no-position.gltf", drop_attribute("POSITION")),
        ("no-uv.gltf", drop_attribute("TEXCOORD_0")),
        ("no-normal.gltf", drop_attribute("NORMAL")),
        ("uv-count.gltf", setter("accessors", 3, "count", 3)),
        ("second-uv.gltf", second_uv),
        ("transform.gltf", texture_transform),
        ("material.gltf", lambda doc: prim(doc).__setitem__("material", 7)),
        ("texture.gltf", setter("materials", 0, "pbrMetallicRoughness", "baseColorTexture", "index", 7)),
        ("texture-image.gltf", setter("textures", 0, "source", 7)),
        ("texture-basisu.gltf", setter("textures", 0, {"extensions": {"KHR_texture_basisu": {"source": 0}}})),
        ("texture-none.gltf", setter("textures", 0, {})),
        ("missing-image.gltf", setter("images", 0, "uri", "gone.png")),
        ("unused-image.gltf", unused_missing_image),
        ("missing-buffer.gltf", setter("buffers", 0, "uri", "gone.bin")),
        ("image-view.gltf", image_in_view(100000)),
        ("image-view-missing.gltf", lambda doc: doc["images"].__setitem__(0, {"bufferView": 99, "mimeType": "image/png"})),
        ("child.gltf", setter("nodes", 0, "children", [9])),
        ("self.gltf", setter("nodes", 0, "children", [0])),
        ("two-parents.gltf", two_parents),
        ("cycle.gltf", cycle),
        ("scene-node.gltf", setter("scenes", 0, "nodes", [9])),
        ("no-scenes.gltf", no_scenes),
        ("mesh.gltf", setter("nodes", 1, "mesh", 9)),
        ("skin.gltf", setter("nodes", 1, "skin", 9)),
        ("no-meshes.gltf", no_mesh_nodes),
        ("mirrored.gltf", mirrored),
        ("strip.gltf", strip),
        ("fan.gltf", fan),
        ("no-indices.gltf", no_indices),
        ("not-json.gltf", lambda doc: "nope"),
    ]
    # The changes above assume BoxTextured's layout: node 0 holds node 1, which holds the mesh;
    # accessors: 0 indices, 1 NORMAL, 2 POSITION, 3 TEXCOORD_0.
    assert box["nodes"][1]["mesh"] == 0 and box["nodes"][0]["children"] == [1], "BoxTextured changed"
    assert prim(box)["attributes"] == {"NORMAL": 1, "POSITION": 2, "TEXCOORD_0": 3}, "BoxTextured changed"
    for name, change in box_cases:
        run("info", broken(name, box, box_dir, change))
    run("info", broken("transform.gltf", box, box_dir, texture_transform), "--json")

    skinned = next(i for i, n in enumerate(man["nodes"]) if "skin" in n)

    def skin_field(field, value):
        def change(doc):
            doc["skins"][0][field] = value

        return change

    def fewer_matrices(doc):
        acc = doc["skins"][0]["inverseBindMatrices"]
        doc["accessors"][acc]["count"] = 2

    def one_joint(doc):
        doc["skins"][0]["joints"] = doc["skins"][0]["joints"][:1]

    man_cases = [
        ("skin-node.gltf", skin_field("joints", [999])),
        ("skin-ibm.gltf", skin_field("inverseBindMatrices", 999)),
        ("skin-fewer.gltf", fewer_matrices),
        ("skin-joint.gltf", one_joint),
        ("skin-none.gltf", skin_field("inverseBindMatrices", -1)),
        ("skin-missing.gltf", setter("nodes", skinned, "skin", 5)),
        ("no-weights.gltf", drop_attribute("WEIGHTS_0")),
    ]
    for name, change in man_cases:
        run("info", broken(name, man, man_dir, change))
        run("info", broken(name, man, man_dir, change), "--json")

    with open(w("hello.glb"), "w") as f:
        f.write("hello")
    run("info", w("hello.glb"))
    with open(a("Duck/Duck.glb"), "rb") as f:
        duck = f.read()
    for keep in (11, 100, 5000, len(duck) - 1):
        with open(w("cut.glb"), "wb") as f:
            f.write(duck[:keep])
        run("info", w("cut.glb"))
    with open(w("x.fbx"), "w") as f:
        f.write("hello")
    run("info", w("x.fbx"))

    # OBJ.
    shutil.copy(d("TinyGrid.png"), w("grid.png"))
    with open(w("quad.mtl"), "w") as f:
        f.write("newmtl skin\nmap_Kd grid.png\n")
    with open(w("quad.obj"), "w") as f:
        f.write("mtllib quad.mtl\nv -0.5 -0.5 0\nv 0.5 -0.5 0\nv -0.5 0.5 0\nv 0.5 0.5 0\n"
                "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nusemtl skin\nf 1/1 2/2 3/3\nf 3/3 2/2 4/4\n")
    with open(w("nouv.obj"), "w") as f:
        f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    with open(w("bad.obj"), "w") as f:
        f.write("v 0 0 0\nf 1 2 3\n")
    with open(w("lines.obj"), "w") as f:
        f.write("v 0 0 0\nv 1 0 0\nl 1 2\n")
    for obj in ("quad.obj", "nouv.obj", "bad.obj", "lines.obj"):
        run("info", w(obj))
        run("info", w(obj), "--json")

    # `bake`: usage errors, in the order the parser meets them.
    duck_path, bottle = a("Duck/Duck.glb"), a("WaterBottle/glTF/WaterBottle.gltf")
    single = ["--model", duck_path, "--detail", d("orientation_F.png"), "--center", "0.1,0.9,0.5",
              "--size", "0.5,0.5,0.8"]
    run("bake")
    run("bake", "--help")
    run("bake", "-h")
    run("bake", "project.json")
    run("bake", "-o", w("out"))
    run("bake", "--frobnicate", "-o", "x")
    run("bake", "a.json", "b.json", "-o", "x")
    for option in ("-o", "--out", "--gltf", "--threads", "--model", "--detail", "--name", "--target",
                   "--kind", "--strength", "--normal-convention", "--map", "--mask", "--center",
                   "--rotation", "--size", "--opacity", "--blend", "--angle-fade", "--depth-fade",
                   "--padding"):
        run("bake", *single, option)
    bad_values = [
        ("--threads", "0"), ("--threads", "x"), ("--target", "albedo"), ("--kind", "bumpy"),
        ("--kind", "auto"), ("--strength", "-1"), ("--strength", "x"),
        ("--normal-convention", "up"), ("--map", "shiny=x.png"), ("--map", "normal"),
        ("--map", "normal="), ("--map", "auto=x.png"), ("--center", "0,0"), ("--center", "0,0,0,0"),
        ("--center", "0,,0"), ("--center", "0,nan,0"), ("--center", "0,inf,0"), ("--rotation", "0,0,0"),
        ("--rotation", "0,0,0,2"), ("--size", "1,0,1"), ("--size", "1,x,1"), ("--size", "-1,1,1"),
        ("--opacity", "x"), ("--opacity", "3"), ("--blend", "burn"), ("--angle-fade", "10"),
        ("--angle-fade", "80,10"), ("--depth-fade", "x"), ("--depth-fade", "-1"), ("--padding", "-1"),
        ("--padding", "x"), ("--padding", "70000"), ("--padding", ""), ("--kind", "normal"),
    ]
    for option, value in bad_values:
        run("bake", *single, option, value, "-o", w("out-bad"))
    run("bake", "p.json", *single, "-o", w("out-bad"))
    run("bake", "--model", duck_path, "-o", w("out-bad"))
    run("bake", "--detail", d("orientation_F.png"), "-o", w("out-bad"))
    run("bake", "--model", duck_path, "--detail", d("orientation_F.png"), "--size", "1,1,1", "-o", w("out-bad"))
    run("bake", "--model", duck_path, "--detail", d("orientation_F.png"), "--center", "0,0,0", "-o", w("out-bad"))
    run("bake", "--map", "normal=x.png", "-o", w("out-bad"))
    run("bake", *single)
    run("bake", *single, "--mask", "", "-o", w("out-bad"))
    run("bake", "", "-o", w("out-bad"))
    run("bake", "p.json", "", "-o", w("out-bad"))
    run("bake", "--help", "--threads", "0")
    run("bake", "--threads", "0", "--help")
    run("bake", "--center", "0,0,0", "p.json", "-o", w("out-bad"))
    run("bake", *single, "-o", w("out-bad"), "--gltf", w("copy.fbx"))

    # Bad project files.
    def project(name, text):
        with open(w(name), "w") as f:
            f.write(text if isinstance(text, str) else json.dumps(text))
        return w(name)

    run("bake", project("broken.json", '{ "version": 1, '), "-o", w("out-p"))
    run("bake", project("broken.json", '{ "version": 1, '), "-o", w("out-p"), "--json")
    run("bake", project("v2.json", {"version": 2, "model": "m.glb"}), "-o", w("out-p"))
    run("bake", project("nomodel.json", {"version": 1, "model": "absent.glb", "stitches": []}), "-o", w("out-p"))
    run("bake", project("nomodel.json", {"version": 1, "model": "absent.glb", "stitches": []}), "-o", w("out-p"), "--json")
    run("bake", w("absent.json"), "-o", w("out-p"))
    stitch = {"name": "front", "detail": d("orientation_F.png"), "center": [0, 0, 0.5], "size": [1, 1, 0.2]}
    run("bake", project("nodetail.json", {"version": 1, "model": a("BoxTextured/BoxTextured.gltf"),
                                          "stitches": [{**stitch, "detail": "gone.png"}]}), "-o", w("out-p"))
    run("bake", project("warn.json", {"version": 1, "model": a("BoxTextured/BoxTextured.gltf"), "colour": 1,
                                      "stitches": [{**stitch, "sparkle": True}]}), "-o", w("out-warn"))
    run("bake", w("warn.json"), "-o", w("out-warn2"), "--json")
    run("bake", project("hidden.json", {"version": 1, "model": a("BoxTextured/BoxTextured.gltf"),
                                        "stitches": [{**stitch, "visible": False}]}), "-o", w("out-hidden"))
    run("bake", project("empty.json", {"version": 1, "model": a("BoxTextured/BoxTextured.gltf")}), "-o", w("out-empty"), "--json")

    # Bakes that succeed: text and --json, warnings, several maps, threads, a model copy.
    run("bake", *single, "--name", "F", "-o", w("out-duck"))
    run("bake", *single, "--name", "F", "--json", "-o", w("out-duck-json"))
    run("bake", *single, "--threads", "1", "--blend", "multiply", "--padding", "fill", "--no-facing",
        "--no-occlusion", "--opacity", "0.5", "--angle-fade", "40,80", "--depth-fade", "0.3",
        "--rotation", "0,0.2588190,0,0.9659258", "-o", w("out-duck-options"))
    scar = ["--model", bottle, "--detail", d("scar_height.png"), "--target", "normal", "--kind", "height",
            "--strength", "3", "--map", "roughness=" + d("scar_height.png"), "--mask", d("scar_height.png"),
            "--normal-convention", "directx", "--center", "0,0,0.06", "--size", "0.03,0.12,0.05"]
    run("bake", *scar, "-o", w("out-scar"))
    run("bake", *scar, "--json", "-o", w("out-scar-json"))
    run("bake", *single, "--center", "50,50,50", "-o", w("out-miss"))
    run("bake", *single, "--center", "50,50,50", "--json", "-o", w("out-miss-json"))
    run("bake", *single, "--opacity", "0", "-o", w("out-zero"))
    sample = os.path.join(REPO, "resources/samples/cesium-man/tattoo.json")
    run("bake", sample, "-o", w("out-sample"))
    run("bake", sample, "--json", "-o", w("out-sample-json"))
    run("bake", sample, "-o", w("out-sample-gltf"), "--gltf", w("out-sample-gltf/copy.gltf"))
    run("bake", sample, "-o", w("out-sample-glb"), "--gltf", w("out-sample-glb/copy.glb"), "--json")
    run("bake", *single, "-o", w("out-duck-glb"), "--gltf", w("out-duck-glb/copy.glb"))
    run("bake", "--model", w("quad.obj"), "--detail", d("orientation_F.png"), "--center", "0,0,0",
        "--size", "1,1,0.2", "-o", w("out-obj"))
    run("bake", "--model", w("quad.obj"), "--detail", d("orientation_F.png"), "--center", "0,0,0",
        "--size", "1,1,0.2", "-o", w("out-obj2"), "--gltf", w("out-obj2/copy.gltf"))

    # Output folders: the sources' folder, a file in the way, the model copy beside the source.
    for f in ("BoxTextured.gltf", "BoxTextured0.bin", "CesiumLogoFlat.png"):
        shutil.copy(a("BoxTextured/" + f), w(f))
    shutil.copy(d("orientation_F.png"), w("F.png"))
    shot = project("shot.json", {"version": 1, "model": "BoxTextured.gltf", "stitches": [
        {"name": "front", "detail": "F.png", "target": "baseColor", "center": [0, 0, 0.5],
         "rotation": [0, 0, 0, 1], "size": [1, 1, 0.2], "opacity": 1.0}]})
    run("bake", shot, "-o", work)
    run("bake", shot, "-o", work, "--json")
    run("bake", shot, "-o", w("baked"), "--gltf", w("copy.gltf"))
    run("bake", shot, "-o", w("baked2"), "--gltf", w("baked2", "copy.gltf"), "--allow-source-dir")
    run("bake", shot, "--allow-source-dir", "-o", work)
    with open(w("a-file"), "w") as f:
        f.write("in the way")
    run("bake", shot, "-o", w("a-file"))
    run("bake", shot, "-o", w("a-file"), "--json")


if __name__ == "__main__":
    main()
