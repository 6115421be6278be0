// texstitch app: the two hosts of the editor. The window (GLFW + GLVND's OpenGL) for artists,
// and an offscreen EGL context for `--screenshot`, which needs no display.
#pragma once

#include <string>

#include "editor/view_options.h"

namespace texstitch::app {

struct ScreenshotOptions {
    std::string out;    // PNG to write
    std::string input;  // model or project to open ("" for the empty editor)
    int width = 1600, height = 1000;
    float yaw_degrees = 0.0f, pitch_degrees = 9.0f;  // the view of the model
    bool has_view = false;
    int select = -1;  // stitch to select (0-based), -1: the editor's default (the top one)
    editor::BoxesShown boxes = editor::BoxesShown::All;
    float zoom = 1.0f;  // > 1 moves the camera closer to what it looks at
};

// Runs the editor in a window until the artist quits. Returns the process exit code.
int run_editor_window(const std::string& input);
// Renders the editor offscreen into a PNG. Returns the process exit code.
int run_screenshot(const ScreenshotOptions& options);

}  // namespace texstitch::app
