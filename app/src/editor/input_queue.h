// texstitch editor: the host's input queue. Dear ImGui 1.86 reads key and button state once a
// frame (io.KeysDown, io.MouseDown), so a key pressed and released between two frames, which a
// slow frame makes likely, would never be seen. The window's callbacks push every event here
// in order instead; each frame feed() hands ImGui what happened since, but at most one
// transition per key and per mouse button: the rest waits for the next frames, which the host
// runs at once while events are pending. Nothing is lost at any frame time.
#pragma once

#include <array>
#include <cstddef>
#include <deque>

struct ImGuiIO;

namespace texstitch::editor {

class InputQueue {
  public:
    // Key codes are GLFW's (editor/keys.h); times are seconds on any steady clock (they decide
    // double-clicks, which ImGui would otherwise measure in frames' time).
    void key(int code, bool down);
    void character(unsigned int c);
    void button(int b, bool down, double time);
    void cursor(float x, float y);
    void cursor_left();
    void wheel(float dx, float dy);

    // Applies this frame's share of the queue to io, after the platform backend's NewFrame and
    // before ImGui::NewFrame: the keys, buttons, modifiers and cursor as of the last event
    // applied, the characters and wheel up to it.
    void feed(ImGuiIO& io);
    // Events still waiting: the host then runs the next frame without waiting for new ones.
    bool pending() const { return !events_.empty(); }
    std::size_t size() const { return events_.size(); }

    // Two presses of a button this close in time and space are a double-click.
    static constexpr double kDoubleClickSeconds = 0.35;
    static constexpr float kDoubleClickPixels = 6.0f;

  private:
    enum class Kind { Key, Char, Button, Cursor, Wheel };
    struct Event {
        Kind kind = Kind::Key;
        int code = 0;
        bool down = false;
        unsigned int c = 0;
        float x = 0.0f, y = 0.0f;
        double time = 0.0;
    };
    std::deque<Event> events_;
    std::array<bool, 512> keys_{};
    std::array<bool, 5> buttons_{};
    float x_ = -3.4e38f, y_ = -3.4e38f;
    // The last press of each button, for double-clicks.
    std::array<double, 5> press_time_{{-1e9, -1e9, -1e9, -1e9, -1e9}};
    std::array<float, 5> press_x_{}, press_y_{};
};

}  // namespace texstitch::editor
