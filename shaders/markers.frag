#version 330 core
in vec4 v_color;
flat in int v_shape;
flat in float v_size;
out vec4 frag_color;
// Shapes as markers.vert lists them; a dark outline of about 1.5 framebuffer pixels (thinner
// on small markers) keeps light markers readable on a light image and dark ones on a dark one.
void main() {
  vec2 q = (gl_PointCoord - vec2(0.5)) * 2.0;  // -1..1 across the sprite
  vec2 d = abs(q);
  float edge = clamp(0.3 * v_size, 0.0, 3.0) / v_size;  // the outline, in units of the radius
  bool outline;
  if (v_shape >= 3) {
    // plus (3) or diagonal cross (4): two arms of half-width 0.34, half the outline
    vec2 a = v_shape == 3 ? d : abs(vec2(q.x + q.y, q.x - q.y)) * 0.7071;
    float along = max(a.x, a.y), across = min(a.x, a.y);
    if (across > 0.34 || along > 1.0) discard;
    outline = across > 0.34 - 0.5 * edge || along > 1.0 - 0.5 * edge;
  } else {
    // distance from the centre: round for discs and rings, square for squares
    float r = v_shape == 2 ? max(d.x, d.y) : length(d);
    float inner = v_shape == 0 ? 0.0 : 0.55;
    if (r > 1.0 || r < inner) discard;
    outline = r > 1.0 - min(edge, (1.0 - inner) / 3.0);  // a ring keeps most of its colour
  }
  frag_color = vec4(outline ? v_color.rgb * 0.12 : v_color.rgb, v_color.a);
}
