#version 300 es
// Per-fragment (default): the lighting equation at every pixel, from the interpolated eye-space
// position and normal. PER_VERTEX: only writes the colour the vertex shader computed. NORMAL_ERROR:
// no lighting; the angle between the normal used and the correct one, as a colour.
precision highp float;

#if defined(NORMAL_ERROR)
#include <normal-error>
in vec3 v_normalEye;
in vec3 v_correctNormalEye;
#elif defined(PER_VERTEX)
in vec3 v_color;
#else
#include <lighting>
in vec3 v_positionEye;
in vec3 v_normalEye;
#endif

out vec4 fragColor;

void main() {
#if defined(NORMAL_ERROR)
  fragColor = vec4(normalErrorColor(angleDegrees(v_normalEye, v_correctNormalEye)), 1.0);
#elif defined(PER_VERTEX)
  fragColor = vec4(v_color, 1.0);
#else
  fragColor = vec4(lighting(v_positionEye, v_normalEye), 1.0);
#endif
}
