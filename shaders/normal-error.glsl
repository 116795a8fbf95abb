// The normal-error view: the angle between the normal the lighting uses and the correct one, N·n with
// N = (M⁻¹)ᵀ, as a colour. The float64 twin (and the legend) is src/lighting/normal-error.js.

// atan(|a×b|, a·b) stays accurate near 0°, where acos(a·b) does not. A zero vector has no direction: 90°.
float angleDegrees(vec3 a, vec3 b) {
  float c = length(cross(a, b));
  float d = dot(a, b);
  return (c == 0.0 && d == 0.0) ? 90.0 : degrees(atan(c, d));
}

// The ramp of NORMAL_ERROR_RAMP: five stops from 0° (dark blue) to 90° and beyond (pale yellow).
vec3 normalErrorColor(float angle) {
  float t = clamp(angle / 90.0, 0.0, 1.0) * 4.0;
  vec3 c0 = vec3(0.05, 0.10, 0.35);
  vec3 c1 = vec3(0.35, 0.15, 0.60);
  vec3 c2 = vec3(0.80, 0.25, 0.45);
  vec3 c3 = vec3(0.98, 0.60, 0.20);
  vec3 c4 = vec3(1.00, 0.95, 0.65);
  if (t < 1.0) return mix(c0, c1, t);
  if (t < 2.0) return mix(c1, c2, t - 1.0);
  if (t < 3.0) return mix(c2, c3, t - 2.0);
  return mix(c3, c4, t - 3.0);
}
