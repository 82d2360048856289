// The GLSL 3.30 core sources of the renderer's three programs (render/renderer.cpp).
//
// shaded: instanced surfaces. Per vertex: position (0), normal (1); per instance: model matrix
//   (2–5), normal matrix (6–8), colour with opacity (9). Phong with one directional headlight:
//   ambient 0.28, diffuse 0.72, white specular 0.3 with exponent 32; back faces lit with the
//   flipped normal (open meshes, planes, the inside of translucent ellipsoids).
// lines: unlit world-space segments, colour per vertex.
// resolve: the supersampling box filter, each output pixel the mean of its s × s texels.
#pragma once

namespace ovoid::render {

inline constexpr const char* kShadedVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in mat4 model;
layout(location = 6) in mat3 normal_matrix;
layout(location = 9) in vec4 color;
uniform mat4 view_projection;
out vec3 world_position;
out vec3 world_normal;
out vec4 base_color;
void main() {
  vec4 p = model * vec4(position, 1.0);
  world_position = p.xyz;
  world_normal = normal_matrix * normal;
  base_color = color;
  gl_Position = view_projection * p;
}
)";

inline constexpr const char* kShadedFragment = R"(#version 330 core
in vec3 world_position;
in vec3 world_normal;
in vec4 base_color;
uniform vec3 eye;
uniform vec3 light_direction;
out vec4 frag_color;
void main() {
  vec3 n = normalize(world_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(eye - world_position);
  float diffuse = max(dot(n, light_direction), 0.0);
  vec3 r = reflect(-light_direction, n);
  // x^32 by five squarings: llvmpipe evaluates pow() as exp2(log2()), several times dearer.
  float specular = max(dot(r, v), 0.0);
  specular *= specular;
  specular *= specular;
  specular *= specular;
  specular *= specular;
  specular *= specular;
  if (diffuse <= 0.0) specular = 0.0;
  vec3 rgb = base_color.rgb * (0.28 + 0.72 * diffuse) + vec3(0.3 * specular);
  frag_color = vec4(min(rgb, vec3(1.0)), base_color.a);
}
)";

inline constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
uniform mat4 view_projection;
out vec3 line_color;
void main() {
  line_color = color;
  gl_Position = view_projection * vec4(position, 1.0);
}
)";

inline constexpr const char* kLineFragment = R"(#version 330 core
in vec3 line_color;
out vec4 frag_color;
void main() { frag_color = vec4(line_color, 1.0); }
)";

// The supersampling resolve: one triangle covering the viewport, each output pixel the mean of
// its s × s block of the multi-sample-sized texture (texelFetch: exact texels, no filtering).
inline constexpr const char* kResolveVertex = R"(#version 330 core
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

// FACTOR is defined ahead of this source (a compile-time constant lets the loops unroll).
inline constexpr const char* kResolveFragment = R"(
uniform sampler2D source;
out vec4 frag_color;
const int factor = FACTOR;
void main() {
  ivec2 base = ivec2(gl_FragCoord.xy) * factor;
  vec4 sum = vec4(0.0);
  for (int dy = 0; dy < factor; ++dy) {
    for (int dx = 0; dx < factor; ++dx) sum += texelFetch(source, base + ivec2(dx, dy), 0);
  }
  frag_color = sum / float(factor * factor);
}
)";

}  // namespace ovoid::render
