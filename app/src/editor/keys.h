// texstitch editor: the key codes the editor reads from ImGuiIO (io.KeysDown, ImGui::IsKeyPressed).
// They are GLFW's, which ImGui's GLFW backend indexes io.KeysDown with; host_glfw.cpp checks that
// they agree. A letter's code is its upper-case ASCII ('A' is 65), as in GLFW.
#pragma once

namespace texstitch::editor {

inline constexpr int kKeySpace = 32;
inline constexpr int kKeyEscape = 256;
inline constexpr int kKeyEnter = 257;
inline constexpr int kKeyTab = 258;
inline constexpr int kKeyBackspace = 259;
inline constexpr int kKeyInsert = 260;
inline constexpr int kKeyDelete = 261;
inline constexpr int kKeyRight = 262;
inline constexpr int kKeyLeft = 263;
inline constexpr int kKeyDown = 264;
inline constexpr int kKeyUp = 265;
inline constexpr int kKeyPageUp = 266;
inline constexpr int kKeyPageDown = 267;
inline constexpr int kKeyHome = 268;
inline constexpr int kKeyEnd = 269;
inline constexpr int kKeyKeypadEnter = 335;

}  // namespace texstitch::editor
