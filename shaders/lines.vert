#version 300 es
// Line overlays (src/render/lines.js) as screen-space quads: WebGL's lineWidth is 1 pixel on almost
// every implementation, too thin for a hall, so each segment is one instance of a 4-corner strip that
// this shader widens across the segment's projection to u_lineWidth drawing-buffer pixels (with
// square caps, so arrowheads and axes meet without notches), as three.js' LineMaterial does.
//   Normals: from p_eye = MV·p to p_eye + L·normalize(N·n), L an eye-space length; N is whichever
//            matrix the draw is showing (the normal matrix, or the naive M).
//   AXES:    from MV·o to MV·(o + L·axis), L in the space MV maps from (so a scale stretches it);
//            the colour is per segment, times u_color (a tint).

in vec4 a_position; // per segment, object space, w = 1 (an axis: its origin)
in vec3 a_normal;   // per segment, object space (an axis: its direction)
in vec2 a_corner;   // per corner: x 0 at the segment's base, 1 at its tip; y −1 or +1, the side

uniform mat4 u_projection;
uniform mat4 u_modelView;
uniform float u_length;
uniform vec3 u_color;
uniform vec2 u_viewport;   // drawing-buffer pixels
uniform float u_lineWidth; // drawing-buffer pixels

#ifdef AXES
in vec3 a_color;
#else
uniform mat3 u_normalMatrix;
#endif

out vec3 v_color;
// Pixels along the segment from its base, times w, and w: their ratio is interpolated linearly on
// screen (GLSL ES has no noperspective), so the world axes' dashes keep their length in pixels.
out vec2 v_along;

const float NEAR_Z = -1e-3;

void main() {
#ifdef AXES
  vec4 baseEye = u_modelView * a_position;
  vec4 tipEye = u_modelView * (a_position + vec4(u_length * a_normal, 0.0));
  v_color = a_color * u_color;
  bool empty = false;
#else
  vec3 n = u_normalMatrix * a_normal;
  float nn = dot(n, n);
  // A normal squashed to zero (a flattening scale under the naive matrix) draws nothing, not NaN.
  bool empty = !(nn > 0.0);
  vec3 direction = empty ? vec3(0.0) : n * inversesqrt(nn);
  vec4 baseEye = u_modelView * a_position;
  vec4 tipEye = baseEye + vec4(u_length * direction, 0.0);
  v_color = u_color;
#endif
  // An end behind the eye moves along the segment to just in front of it, so its projection stays finite.
  if (baseEye.z > NEAR_Z && tipEye.z > NEAR_Z) empty = true;
  else if (baseEye.z > NEAR_Z) baseEye = mix(baseEye, tipEye, (baseEye.z - NEAR_Z) / (baseEye.z - tipEye.z));
  else if (tipEye.z > NEAR_Z) tipEye = mix(tipEye, baseEye, (tipEye.z - NEAR_Z) / (tipEye.z - baseEye.z));

  vec4 base = u_projection * baseEye;
  vec4 tip = u_projection * tipEye;
  vec2 halfViewport = 0.5 * u_viewport;
  vec2 along = tip.xy / tip.w * halfViewport - base.xy / base.w * halfViewport;
  float pixels = length(along);
  // Seen end-on, a segment is a square dot; its direction on screen is then arbitrary.
  vec2 unit = pixels > 1e-6 ? along / pixels : vec2(1.0, 0.0);
  vec2 across = vec2(-unit.y, unit.x);
  float end = a_corner.x;
  vec4 clip = end < 0.5 ? base : tip;
  float cap = 2.0 * end - 1.0;
  vec2 offset = 0.5 * u_lineWidth * (a_corner.y * across + cap * unit);
  clip.xy += offset / halfViewport * clip.w;
  v_along = vec2(end * pixels + cap * 0.5 * u_lineWidth, 1.0) * clip.w;
  // Every corner at one point: no area, no fragment.
  gl_Position = empty ? vec4(0.0, 0.0, 2.0, 1.0) : clip;
}
