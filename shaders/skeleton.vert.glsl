#version 330 core
// Instanced solids (bones and joint spheres). Each instance supplies the columns of its model
// matrix; the columns are mutually orthogonal, so normals transform by dividing each component
// by its column's squared length (the inverse transpose of an orthogonal-with-scale matrix).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 i_axis_x;
layout(location = 3) in vec3 i_axis_y;
layout(location = 4) in vec3 i_axis_z;
layout(location = 5) in vec3 i_origin;
layout(location = 6) in vec4 i_colour;

uniform mat4 u_view_projection;

out vec3 v_world;
out vec3 v_normal;
out vec4 v_colour;

void main() {
  vec3 world = i_origin + i_axis_x * a_position.x + i_axis_y * a_position.y +
               i_axis_z * a_position.z;
  vec3 n = i_axis_x * (a_normal.x / max(dot(i_axis_x, i_axis_x), 1e-12)) +
           i_axis_y * (a_normal.y / max(dot(i_axis_y, i_axis_y), 1e-12)) +
           i_axis_z * (a_normal.z / max(dot(i_axis_z, i_axis_z), 1e-12));
  v_world = world;
  v_normal = normalize(n);
  v_colour = i_colour;
  gl_Position = u_view_projection * vec4(world, 1.0);
}
