#version 300 es
// Per-fragment (default): the lighting equation at every pixel, from the interpolated eye-space
// position and normal. PER_VERTEX: only writes the colour the vertex shader computed.
precision highp float;

#ifdef PER_VERTEX
in vec3 v_color;
#else
#include <lighting>
in vec3 v_positionEye;
in vec3 v_normalEye;
#endif

out vec4 fragColor;

void main() {
#ifdef PER_VERTEX
  fragColor = vec4(v_color, 1.0);
#else
  fragColor = vec4(lighting(v_positionEye, v_normalEye), 1.0);
#endif
}
