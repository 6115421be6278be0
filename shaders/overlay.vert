#version 330 core
// Lines and flat shapes drawn over the model: the grid, the wireframe, highlighted faces, the
// texture cube, and the texture view's quad and UV wireframe.
layout(location = 0) in vec3 a_position;
// uv and colour sit at 14 and 15, past every attribute of the meshes' vertex arrays (0-7), so
// that this program can also draw those arrays with a constant colour.
layout(location = 14) in vec2 a_uv;
layout(location = 15) in vec4 a_colour;

uniform mat4 u_matrix;

out vec2 v_uv;
out vec4 v_colour;

void main() {
    v_uv = a_uv;
    v_colour = a_colour;
    gl_Position = u_matrix * vec4(a_position, 1.0);
}
