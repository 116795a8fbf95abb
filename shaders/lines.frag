#version 300 es
// Line overlays (src/render/lines.js): the flat colour the vertex shader chose, unlit; dashed where
// u_dash (a period in drawing-buffer pixels) is not 0, which tells the world's axes from the object's.
precision highp float;

uniform float u_dash;

in vec3 v_color;
in vec2 v_along;
out vec4 fragColor;

void main() {
  if (u_dash > 0.0 && mod(v_along.x / v_along.y, u_dash) > 0.6 * u_dash) discard;
  fragColor = vec4(v_color, 1.0);
}
