// texstitch app: what the command line prints, for people (standard error) and for scripts
// (--json, standard output); docs/command-line.md describes both.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "bake.h"
#include "texstitch/io/model.h"

namespace texstitch::app {

// A finished bake. With `as_json`: the summary (ok, model, stitches, outputs, gltf, warnings) as
// one JSON document on standard output. On standard error, one line each: the loader's and the
// project's warnings, then per stitch its warnings; without `as_json` also per stitch the faces
// selected and texels written, each file written, or that nothing changed.
// Writes `text` and a newline to `to` as one line of valid UTF-8: control bytes and bytes that
// are not UTF-8 (a file's own, quoted in a message) are escaped as \xNN (io::printable). Every
// line the command line prints goes through it.
void print_line(std::FILE* to, const std::string& text);

void print_bake_result(const BakeResult& result, bool as_json);

// The --json summary of a finished bake: ok, model, stitches, texelsPadded, outputs, gltf,
// warnings.
nlohmann::json bake_summary_json(const BakeResult& result);

// A bake that failed with `error`, one line: "texstitch bake: ERROR" on standard error and, with
// `as_json`, {"ok": false, "error", "exitCode"} on standard output.
void print_bake_error(const std::string& error, ExitCode code, bool as_json);

// `texstitch info`: the model's triangles, primitives, scene-space bounds, images and (in JSON)
// materials, on standard output; without `as_json` also the loader's warnings on standard error.
// `path` is the model as given.
void print_model_info(const std::string& path, const io::Model& model, bool as_json);

}  // namespace texstitch::app
