#version 330 core
// Mode 0 writes the shadow's darkness to alpha (blended with MAX); mode 1 outputs alpha 1 so that
// the blend (ZERO, ONE_MINUS_DST_ALPHA) darkens the colour and resets alpha.
in vec2 v_local;
in float v_strength;

uniform int u_mode;

out vec4 frag_colour;

void main() {
  if (u_mode == 1) {
    frag_colour = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  float r = length(v_local);
  float falloff = 1.0 - smoothstep(0.0, 1.0, r);
  frag_colour = vec4(0.0, 0.0, 0.0, v_strength * falloff * falloff);
}
