#include "render/shaders.h"

namespace render::shaders {

const char* const kSceneVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;  // (0, 0) for meshes without texture coordinates
uniform mat4 u_world_from_shape;
uniform mat3 u_normal_to_world;
uniform mat4 u_clip_from_world;
uniform mat4 u_light_from_world;  // shadow map texture coordinates and depth, all in [0, 1]
uniform float u_normal_offset;    // metres along the normal before the shadow lookup
uniform float u_clip_height;      // world z below which the shapes are cut off (with GL_CLIP_DISTANCE0 on)
out vec3 v_world;
out vec3 v_normal;
out vec3 v_light;
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  vec4 w = u_world_from_shape * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = u_normal_to_world * a_normal;
  // affine in the world, so interpolating it per vertex is exact
  v_light = (u_light_from_world * vec4(w.xyz + normalize(v_normal) * u_normal_offset, 1.0)).xyz;
  gl_ClipDistance[0] = w.z - u_clip_height;
  gl_Position = u_clip_from_world * w;
}
)";

const char* const kSceneFragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
in vec3 v_light;
in vec2 v_uv;
uniform vec3 u_colour;
uniform bool u_textured;      // the colour comes from u_texture at v_uv (image rows top first)
uniform sampler2D u_texture;
uniform vec3 u_eye;
uniform vec3 u_to_light;
#if SHADOWS
uniform sampler2DShadow u_shadow_map;
#endif
out vec4 o_colour;

void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float diffuse = max(dot(n, u_to_light), 0.0);
#if SHADOWS
  float shadow = diffuse > 0.0 ? texture(u_shadow_map, v_light) : 0.0;
#else
  float shadow = 1.0;
#endif
  vec3 h = normalize(u_to_light + normalize(u_eye - v_world));
  // specular exponent 40 by squaring, much cheaper than pow() in a software rasteriser
  float s = max(dot(n, h), 0.0), s2 = s * s, s4 = s2 * s2, s8 = s4 * s4, s32 = s8 * s8 * s8 * s8;
  float spec = diffuse > 0.0 ? s32 * s8 : 0.0;
  vec3 ambient = mix(vec3(0.30, 0.29, 0.28), vec3(0.42, 0.45, 0.50), 0.5 + 0.5 * n.z);
  vec3 light = vec3(1.0, 0.98, 0.94) * shadow;
  vec3 base = u_textured ? texture(u_texture, vec2(v_uv.x, 1.0 - v_uv.y)).rgb : u_colour;
  vec3 colour = base * (ambient + 0.72 * diffuse * light) + 0.35 * spec * light;
  o_colour = vec4(min(colour, vec3(1.0)), 1.0);
}
)";

const char* const kGroundVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_clip_from_world;
uniform mat4 u_light_from_world;
uniform float u_normal_offset;    // metres above the ground before the shadow lookup
uniform vec3 u_eye;
uniform vec2 u_fog_range;         // metres from the eye: start, end
out vec2 v_checker;
out vec3 v_light;
out float v_fog;
void main() {
  v_checker = a_position.xy * 2.0;  // 0.5 m squares
  v_light = (u_light_from_world * vec4(a_position.xy, a_position.z + u_normal_offset, 1.0)).xyz;
  v_fog = smoothstep(u_fog_range.x, u_fog_range.y, distance(u_eye, a_position));
  gl_Position = u_clip_from_world * vec4(a_position, 1.0);
}
)";

const char* const kGroundFragment = R"(#version 330 core
in vec2 v_checker;
in vec3 v_light;
in float v_fog;
#if SHADOWS
uniform sampler2DShadow u_shadow_map;
#endif
uniform vec3 u_ambient;           // ambient light on an upward face
uniform vec3 u_direct;            // direct light on an upward face when unshadowed
uniform vec3 u_horizon_colour;
out vec4 o_colour;

void main() {
  // a checker box-filtered over the pixel's footprint, so that it does not alias far away
  vec2 w = max(fwidth(v_checker), vec2(1e-4));
  vec2 i = 2.0 * (abs(fract((v_checker - 0.5 * w) * 0.5) - 0.5) - abs(fract((v_checker + 0.5 * w) * 0.5) - 0.5)) / w;
  vec3 base = mix(vec3(0.80, 0.81, 0.83), vec3(0.68, 0.69, 0.72), 0.5 - 0.5 * i.x * i.y);
#if SHADOWS
  float shadow = texture(u_shadow_map, v_light);
#else
  float shadow = 1.0;
#endif
  vec3 colour = min(base * (u_ambient + shadow * u_direct), vec3(1.0));
  o_colour = vec4(mix(colour, u_horizon_colour, v_fog), 1.0);
}
)";

const char* const kShadowVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_world_from_shape;
uniform mat4 u_clip_from_world;
void main() { gl_Position = u_clip_from_world * (u_world_from_shape * vec4(a_position, 1.0)); }
)";

const char* const kShadowFragment = R"(#version 330 core
void main() {}
)";

const char* const kLabelVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_world_from_shape;
uniform mat4 u_clip_from_world;
uniform mat4 u_camera_from_world;
out float v_depth;
void main() {
  vec4 w = u_world_from_shape * vec4(a_position, 1.0);
  v_depth = (u_camera_from_world * w).z;
  gl_Position = u_clip_from_world * w;
}
)";

const char* const kLabelFragment = R"(#version 330 core
in float v_depth;
uniform uint u_label;
uniform float u_per_depth_unit;  // depth units per metre
layout(location = 0) out uint o_label;
layout(location = 1) out uint o_depth;
void main() {
  o_label = u_label;
  float d = floor(v_depth * u_per_depth_unit + 0.5);
  o_depth = d <= 0.0 ? 0u : uint(min(d, 65535.0));
}
)";

const char* const kSkyVertex = R"(#version 330 core
layout(location = 0) in vec3 a_ndc;  // z unused
uniform mat4 u_world_from_clip;
uniform vec3 u_eye;
uniform vec3 u_sky_colour;
uniform vec3 u_horizon_colour;
out vec3 v_colour;
void main() {
  vec4 p = u_world_from_clip * vec4(a_ndc.xy, 1.0, 1.0);
  vec3 dir = normalize(p.xyz / p.w - u_eye);
  v_colour = mix(u_horizon_colour, u_sky_colour, pow(clamp(dir.z, 0.0, 1.0), 0.55));
  gl_Position = vec4(a_ndc.xy, 1.0, 1.0);
}
)";

const char* const kSkyFragment = R"(#version 330 core
in vec3 v_colour;
out vec4 o_colour;
void main() { o_colour = vec4(v_colour, 1.0); }
)";

const char* const kResolveVertex = R"(#version 330 core
void main() {
  // one triangle over the whole screen
  gl_Position = vec4(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0, 0.0, 1.0);
}
)";

const char* const kResolveFragment = R"(#version 330 core
uniform sampler2DMS u_samples;
out vec4 o_colour;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  o_colour = 0.25 * (texelFetch(u_samples, p, 0) + texelFetch(u_samples, p, 1) + texelFetch(u_samples, p, 2) +
                     texelFetch(u_samples, p, 3));
}
)";

const char* const kCompositeFragment = R"(#version 330 core
uniform sampler2DMS u_samples;  // the shapes, premultiplied: alpha is their coverage, 0 where none
uniform sampler2D u_backdrop;   // the ground and sky, one sample per pixel
out vec4 o_colour;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 s = 0.25 * (texelFetch(u_samples, p, 0) + texelFetch(u_samples, p, 1) + texelFetch(u_samples, p, 2) +
                   texelFetch(u_samples, p, 3));
  o_colour = vec4(s.rgb + (1.0 - s.a) * texelFetch(u_backdrop, p, 0).rgb, 1.0);
}
)";

std::string withDefines(const char* source, const std::string& defines) {
  std::string s(source);
  const size_t eol = s.find('\n');
  return eol == std::string::npos ? s + "\n" + defines : s.insert(eol + 1, defines);
}

}  // namespace render::shaders
