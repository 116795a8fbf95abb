#version 300 es
// Line overlays (src/render/lines.js). Every segment is two vertices that differ only in a_end.
//   Normals: from p_eye = MV·p to p_eye + L·normalize(N·n), L an eye-space length; N is whichever
//            matrix the draw is showing (the normal matrix, or the naive M).
//   AXES:    from MV·o to MV·(o + L·axis), L in the space MV maps from (so a scale stretches it);
//            the colour is per vertex, times u_color (a tint).

in vec4 a_position; // object space, w = 1 (an axis: its origin)
in vec3 a_normal;   // object space (an axis: its unit direction)
in float a_end;     // 0 at the segment's base, 1 at its tip

uniform mat4 u_projection;
uniform mat4 u_modelView;
uniform float u_length;
uniform vec3 u_color;

#ifdef AXES
in vec3 a_color;
#else
uniform mat3 u_normalMatrix;
#endif

out vec3 v_color;

void main() {
#ifdef AXES
  vec4 positionEye = u_modelView * (a_position + vec4(u_length * a_end * a_normal, 0.0));
  v_color = a_color * u_color;
#else
  vec3 n = u_normalMatrix * a_normal;
  float nn = dot(n, n);
  // A normal squashed to zero (a flattening scale under the naive matrix) draws nothing, not NaN.
  vec3 direction = nn > 0.0 ? n * inversesqrt(nn) : vec3(0.0);
  vec4 positionEye = u_modelView * a_position + vec4(u_length * a_end * direction, 0.0);
  v_color = u_color;
#endif
  gl_Position = u_projection * positionEye;
}
