#version 330 core
// Ambient plus two-sided Lambert, as core's software renderer lights a face (winding varies
// between model sources), in a flat tint; with the wireframe's colour and opacity in
// `u_wire` (opacity 0: none), the triangle's edges over it, found by their distance in
// pixels through barycentric coordinates: solid within a quarter pixel of the edge, fading
// out over the next pixel (with the neighbour triangle's side, about as much colour as a
// one-pixel line, smoothed); hidden where the surface is.
uniform vec3 u_albedo;
uniform vec3 u_light;  // camera space, unit, towards the light
uniform float u_ambient;
uniform float u_opacity;
uniform vec4 u_wire;
in vec3 v_normal;
in vec3 v_barycentric;
out vec4 frag_color;
void main() {
  float lambert = abs(dot(normalize(v_normal), u_light));
  vec3 surface = min(u_albedo * (u_ambient + (1.0 - u_ambient) * lambert), 1.0);
  vec3 pixels = v_barycentric / max(fwidth(v_barycentric), vec3(1e-6));
  vec3 off = clamp(pixels - 0.25, 0.0, 1.0);
  float wire = u_wire.a * (1.0 - min(min(off.x, off.y), off.z));
  // The wire over the surface, premultiplied, then straight again for the blend.
  float alpha = wire + (1.0 - wire) * u_opacity;
  vec3 color = wire * u_wire.rgb + (1.0 - wire) * u_opacity * surface;
  frag_color = vec4(color / max(alpha, 1e-6), alpha);
}
