#version 330 core
// A square on y = 0 around u_centre, as two triangles from gl_VertexID (no vertex buffer).
uniform mat4 u_view_projection;
uniform vec3 u_centre;
uniform float u_fade_radius;

out vec3 v_world;

void main() {
  const vec2 corners[6] = vec2[6](vec2(-1, -1), vec2(1, 1), vec2(1, -1),
                                  vec2(-1, -1), vec2(-1, 1), vec2(1, 1));
  vec2 c = corners[gl_VertexID] * u_fade_radius * 1.05;
  v_world = vec3(u_centre.x + c.x, 0.0, u_centre.z + c.y);
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
