#version 330 core
// Ribbon with soft edges: full opacity along the centre, fading to 0 at either side.
in vec4 v_colour;
in float v_edge;

out vec4 frag_colour;

void main() {
  float edge = 1.0 - smoothstep(0.35, 1.0, abs(v_edge));
  frag_colour = vec4(v_colour.rgb, v_colour.a * edge);
}
