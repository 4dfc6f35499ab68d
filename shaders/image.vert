#version 330 core
// A textured rectangle covering the image, placed by `u_image_to_ndc`.
uniform mat3 u_image_to_ndc;
uniform vec2 u_image_size;
out vec2 v_uv;
void main() {
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);  // triangle strip of 4 corners
  v_uv = corner;
  // Pixel centres sit at integer coordinates, so the image spans [-0.5, size - 0.5].
  vec2 pixel = corner * u_image_size - 0.5;
  gl_Position = vec4((u_image_to_ndc * vec3(pixel, 1.0)).xy, 0.0, 1.0);
}
