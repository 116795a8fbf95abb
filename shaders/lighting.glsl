// The lecture's lighting equation (Blinn-Phong), in eye coordinates, for up to MAX_LIGHTS lights:
//   I   = I_a + I_d + I_s
//   I_a = g_a + Σ l_a,i · m_a
//   I_d = Σ max(l̂_i · n̂, 0) · l_d,i · m_d
//   I_s = Σ [l̂_i · n̂ > 0] · max(ĥ_i · n̂, 0)^s · l_s,i · m_s,   ĥ_i = normalize(l̂_i + v̂),  v̂ = normalize(-p_eye)
//         (or, with PHONG_SPECULAR, max(r̂_i · v̂, 0)^s with r̂_i = 2(n̂·l̂_i)n̂ − l̂_i)
// The CPU copy of this equation (float64) must stay term for term the same.
//
// What is the same at every pixel comes from the CPU (writeLightingUniforms() in src/render/renderer.js):
// I_a whole, and the products l_d,i·m_d and l_s,i·m_s (componentwise). A fragment then reads 4 + 9·n
// uniform numbers instead of 13 + 12·n; in SwiftShader each read costs about as much as the arithmetic.
//
// Variants (see src/render/variant.js): the renderer prepends these #defines, so disabled lights and
// terms that cannot contribute cost nothing.
//   NUM_LIGHTS        enabled lights, 0 to MAX_LIGHTS (src/core/limits.js), packed first
//   LIGHT_POINT_MASK  bit i set: light i is a point light; clear: a directional light
//   USE_AMBIENT, USE_DIFFUSE, USE_SPECULAR   the terms that are on and can be non-zero
//   PHONG_SPECULAR    the specular term with r̂·v̂ (Phong) instead of ĥ·n̂ (Blinn, the lecture's)
#ifndef NUM_LIGHTS
#define NUM_LIGHTS 0
#endif
#ifndef LIGHT_POINT_MASK
#define LIGHT_POINT_MASK 0
#endif

#ifdef USE_AMBIENT
uniform vec3 u_ambient;                      // I_a = g_a + Σ l_a,i · m_a
#endif
#ifdef USE_SPECULAR
uniform float u_shininess;                   // s, from 1 to 2048
#endif
#if NUM_LIGHTS > 0
uniform vec3 u_lightPosEye[NUM_LIGHTS];      // a point light's position, or the unit direction toward a directional one
#ifdef USE_DIFFUSE
uniform vec3 u_diffuseProduct[NUM_LIGHTS];   // l_d,i · m_d
#endif
#ifdef USE_SPECULAR
uniform vec3 u_specularProduct[NUM_LIGHTS];  // l_s,i · m_s
#endif
#endif

// normalize(x), or 0 for a zero vector: normalize(0) is NaN, and whether NaN survives the max() and
// the comparisons after it differs between GPUs (SwiftShader's max(NaN, 0.0) is 0.0; others give NaN).
vec3 safeNormalize(vec3 x) {
  float xx = dot(x, x);
  return x * (xx > 0.0 ? inversesqrt(xx) : 0.0);
}

struct Terms {
  vec3 ambient;  // I_a
  vec3 diffuse;  // I_d
  vec3 specular; // I_s
};

#if NUM_LIGHTS > 0 && (defined(USE_DIFFUSE) || defined(USE_SPECULAR))
// Light i's diffuse and specular terms. Called once per light with a constant i (the unrolled loop
// below), so every array index and the light's type are compile-time constants after inlining.
void addLight(const int i, vec3 positionEye, vec3 n, vec3 v, inout Terms t) {
  // Selects, not branches (branches diverge across a SIMD software rasterizer). No direction (a
  // point light at the surface, a zero direction) gives l = 0, so l̂·n̂ = 0 and the gate closes.
  vec3 l;
  if (((LIGHT_POINT_MASK >> i) & 1) != 0) { // a constant: only one side is compiled
    l = safeNormalize(u_lightPosEye[i] - positionEye);
  } else {
    l = u_lightPosEye[i]; // a directional light's direction comes normalized (or zero) from the CPU
  }
  float ln = dot(l, n);
#ifdef USE_DIFFUSE
  t.diffuse += max(ln, 0.0) * u_diffuseProduct[i];
#endif
#ifdef USE_SPECULAR
#ifdef PHONG_SPECULAR
  // Phong: r̂ = 2(n̂·l̂)n̂ − l̂, the reflection of l̂ about n̂, against v̂.
  float base = max(dot(2.0 * ln * n - l, v), 0.0);
#else
  // Blinn: ĥ against n̂. l̂ = -v̂ leaves ĥ undefined: ĥ = 0, no highlight.
  float base = max(dot(safeNormalize(l + v), n), 0.0);
#endif
  float gate = ln > 0.0 ? 1.0 : 0.0; // the [l̂·n̂ > 0] gate; pow only ever sees a base in [0, 1]
  t.specular += gate * pow(base, u_shininess) * u_specularProduct[i];
#endif
}
#endif

// Each term at one surface point, before the clamp (lightingTerms() in src/lighting/equation.js).
// A term that is not compiled in is 0.
Terms lightingTerms(vec3 positionEye, vec3 normalEye) {
  Terms t = Terms(vec3(0.0), vec3(0.0), vec3(0.0));
#ifdef USE_AMBIENT
  t.ambient = u_ambient;
#endif
#if NUM_LIGHTS > 0 && (defined(USE_DIFFUSE) || defined(USE_SPECULAR))
  // A zero normal (a surface squashed edge-on) has no direction: light it as facing away.
  vec3 n = safeNormalize(normalEye);
  float pp = dot(positionEye, positionEye);
  vec3 v = pp > 0.0 ? -positionEye * inversesqrt(pp) : vec3(0.0, 0.0, 1.0);
  // Expanded before compiling into one call per light with a constant index (src/gl/unroll.js): a
  // real loop would index the uniform arrays at run time.
  #pragma unroll_loop_start
  for (int i = 0; i < NUM_LIGHTS; i++) {
    addLight(i, positionEye, n, v, t);
  }
  #pragma unroll_loop_end
#endif
  return t;
}

// I = clamp(I_a + I_d + I_s, 0, 1).
vec3 lighting(vec3 positionEye, vec3 normalEye) {
  Terms t = lightingTerms(positionEye, normalEye);
  return clamp(t.ambient + t.diffuse + t.specular, 0.0, 1.0);
}
