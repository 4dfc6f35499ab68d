#version 330 core
// Ambient plus two-sided Lambert, as core's software renderer lights a face (winding varies
// between model sources), in a flat tint.
uniform vec3 u_albedo;
uniform vec3 u_light;  // camera space, unit, towards the light
uniform float u_ambient;
uniform float u_opacity;
in vec3 v_normal;
out vec4 frag_color;
void main() {
  float lambert = abs(dot(normalize(v_normal), u_light));
  frag_color = vec4(min(u_albedo * (u_ambient + (1.0 - u_ambient) * lambert), 1.0), u_opacity);
}
