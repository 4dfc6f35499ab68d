#version 330 core
// Landmark markers: one point sprite each, at an image position, with its own colour.
// a_style.x scales the diameter u_point_size (framebuffer pixels); a_style.y is the shape:
// 0 a disc (visible), 1 a ring (self-occluded), 2 a hollow square (externally occluded),
// 3 a plus and 4 a diagonal cross (a detection judged visible, judged occluded).
uniform mat3 u_image_to_ndc;
uniform float u_point_size;
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec4 a_color;
layout(location = 2) in vec2 a_style;
out vec4 v_color;
flat out int v_shape;
flat out float v_size;
void main() {
  gl_Position = vec4((u_image_to_ndc * vec3(a_position, 1.0)).xy, 0.0, 1.0);
  gl_PointSize = a_style.x * u_point_size;
  v_color = a_color;
  v_shape = int(a_style.y + 0.5);
  v_size = gl_PointSize;
}
