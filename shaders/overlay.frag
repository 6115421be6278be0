#version 330 core
// Colours arrive sRGB-encoded (as the framebuffer holds them). A texture, when bound, is either
// an sRGB texture (sampling returns linear light, encoded again here) or raw data shown as is.
in vec2 v_uv;
in vec4 v_colour;

uniform sampler2D u_texture;
uniform int u_texture_mode;  // 0 none, 1 sRGB colour texture, 2 raw data texture
uniform vec4 u_tint;         // multiplies the result (sRGB rgb, alpha)

out vec4 frag_color;

vec3 linear_to_srgb(vec3 l) {
    vec3 lo = l * 12.92;
    vec3 hi = 1.055 * pow(l, vec3(1.0 / 2.4)) - 0.055;
    return mix(hi, lo, vec3(lessThanEqual(l, vec3(0.0031308))));
}

void main() {
    vec4 c = v_colour;
    if (u_texture_mode != 0) {
        vec4 t = texture(u_texture, v_uv);
        if (u_texture_mode == 1) t.rgb = linear_to_srgb(clamp(t.rgb, 0.0, 1.0));
        c *= t;
    }
    frag_color = c * u_tint;
}
