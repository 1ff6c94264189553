#pragma once
// Internal to the renderer: the GLSL 3.30 core sources of its programs (scene, shadow, sky, overlay and
// the edge filter). The scene program is compiled with two definitions after its #version line (see
// scene_defines in renderer.cpp): SHADOWS (0 or 1) and SHADOW_TAPS (1 or 4), fixed when the renderer is
// created, so that llvmpipe (which runs both sides of a branch) pays nothing for what is off.

namespace mobmanip::render::detail {

inline constexpr const char* kSceneVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat4 u_view_proj;
out vec3 v_world;
out vec3 v_normal;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(u_model) * a_normal;
  gl_Position = u_view_proj * world;
}
)";

inline constexpr const char* kSceneFragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
uniform vec4 u_albedo;          // linear colour (display colour squared)
uniform int u_grid;             // 1: draw the 1 m / 10 m grid
uniform int u_normal_map;       // 1: shading normal from u_normals (terrain), else the vertex normal
uniform sampler2D u_normals;    // terrain normals, n * 0.5 + 0.5, one texel per sample
uniform vec4 u_normals_uv;      // uv = world.xy * u_normals_uv.xy + u_normals_uv.zw
uniform float u_relief;         // slope exaggeration of the terrain normals (1 = true slopes)
uniform vec3 u_to_light;        // unit, towards the sun
uniform vec3 u_sun;             // linear radiance
uniform vec3 u_sky_ambient;
uniform vec3 u_ground_ambient;
uniform vec3 u_eye;
uniform vec3 u_haze;            // linear
uniform float u_haze_distance;
uniform sampler2DShadow u_shadow_map;
uniform mat4 u_light_view_proj;
uniform float u_shadow_texel;   // uv units
uniform float u_normal_offset;  // m
out vec4 frag_colour;

float grid_line(vec2 p, float spacing, float width_px) {
  vec2 q = p / spacing;
  vec2 d = abs(fract(q - 0.5) - 0.5) / max(fwidth(q), vec2(1e-6));
  return 1.0 - clamp(min(d.x, d.y) / width_px, 0.0, 1.0);
}

float sun_visibility(vec3 p, vec3 n) {
  vec4 s = u_light_view_proj * vec4(p + n * u_normal_offset, 1.0);
  vec3 c = s.xyz * 0.5 + 0.5;
  if (c.x <= 0.0 || c.y <= 0.0 || c.x >= 1.0 || c.y >= 1.0 || c.z >= 1.0) return 1.0;
#if SHADOW_TAPS == 1
  float lit = texture(u_shadow_map, c);  // one bilinear comparison: a 2 x 2 texel filter
#else
  // four bilinear comparisons half a texel apart: a 3 x 3 texel tent filter
  float h = 0.5 * u_shadow_texel;
  float lit = 0.25 * (texture(u_shadow_map, vec3(c.x - h, c.y - h, c.z)) + texture(u_shadow_map, vec3(c.x + h, c.y - h, c.z)) +
                      texture(u_shadow_map, vec3(c.x - h, c.y + h, c.z)) + texture(u_shadow_map, vec3(c.x + h, c.y + h, c.z)));
#endif
  vec2 edge = min(c.xy, 1.0 - c.xy);
  return mix(1.0, lit, clamp(min(edge.x, edge.y) * 12.0, 0.0, 1.0));
}

void main() {
  vec3 n;
  if (u_normal_map != 0) {
    n = texture(u_normals, v_world.xy * u_normals_uv.xy + u_normals_uv.zw).xyz * 2.0 - 1.0;
    n = normalize(vec3(n.xy * u_relief, n.z));  // slopes exaggerated for shading only, so relief reads
  } else {
    n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
  }
  vec3 albedo = u_albedo.rgb;
  if (u_grid != 0) {
    // fades with distance, and away on steep faces (the grid is a plan-view xy grid)
    float fade = clamp(1.0 - length(v_world - u_eye) / 80.0, 0.0, 1.0) * smoothstep(0.5, 0.8, n.z);
    float g = max(0.30 * grid_line(v_world.xy, 1.0, 1.0), 0.55 * grid_line(v_world.xy, 10.0, 1.6));
    albedo *= 1.0 - g * fade;
  }
  float lambert = max(dot(n, u_to_light), 0.0);
#if SHADOWS
  float visible = lambert > 0.0 ? sun_visibility(v_world, n) : 1.0;
#else
  float visible = 1.0;
#endif
  vec3 ambient = mix(u_ground_ambient, u_sky_ambient, 0.5 + 0.5 * n.z);
  vec3 colour = albedo * (ambient + u_sun * (lambert * visible));
  vec3 to_eye = v_world - u_eye;
  float d2 = dot(to_eye, to_eye);
  float haze = d2 / (d2 + u_haze_distance * u_haze_distance);  // clear nearby, 1/2 at the haze distance
  colour = mix(colour, u_haze, haze);
  frag_colour = vec4(sqrt(colour), 1.0);  // gamma 2
}
)";

inline constexpr const char* kShadowVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_light_view_proj;
void main() { gl_Position = u_light_view_proj * (u_model * vec4(a_position, 1.0)); }
)";

inline constexpr const char* kShadowFragment = R"(#version 330 core
void main() {}
)";

// A full-screen triangle from gl_VertexID on the far plane (sky and post-processing).
inline constexpr const char* kFullScreenVertex = R"(#version 330 core
out vec2 v_ndc;
void main() {
  v_ndc = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  gl_Position = vec4(v_ndc, 1.0, 1.0);
}
)";

// Edge anti-aliasing on the finished image: where the local luma contrast (centre and its four
// neighbours, fetched unfiltered) is high, blend along the edge direction (perpendicular to the luma
// gradient) with bilinear taps, keeping the result inside the neighbourhood's luma range so that texture
// detail is not smeared. Most pixels leave after the five cheap fetches.
inline constexpr const char* kEdgeFilterFragment = R"(#version 330 core
in vec2 v_ndc;
uniform sampler2D u_image;
uniform vec2 u_texel;  // 1 / size
out vec4 frag_colour;
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(u_image, 0) - 1;
  vec3 centre = texelFetch(u_image, p, 0).rgb;
  float lc = luma(centre);
  float n = luma(texelFetch(u_image, min(p + ivec2(0, 1), last), 0).rgb);
  float s = luma(texelFetch(u_image, max(p - ivec2(0, 1), ivec2(0)), 0).rgb);
  float e = luma(texelFetch(u_image, min(p + ivec2(1, 0), last), 0).rgb);
  float w = luma(texelFetch(u_image, max(p - ivec2(1, 0), ivec2(0)), 0).rgb);
  float lo = min(lc, min(min(n, s), min(e, w)));
  float hi = max(lc, max(max(n, s), max(e, w)));
  if (hi - lo < max(0.05, 0.15 * hi)) {
    frag_colour = vec4(centre, 1.0);
    return;
  }
  vec2 uv = (vec2(p) + 0.5) * u_texel;
  vec2 along = vec2(s - n, e - w);  // perpendicular to the gradient (e - w, n - s)
  float shortest = min(abs(along.x), abs(along.y)) + max(0.03 * (n + s + e + w), 0.01);
  along = clamp(along / shortest, vec2(-6.0), vec2(6.0)) * u_texel;
  vec3 inner = 0.5 * (texture(u_image, uv - along / 6.0).rgb + texture(u_image, uv + along / 6.0).rgb);
  vec3 outer = 0.5 * inner + 0.25 * (texture(u_image, uv - along * 0.5).rgb + texture(u_image, uv + along * 0.5).rgb);
  float l_outer = luma(outer);
  frag_colour = vec4((l_outer < lo || l_outer > hi) ? inner : outer, 1.0);
}
)";

inline constexpr const char* kSkyFragment = R"(#version 330 core
in vec2 v_ndc;
uniform mat4 u_inverse_view_proj;
uniform vec3 u_eye;
uniform vec3 u_zenith;
uniform vec3 u_horizon;
uniform vec3 u_to_light;
out vec4 frag_colour;
void main() {
  vec4 far_point = u_inverse_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(far_point.xyz / far_point.w - u_eye);
  float up = clamp(dir.z, 0.0, 1.0);
  vec3 colour = mix(u_horizon, u_zenith, sqrt(up));
  if (dir.z < 0.0) colour = u_horizon * (1.0 + 0.4 * dir.z);
  float sun = max(dot(dir, u_to_light), 0.0);
  // sun glow and disc by repeated squaring (sun^32 + sun^512), cheaper than pow on llvmpipe
  float s2 = sun * sun, s4 = s2 * s2, s8 = s4 * s4, s16 = s8 * s8, s32 = s16 * s16;
  float s512 = s32 * s32;
  s512 *= s512;
  s512 *= s512;
  s512 *= s512;
  colour += vec3(1.0, 0.95, 0.8) * (0.25 * s32 + 0.6 * s512);
  frag_colour = vec4(min(colour, vec3(1.0)), 1.0);
}
)";

inline constexpr const char* kOverlayVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_view_proj;
void main() { gl_Position = u_view_proj * vec4(a_position, 1.0); }
)";

inline constexpr const char* kOverlayFragment = R"(#version 330 core
uniform vec3 u_colour;
out vec4 frag_colour;
void main() { frag_colour = vec4(u_colour, 1.0); }
)";

}  // namespace mobmanip::render::detail
