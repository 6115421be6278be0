// The editor in a GLFW window. Dear ImGui's GLFW backend turns the window's events into ImGuiIO;
// the Editor reads nothing else, which is what lets the offscreen tests drive it the same way.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <cstdio>
#include <string>
#include <vector>

#include "editor/editor.h"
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

void on_drop(GLFWwindow* window, int count, const char** paths) {
    auto* editor = static_cast<editor::Editor*>(glfwGetWindowUserPointer(window));
    std::vector<std::string> files(paths, paths + count);
    editor->drop_files(files);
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
            ImGui_ImplGlfw_InitForOpenGL(window, true);
            glfwSetWindowUserPointer(window, &editor);
            glfwSetDropCallback(window, on_drop);
            if (!input.empty()) editor.open(input);
            std::string title;
            while (!editor.quit_confirmed()) {
                const ImGuiIO& io = ImGui::GetIO();
                const bool busy = io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2] ||
                                  editor.following_camera();
                if (busy)
                    glfwPollEvents();
                else
                    glfwWaitEventsTimeout(0.25);  // idle: no frames burnt while nothing happens
                if (glfwWindowShouldClose(window)) {
                    glfwSetWindowShouldClose(window, GLFW_FALSE);
                    editor.request_quit();
                }
                ImGui_ImplGlfw_NewFrame();
                editor.frame();
                glfwSwapBuffers(window);
                const std::string t = editor.window_title();
                if (t != title) {
                    title = t;
                    glfwSetWindowTitle(window, title.c_str());
                }
            }
            ImGui_ImplGlfw_Shutdown();
        }
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}

}  // namespace texstitch::app
