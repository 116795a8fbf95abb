#version 300 es
// Positions: gl_Position = P · MV · a_position. Normals: n_eye = N · a_normal with N = (M⁻¹)ᵀ
// computed on the CPU (or, in the teaching modes, a wrong matrix on purpose). PER_VERTEX (Gouraud)
// evaluates the lighting here and interpolates the colour. NORMAL_ERROR also passes the normal
// transformed by the correct N, for the error view.

in vec4 a_position; // object space, w = 1
in vec3 a_normal;   // object space

uniform mat4 u_projection;
uniform mat4 u_modelView;
uniform mat3 u_normalMatrix;

#if defined(NORMAL_ERROR)
uniform mat3 u_correctNormalMatrix;
out vec3 v_normalEye;
out vec3 v_correctNormalEye;
#elif defined(PER_VERTEX)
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
#if defined(NORMAL_ERROR)
  v_normalEye = normalEye;
  v_correctNormalEye = u_correctNormalMatrix * a_normal;
#elif defined(PER_VERTEX)
  v_color = lighting(positionEye.xyz, normalEye);
#else
  v_positionEye = positionEye.xyz;
  v_normalEye = normalEye;
#endif
}
