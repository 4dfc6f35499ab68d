#version 330 core
// A face mesh's surface: image pixels, camera-space depth (larger is nearer) mapped onto the
// depth range by `u_depth_range` (nearest, farthest), and the camera-space vertex normal.
uniform mat3 u_image_to_ndc;
uniform vec2 u_depth_range;
layout(location = 0) in vec2 a_position;
layout(location = 1) in float a_depth;
layout(location = 2) in vec3 a_normal;
out vec3 v_normal;
void main() {
  float span = max(u_depth_range.x - u_depth_range.y, 1e-6);
  float z = 2.0 * (u_depth_range.x - a_depth) / span - 1.0;  // the nearest at -1
  gl_Position = vec4((u_image_to_ndc * vec3(a_position, 1.0)).xy, z, 1.0);
  v_normal = a_normal;
}
