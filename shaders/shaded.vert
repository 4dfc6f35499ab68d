#version 330 core
// A face mesh's surface posed here, so that a move changes uniforms and nothing else: model
// space through the weak-perspective pose to image pixels and camera-space depth (larger is
// nearer, mapped onto the depth range by `u_depth_range`: nearest, farthest), and the
// model-space vertex normal rotated into camera space. Drawn as separate triangles (three
// vertices each, in order), so that each corner knows its barycentric coordinates.
uniform mat3 u_image_to_ndc;
uniform mat4 u_model_to_image;  // rows: image x, image y, camera depth, 1
uniform mat3 u_rotation;
uniform vec2 u_depth_range;
layout(location = 0) in vec3 a_vertex;
layout(location = 1) in vec3 a_normal;
out vec3 v_normal;
out vec3 v_barycentric;
void main() {
  int corner = gl_VertexID % 3;
  v_barycentric = vec3(corner == 0, corner == 1, corner == 2);
  vec3 posed = (u_model_to_image * vec4(a_vertex, 1.0)).xyz;
  float span = max(u_depth_range.x - u_depth_range.y, 1e-6);
  float z = 2.0 * (u_depth_range.x - posed.z) / span - 1.0;  // the nearest at -1
  gl_Position = vec4((u_image_to_ndc * vec3(posed.xy, 1.0)).xy, z, 1.0);
  v_normal = u_rotation * a_normal;
}
