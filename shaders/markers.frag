#version 330 core
in vec4 v_color;
flat in int v_shape;
out vec4 frag_color;
void main() {
  vec2 d = abs(gl_PointCoord - vec2(0.5)) * 2.0;  // 0 at the centre, 1 at the edge
  // distance from the centre: round for discs and rings, square for squares
  float r = v_shape == 2 ? max(d.x, d.y) : length(d);
  float inner = v_shape == 0 ? 0.0 : 0.55;
  if (r > 1.0 || r < inner) discard;
  // A dark outline keeps markers readable on any background.
  bool edge = r > 0.78 || (inner > 0.0 && r < inner + 0.12);
  frag_color = vec4(edge ? v_color.rgb * 0.25 : v_color.rgb, v_color.a);
}
