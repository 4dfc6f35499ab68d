#version 330 core
in vec4 v_color;
flat in float v_ring;
out vec4 frag_color;
void main() {
  float r = length(gl_PointCoord - vec2(0.5)) * 2.0;  // 0 at the centre, 1 at the rim
  float inner = v_ring > 0.5 ? 0.55 : 0.0;
  if (r > 1.0 || r < inner) discard;
  // A dark outline keeps markers readable on any background.
  vec3 rgb = r > 0.78 || (inner > 0.0 && r < inner + 0.12) ? v_color.rgb * 0.25 : v_color.rgb;
  frag_color = vec4(rgb, v_color.a);
}
