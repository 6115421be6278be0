// The editor in a GLFW window. The window's input events go, in order, into an InputQueue
// (editor/input_queue.h), which feeds ImGuiIO one transition per key and button a frame, so a
// press shorter than a frame still reaches the editor; Dear ImGui's GLFW backend does the rest
// (display size, time, cursors, focus). The Editor reads nothing but ImGuiIO, which is what
// lets the offscreen tests drive it the same way.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "editor/editor.h"
#include "editor/input_queue.h"
#include "editor/keys.h"
#include "host.h"
#include "texstitch/io/text.h"

namespace texstitch::app {

namespace {

// The editor reads io.KeysDown by the codes ImGui's GLFW backend writes there: GLFW's.
static_assert(editor::kKeySpace == GLFW_KEY_SPACE && editor::kKeyEscape == GLFW_KEY_ESCAPE &&
              editor::kKeyEnter == GLFW_KEY_ENTER && editor::kKeyTab == GLFW_KEY_TAB &&
              editor::kKeyBackspace == GLFW_KEY_BACKSPACE &&
              editor::kKeyInsert == GLFW_KEY_INSERT && editor::kKeyDelete == GLFW_KEY_DELETE &&
              editor::kKeyRight == GLFW_KEY_RIGHT && editor::kKeyLeft == GLFW_KEY_LEFT &&
              editor::kKeyDown == GLFW_KEY_DOWN && editor::kKeyUp == GLFW_KEY_UP &&
              editor::kKeyPageUp == GLFW_KEY_PAGE_UP &&
              editor::kKeyPageDown == GLFW_KEY_PAGE_DOWN && editor::kKeyHome == GLFW_KEY_HOME &&
              editor::kKeyEnd == GLFW_KEY_END && editor::kKeyKeypadEnter == GLFW_KEY_KP_ENTER &&
              GLFW_KEY_A == 'A' && GLFW_KEY_Z == 'Z');

void on_glfw_error(int code, const char* text) {
    std::fputs((io::printable("texstitch: GLFW error " + std::to_string(code) + ": " +
                              (text ? text : "")) +
                "\n")
                   .c_str(),
               stderr);
}

// What the window's callbacks reach.
struct WindowState {
    editor::Editor* editor = nullptr;
    editor::InputQueue input;
};

WindowState& state_of(GLFWwindow* window) {
    return *static_cast<WindowState*>(glfwGetWindowUserPointer(window));
}

void on_drop(GLFWwindow* window, int count, const char** paths) {
    std::vector<std::string> files(paths, paths + count);
    state_of(window).editor->drop_files(files);
}

void on_key(GLFWwindow* window, int key, int, int action, int) {
    if (action == GLFW_PRESS || action == GLFW_RELEASE)
        state_of(window).input.key(key, action == GLFW_PRESS);
}
void on_char(GLFWwindow* window, unsigned int c) {
    state_of(window).input.character(c);
}
void on_button(GLFWwindow* window, int button, int action, int) {
    state_of(window).input.button(button, action == GLFW_PRESS, glfwGetTime());
}
void on_cursor(GLFWwindow* window, double x, double y) {
    state_of(window).input.cursor(static_cast<float>(x), static_cast<float>(y));
}
void on_scroll(GLFWwindow* window, double dx, double dy) {
    state_of(window).input.wheel(static_cast<float>(dx), static_cast<float>(dy));
}
void on_enter(GLFWwindow* window, int entered) {
    ImGui_ImplGlfw_CursorEnterCallback(window, entered);
    if (!entered) state_of(window).input.cursor_left();
}

// TEXSTITCH_SLOW_FRAME_MS=N makes every frame last at least N ms longer: for testing that input
// survives slow frames (tests/e2e/test_window_input.sh).
int slow_frame_ms() {
    const char* v = std::getenv("TEXSTITCH_SLOW_FRAME_MS");
    return v ? std::max(0, std::atoi(v)) : 0;
}

}  // namespace

int run_editor_window(const std::string& input) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) {
        std::fprintf(stderr,
                     "texstitch: cannot open a window (is there a display? On a headless "
                     "machine use `xvfb-run texstitch ...`, or `texstitch --screenshot OUT.png "
                     "...` to render offscreen)\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    GLFWwindow* window = glfwCreateWindow(1600, 1000, "texstitch", nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "texstitch: cannot create an OpenGL 3.3 core window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    int code = 0;
    {
        editor::Editor editor;
        const std::string err = editor.init();
        if (!err.empty()) {
            std::fputs((io::printable("texstitch: " + err) + "\n").c_str(), stderr);
            code = 1;
        } else {
            // The backend's own callbacks would write key state straight into ImGuiIO, where a
            // short press is lost: ours queue it. Focus and monitors stay the backend's.
            ImGui_ImplGlfw_InitForOpenGL(window, false);
            WindowState state;
            state.editor = &editor;
            glfwSetWindowUserPointer(window, &state);
            glfwSetWindowFocusCallback(window, ImGui_ImplGlfw_WindowFocusCallback);
            glfwSetMonitorCallback(ImGui_ImplGlfw_MonitorCallback);
            glfwSetCursorEnterCallback(window, on_enter);
            glfwSetKeyCallback(window, on_key);
            glfwSetCharCallback(window, on_char);
            glfwSetMouseButtonCallback(window, on_button);
            glfwSetCursorPosCallback(window, on_cursor);
            glfwSetScrollCallback(window, on_scroll);
            glfwSetDropCallback(window, on_drop);
            const int slow_ms = slow_frame_ms();
            if (!input.empty()) editor.open(input);
            std::string title;
            while (!editor.quit_confirmed()) {
                const ImGuiIO& io = ImGui::GetIO();
                const bool busy = io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2] ||
                                  editor.following_camera() || state.input.pending();
                if (busy)
                    glfwPollEvents();
                else
                    glfwWaitEventsTimeout(0.25);  // idle: no frames burnt while nothing happens
                if (glfwWindowShouldClose(window)) {
                    glfwSetWindowShouldClose(window, GLFW_FALSE);
                    editor.request_quit();
                }
                ImGui_ImplGlfw_NewFrame();
                state.input.feed(ImGui::GetIO());
                editor.frame();
                glfwSwapBuffers(window);
                if (slow_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(slow_ms));
                const std::string t = editor.window_title();
                if (t != title) {
                    title = t;
                    glfwSetWindowTitle(window, title.c_str());
                }
            }
            ImGui_ImplGlfw_Shutdown();
            glfwSetWindowUserPointer(window, nullptr);
        }
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}

}  // namespace texstitch::app
