#version 330 core
// Floor shading: a subtle checker, anti-aliased grid lines (derivative-based, one pixel wide
// whatever the distance), axis lines, and a fade to transparent with distance and at grazing
// angles, where lines would otherwise alias into moire.
in vec3 v_world;

uniform vec3 u_eye;
uniform vec3 u_centre;
uniform float u_fade_radius;
uniform float u_cell;
uniform float u_subdivisions;

out vec4 frag_colour;

// Coverage (0..1) of grid lines of the given spacing, `width` pixels wide.
float grid_lines(vec2 p, float spacing, float width) {
  vec2 c = p / spacing;
  vec2 d = fwidth(c);
  vec2 dist = abs(fract(c - 0.5) - 0.5) / max(d, vec2(1e-6));
  float line = min(dist.x, dist.y);
  return 1.0 - smoothstep(0.0, width, line);
}

// Coverage of the line x = 0 (or z = 0).
float axis_line(float coordinate, float width) {
  float d = abs(coordinate) / max(fwidth(coordinate), 1e-6);
  return 1.0 - smoothstep(0.0, width, d);
}

void main() {
  vec2 p = v_world.xz;
  // Checker, blurred out where a cell becomes smaller than a few pixels.
  vec2 cell = floor(p / u_cell);
  float checker = mod(cell.x + cell.y, 2.0);
  float blur = clamp(max(fwidth(p.x), fwidth(p.y)) / u_cell * 4.0, 0.0, 1.0);
  checker = mix(checker, 0.5, blur);

  vec3 colour = mix(vec3(0.118, 0.125, 0.140), vec3(0.135, 0.143, 0.160), checker);
  float minor = grid_lines(p, u_cell / u_subdivisions, 1.0);
  float major = grid_lines(p, u_cell, 1.4);
  colour = mix(colour, vec3(0.19, 0.20, 0.22), minor * 0.55);
  colour = mix(colour, vec3(0.27, 0.285, 0.31), major * 0.8);
  colour = mix(colour, vec3(0.55, 0.26, 0.26), axis_line(v_world.z, 1.6) * 0.7);  // X axis
  colour = mix(colour, vec3(0.26, 0.36, 0.60), axis_line(v_world.x, 1.6) * 0.7);  // Z axis

  float distance_fade = 1.0 - smoothstep(u_fade_radius * 0.45, u_fade_radius,
                                         length(p - u_centre.xz));
  vec3 to_eye = normalize(u_eye - v_world);
  float grazing_fade = smoothstep(0.02, 0.25, abs(to_eye.y));
  frag_colour = vec4(colour, distance_fade * mix(0.6, 1.0, grazing_fade));
}
