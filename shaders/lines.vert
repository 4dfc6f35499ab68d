#version 330 core
// 2D geometry in image pixels (the mesh wireframe, sampling lines).
uniform mat3 u_image_to_ndc;
layout(location = 0) in vec2 a_position;
void main() {
  gl_Position = vec4((u_image_to_ndc * vec3(a_position, 1.0)).xy, 0.0, 1.0);
}
