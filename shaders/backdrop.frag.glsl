#version 330 core
// Vertical gradient with a gentle vignette and a little dither against banding.
in vec2 v_uv;

uniform vec3 u_top;
uniform vec3 u_bottom;

out vec4 frag_colour;

void main() {
  vec3 colour = mix(u_bottom, u_top, smoothstep(0.0, 1.0, v_uv.y));
  vec2 centred = v_uv - vec2(0.5, 0.55);
  colour *= 1.0 - 0.35 * dot(centred, centred);
  float noise = fract(sin(dot(gl_FragCoord.xy, vec2(12.9898, 78.233))) * 43758.5453);
  colour += (noise - 0.5) / 255.0;
  frag_colour = vec4(colour, 0.0);
}
