// `texstitch --screenshot`: the whole editor, ImGui included, rendered into an EGL pbuffer-less
// (surfaceless) context through GLVND, so it runs without a display (Mesa's llvmpipe on a
// headless machine, the GPU's driver elsewhere), and written as a PNG.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <imgui.h>

#include <cstdio>
#include <cstring>

#include <glm/glm.hpp>

#include "texstitch/io/text.h"
#include "bake.h"
#include "editor/editor.h"
#include "host.h"
#include "texstitch/io/image_io.h"

namespace texstitch::app {

namespace {

class EglContext {
  public:
    EglContext() {
        auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (get_display)
            display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display_ == EGL_NO_DISPLAY) display_ = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        EGLint major = 0, minor = 0;
        if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor)) {
            error_ = "no EGL display";
            return;
        }
        if (!eglBindAPI(EGL_OPENGL_API)) {
            error_ = "EGL cannot bind desktop OpenGL";
            return;
        }
        const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        eglChooseConfig(display_, config_attributes, &config, 1, &count);
        const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                             3,
                                             EGL_CONTEXT_MINOR_VERSION,
                                             3,
                                             EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                             EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                             EGL_NONE};
        context_ = eglCreateContext(display_, count > 0 ? config : EGL_NO_CONFIG_KHR,
                                    EGL_NO_CONTEXT, context_attributes);
        if (context_ == EGL_NO_CONTEXT) {
            error_ = "EGL cannot create an OpenGL 3.3 core context";
            return;
        }
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            error_ = "EGL cannot make the context current without a surface";
            return;
        }
        ok_ = true;
    }
    ~EglContext() {
        if (display_ != EGL_NO_DISPLAY) {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
            eglTerminate(display_);
        }
    }
    bool ok() const { return ok_; }
    const std::string& error() const { return error_; }

  private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    bool ok_ = false;
    std::string error_;
};

// Runs the editor into the bound framebuffer `fbo` and writes what it shows.
int draw_and_write(const ScreenshotOptions& options, GLuint fbo) {
    editor::Editor editor;
    const std::string err = editor.init();
    if (!err.empty()) {
        std::fputs((io::printable("texstitch: --screenshot: " + err) + "\n").c_str(), stderr);
        return kExitWriteFailed;
    }
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(options.width), static_cast<float>(options.height));
    io.DeltaTime = 1.0f / 60.0f;
    io.MousePos = ImVec2(-1.0f, -1.0f);
    editor.frame();  // lays the panels out, so the viewport's size is known
    if (!options.input.empty()) {
        const std::string e = editor.open(options.input);
        if (!e.empty()) {
            std::fputs((io::printable("texstitch: " + e) + "\n").c_str(), stderr);
            return kExitBadInput;  // nothing written for a file that would not open
        }
    }
    if (options.has_view && editor.document().loaded()) {
        editor.camera().yaw = glm::radians(options.yaw_degrees);
        editor.camera().pitch = glm::radians(options.pitch_degrees);
        editor.frame_model();
    }
    if (options.select >= 0) editor.select(options.select);
    editor.camera().distance /= options.zoom;
    editor.set_boxes_shown(options.boxes);
    for (int i = 0; i < 3; ++i) {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        editor.frame();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    const Image shot = engine::read_framebuffer(options.width, options.height);
    io::ImageFileInfo like;
    like.format = "png";
    like.extension = ".png";
    like.file_type = "uint8";
    like.colour_space = "sRGB";
    const std::string w = io::write_image_atomic(options.out, shot, like);
    if (!w.empty()) {
        std::fputs((io::printable("texstitch: " + w) + "\n").c_str(), stderr);
        return kExitWriteFailed;
    }
    return kExitOk;
}

}  // namespace

int run_screenshot(const ScreenshotOptions& options) {
    EglContext egl;
    if (!egl.ok()) {
        std::fputs((io::printable("texstitch: --screenshot: " + egl.error()) + "\n").c_str(), stderr);
        return kExitWriteFailed;
    }
    GLuint fbo = 0, colour = 0, depth = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &colour);
    glBindRenderbuffer(GL_RENDERBUFFER, colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, options.width, options.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, options.width, options.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (!complete)
        std::fprintf(stderr, "texstitch: --screenshot: cannot make a %dx%d framebuffer\n",
                     options.width, options.height);
    const int code = complete ? draw_and_write(options, fbo) : kExitWriteFailed;
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &colour);
    glDeleteRenderbuffers(1, &depth);
    return code;
}

}  // namespace texstitch::app
