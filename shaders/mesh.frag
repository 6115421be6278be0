#version 330 core
// Base colour (and the tangent-space normal map, when the material has one) under a simple key +
// fill light, or unlit. Written sRGB-encoded: the framebuffer is treated as 8-bit sRGB whatever
// the context provides, so a window and an OSMesa buffer show the same bytes.
in vec3 v_normal;
in vec2 v_uv;
in vec2 v_normal_uv;
in vec3 v_position;
in vec4 v_tangent;
in vec2 v_metal_rough_uv;
in vec2 v_occlusion_uv;
in vec2 v_emissive_uv;

uniform sampler2D u_base_color;  // an sRGB texture: sampling returns linear values
uniform sampler2D u_normal_map;  // raw data, glTF convention (+X right, +Y up, OpenGL)
uniform bool u_has_texture;
uniform bool u_has_normal_map;
uniform sampler2D u_metal_rough;  // raw data: roughness in G, metallic in B
uniform sampler2D u_occlusion;    // raw data: occlusion in R
uniform sampler2D u_emissive;     // an sRGB texture
uniform bool u_has_metal_rough;
uniform bool u_has_occlusion;
uniform bool u_has_emissive;
uniform vec4 u_base_factor;      // linear
uniform bool u_lit;
uniform vec3 u_eye;

out vec4 frag_color;

vec3 linear_to_srgb(vec3 l) {
    vec3 lo = l * 12.92;
    vec3 hi = 1.055 * pow(l, vec3(1.0 / 2.4)) - 0.055;
    return mix(hi, lo, vec3(lessThanEqual(l, vec3(0.0031308))));
}

// The normal map's tangent frame from the vertex tangents (the file's TANGENT, or MikkTSpace-
// style ones made on load): T along +u, B = w * cross(N, T) along -v, as the stitch uses it.
vec3 perturb(vec3 n, vec4 tangent, vec3 sample_rgb) {
    vec3 t = tangent.xyz - n * dot(n, tangent.xyz);
    if (dot(t, t) <= 1e-12) return n;
    t = normalize(t);
    vec3 b = (tangent.w < 0.0 ? -1.0 : 1.0) * cross(n, t);
    vec3 m = sample_rgb * 2.0 - 1.0;
    return normalize(mat3(t, b, n) * m);
}

void main() {
    vec4 base = u_base_factor;
    if (u_has_texture) base *= texture(u_base_color, v_uv);
    vec3 colour = base.rgb;
    if (u_lit) {
        vec3 n = normalize(v_normal);
        vec3 to_eye = normalize(u_eye - v_position);
        bool back = dot(n, to_eye) < 0.0;
        if (u_has_normal_map) n = perturb(n, v_tangent, texture(u_normal_map, v_normal_uv).rgb);
        if (back) n = -n;  // light both sides, as artists expect of thin shells
        vec3 key = normalize(to_eye + vec3(0.3, 0.6, 0.2));
        float diffuse = max(dot(n, key), 0.0);
        float fill = 0.5 + 0.5 * n.y;
        float ambient = 0.25 * fill;
        // Occlusion darkens the fill light only, as glTF viewers do.
        if (u_has_occlusion) ambient *= texture(u_occlusion, v_occlusion_uv).r;
        colour = base.rgb * (ambient + 0.85 * diffuse);
        if (u_has_metal_rough) {
            // A highlight whose size and strength follow the roughness, tinted by the base
            // colour where the surface is metal: enough to see a stamped roughness or metallic
            // change, not a physically based renderer.
            vec2 mr = texture(u_metal_rough, v_metal_rough_uv).gb;
            float smooth_ = 1.0 - mr.x;
            vec3 h = normalize(key + to_eye);
            float spec = pow(max(dot(n, h), 0.0), mix(4.0, 256.0, smooth_ * smooth_)) *
                         smooth_ * smooth_ * 0.6;
            colour = mix(colour, base.rgb * (ambient + 0.5 * diffuse), mr.y) +
                     spec * mix(vec3(1.0), base.rgb, mr.y);
        }
    }
    if (u_has_emissive) colour += texture(u_emissive, v_emissive_uv).rgb;
    frag_color = vec4(linear_to_srgb(clamp(colour, 0.0, 1.0)), 1.0);
}
