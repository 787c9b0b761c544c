#version 330 core
// Soft studio lighting for the bones: a wrapped Lambert key light, a cool fill from the camera,
// a sky/ground hemisphere ambient, a faint specular and a rim light that separates the figure
// from the dark background. Colours are sRGB in and out; lighting happens in linear space.
// The colour's alpha is the skeleton's opacity. Ghosts (u_silhouette_alpha > 0) output
// premultiplied colour; their surfaces seen edge-on get more opaque and their rim light is added
// undimmed by the opacity, so a translucent figure keeps a readable, faintly glowing outline.
in vec3 v_world;
in vec3 v_normal;
in vec4 v_colour;

uniform vec3 u_eye;
uniform vec3 u_key_direction;
uniform float u_rim_strength;
uniform float u_tint;
uniform float u_silhouette_alpha;  // 0: alpha is the colour's; 1: fully opaque at the silhouette

out vec4 frag_colour;

vec3 to_linear(vec3 c) { return pow(c, vec3(2.2)); }
vec3 to_srgb(vec3 c) { return pow(c, vec3(1.0 / 2.2)); }

void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_world);
  if (dot(n, v) < 0.0) n = -n;  // inside of a bone seen through a clipped end
  vec3 albedo = to_linear(mix(v_colour.rgb, vec3(1.0), u_tint));

  float key = max(dot(n, u_key_direction) * 0.8 + 0.2, 0.0);
  key *= key;
  float fill = max(dot(n, v), 0.0);
  vec3 sky = vec3(0.30, 0.33, 0.40);
  vec3 ground = vec3(0.10, 0.09, 0.08);
  vec3 ambient = mix(ground, sky, n.y * 0.5 + 0.5);
  // Darken near the floor a little, a cheap stand-in for ambient occlusion.
  float occlusion = mix(0.65, 1.0, smoothstep(0.0, 0.35, v_world.y));

  vec3 h = normalize(u_key_direction + v);
  float specular = pow(max(dot(n, h), 0.0), 40.0) * 0.18;
  float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * u_rim_strength;

  vec3 lit = albedo * (ambient * occlusion + vec3(1.0, 0.96, 0.9) * key * 0.95 +
                       vec3(0.55, 0.62, 0.75) * fill * 0.22) +
             vec3(specular) + vec3(0.65, 0.75, 1.0) * rim;
  if (u_silhouette_alpha <= 0.0) {
    frag_colour = vec4(to_srgb(lit), v_colour.a);
    return;
  }
  // Ghost: premultiplied colour, with the rim added at full strength so the outline glows.
  float alpha = mix(v_colour.a, 1.0, u_silhouette_alpha * pow(1.0 - max(dot(n, v), 0.0), 1.5));
  frag_colour = vec4(to_srgb(lit) * alpha + vec3(0.65, 0.75, 1.0) * rim * 0.5, alpha);
}
