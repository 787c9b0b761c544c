#version 330 core
// A ring (outer 72-100% of the radius) with soft edges around a faint filled disc.
in vec2 v_local;
in vec4 v_colour;

out vec4 frag_colour;

void main() {
  float r = length(v_local);
  float aa = fwidth(r) * 1.5;
  float outer = 1.0 - smoothstep(1.0 - aa, 1.0, r);
  float ring = outer * smoothstep(0.72 - aa, 0.72, r);
  float alpha = max(ring, 0.28 * outer);
  if (alpha <= 0.0) discard;
  frag_colour = vec4(v_colour.rgb, v_colour.a * alpha);
}
