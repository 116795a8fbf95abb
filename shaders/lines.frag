#version 300 es
// Line overlays (src/render/lines.js): the flat colour the vertex shader chose, unlit.
precision highp float;

in vec3 v_color;
out vec4 fragColor;

void main() {
  fragColor = vec4(v_color, 1.0);
}
