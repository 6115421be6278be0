#include "editor/input_queue.h"

#include <imgui.h>

#include <cmath>

namespace texstitch::editor {

namespace {

// GLFW's codes of the modifier keys.
constexpr int kLeftShift = 340, kLeftControl = 341, kLeftAlt = 342, kLeftSuper = 343;
constexpr int kRightShift = 344, kRightControl = 345, kRightAlt = 346, kRightSuper = 347;

}  // namespace

void InputQueue::key(int code, bool down) {
    if (code < 0 || code >= static_cast<int>(keys_.size())) return;
    Event e;
    e.kind = Kind::Key;
    e.code = code;
    e.down = down;
    events_.push_back(e);
}

void InputQueue::character(unsigned int c) {
    Event e;
    e.kind = Kind::Char;
    e.c = c;
    events_.push_back(e);
}

void InputQueue::button(int b, bool down, double time) {
    if (b < 0 || b >= static_cast<int>(buttons_.size())) return;
    Event e;
    e.kind = Kind::Button;
    e.code = b;
    e.down = down;
    e.time = time;
    events_.push_back(e);
}

void InputQueue::cursor(float x, float y) {
    Event e;
    e.kind = Kind::Cursor;
    e.x = x;
    e.y = y;
    events_.push_back(e);
}

void InputQueue::cursor_left() {
    cursor(-3.4e38f, -3.4e38f);
}

void InputQueue::wheel(float dx, float dy) {
    Event e;
    e.kind = Kind::Wheel;
    e.x = dx;
    e.y = dy;
    events_.push_back(e);
}

void InputQueue::feed(ImGuiIO& io) {
    std::array<bool, 512> key_changed{};
    std::array<bool, 5> button_changed{};
    bool any_button = false;
    bool double_click = false;
    while (!events_.empty()) {
        const Event& e = events_.front();
        if (e.kind == Kind::Key) {
            if (keys_[static_cast<std::size_t>(e.code)] != e.down) {
                if (key_changed[static_cast<std::size_t>(e.code)]) break;  // the next frame's
                key_changed[static_cast<std::size_t>(e.code)] = true;
                keys_[static_cast<std::size_t>(e.code)] = e.down;
            }
        } else if (e.kind == Kind::Button) {
            const auto b = static_cast<std::size_t>(e.code);
            if (buttons_[b] != e.down) {
                if (button_changed[b]) break;
                button_changed[b] = true;
                any_button = true;
                buttons_[b] = e.down;
                if (e.down) {
                    const bool near = std::hypot(x_ - press_x_[b], y_ - press_y_[b]) <=
                                      kDoubleClickPixels;
                    if (near && e.time - press_time_[b] <= kDoubleClickSeconds) {
                        double_click = true;
                        press_time_[b] = -1e9;  // a third press starts a new pair
                    } else {
                        press_time_[b] = e.time;
                    }
                    press_x_[b] = x_;
                    press_y_[b] = y_;
                }
            }
        } else if (e.kind == Kind::Cursor) {
            // A press or release happens where the cursor was: moves after it wait.
            if (any_button) break;
            x_ = e.x;
            y_ = e.y;
        } else if (e.kind == Kind::Wheel) {
            io.MouseWheelH += e.x;
            io.MouseWheel += e.y;
        } else {
            io.AddInputCharacter(e.c);
        }
        events_.pop_front();
    }
    for (std::size_t k = 0; k < keys_.size(); ++k) io.KeysDown[k] = keys_[k];
    for (std::size_t b = 0; b < buttons_.size(); ++b) io.MouseDown[b] = buttons_[b];
    io.MousePos = ImVec2(x_, y_);
    io.KeyCtrl = keys_[kLeftControl] || keys_[kRightControl];
    io.KeyShift = keys_[kLeftShift] || keys_[kRightShift];
    io.KeyAlt = keys_[kLeftAlt] || keys_[kRightAlt];
    io.KeySuper = keys_[kLeftSuper] || keys_[kRightSuper];
    // ImGui tells a double-click by the frames' time between two presses; at a few frames a
    // second that is never short enough. The events' own times decide instead: this frame's
    // press counts as the second of a pair exactly when it came soon enough after the first.
    io.MouseDoubleClickTime = double_click ? 1e9f : 0.0f;
}

}  // namespace texstitch::editor
