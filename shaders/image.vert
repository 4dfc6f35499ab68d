#version 330 core
// A textured rectangle: the unit square mapped into image pixels by `u_quad_to_image` (the
// image itself, or a confidence map through its map-to-image transform), then to the screen.
uniform mat3 u_image_to_ndc;
uniform mat3 u_quad_to_image;
out vec2 v_uv;
void main() {
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);  // triangle strip of 4 corners
  v_uv = corner;
  vec2 pixel = (u_quad_to_image * vec3(corner, 1.0)).xy;
  gl_Position = vec4((u_image_to_ndc * vec3(pixel, 1.0)).xy, 0.0, 1.0);
}
