#version 330 core
// The model in scene space, with the base-colour and normal-map UVs (KHR_texture_transform
// applied on the CPU).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec2 a_normal_uv;
layout(location = 4) in vec4 a_tangent;  // the normal map's tangent, w = handedness
layout(location = 5) in vec2 a_metal_rough_uv;
layout(location = 6) in vec2 a_occlusion_uv;
layout(location = 7) in vec2 a_emissive_uv;

uniform mat4 u_view_projection;

out vec3 v_normal;
out vec2 v_uv;
out vec2 v_normal_uv;
out vec3 v_position;
out vec4 v_tangent;
out vec2 v_metal_rough_uv;
out vec2 v_occlusion_uv;
out vec2 v_emissive_uv;

void main() {
    v_normal = a_normal;
    v_uv = a_uv;
    v_normal_uv = a_normal_uv;
    v_position = a_position;
    v_tangent = a_tangent;
    v_metal_rough_uv = a_metal_rough_uv;
    v_occlusion_uv = a_occlusion_uv;
    v_emissive_uv = a_emissive_uv;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
