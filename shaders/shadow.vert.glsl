#version 330 core
// Contact shadows. Mode 0: one stretched floor quad per bone (instance axes as in the skeleton
// shader). Mode 1: the same quad covering the whole screen, for the composite pass.
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec3 i_axis_x;
layout(location = 3) in vec3 i_axis_y;
layout(location = 4) in vec3 i_axis_z;
layout(location = 5) in vec3 i_origin;
layout(location = 6) in vec4 i_colour;

uniform mat4 u_view_projection;
uniform int u_mode;

out vec2 v_local;
out float v_strength;

void main() {
  v_local = a_position.xz;
  v_strength = i_colour.a;
  if (u_mode == 1) {
    gl_Position = vec4(a_position.x, a_position.z, 0.0, 1.0);
    return;
  }
  vec3 world = i_origin + i_axis_x * a_position.x + i_axis_y * a_position.y +
               i_axis_z * a_position.z;
  gl_Position = u_view_projection * vec4(world, 1.0);
}
