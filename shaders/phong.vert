#version 300 es
// Positions: gl_Position = P · MV · a_position. Normals: n_eye = N · a_normal with N = (M⁻¹)ᵀ
// computed on the CPU. PER_VERTEX (Gouraud) evaluates the lighting here and interpolates the colour.

in vec4 a_position; // object space, w = 1
in vec3 a_normal;   // object space

uniform mat4 u_projection;
uniform mat4 u_modelView;
uniform mat3 u_normalMatrix;

#ifdef PER_VERTEX
#include <lighting>
out vec3 v_color;
#else
out vec3 v_positionEye;
out vec3 v_normalEye;
#endif

void main() {
  vec4 positionEye = u_modelView * a_position;
  vec3 normalEye = u_normalMatrix * a_normal;
  gl_Position = u_projection * positionEye;
#ifdef PER_VERTEX
  v_color = lighting(positionEye.xyz, normalEye);
#else
  v_positionEye = positionEye.xyz;
  v_normalEye = normalEye;
#endif
}
