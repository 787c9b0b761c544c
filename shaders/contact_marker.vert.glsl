#version 330 core
// Contact markers: one floor quad per marker (instance axes as in the skeleton shader).
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec3 i_axis_x;
layout(location = 3) in vec3 i_axis_y;
layout(location = 4) in vec3 i_axis_z;
layout(location = 5) in vec3 i_origin;
layout(location = 6) in vec4 i_colour;

uniform mat4 u_view_projection;

out vec2 v_local;
out vec4 v_colour;

void main() {
  v_local = a_position.xz;
  v_colour = i_colour;
  vec3 world = i_origin + i_axis_x * a_position.x + i_axis_y * a_position.y +
               i_axis_z * a_position.z;
  gl_Position = u_view_projection * vec4(world, 1.0);
}
