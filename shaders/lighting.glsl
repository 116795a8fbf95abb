// The lecture's lighting equation (Blinn-Phong), in eye coordinates, for up to 8 lights:
//   I   = I_a + I_d + I_s
//   I_a = g_a + Σ l_a,i · m_a
//   I_d = Σ max(l̂_i · n̂, 0) · l_d,i · m_d
//   I_s = Σ [l̂_i · n̂ > 0] · max(ĥ_i · n̂, 0)^s · l_s,i · m_s,   ĥ_i = normalize(l̂_i + v̂),  v̂ = normalize(-p_eye)
// The CPU copy of this equation (float64) must stay term for term the same.

// Variants (see src/render/variant.js): the renderer prepends these #defines, so disabled lights and
// terms that cannot contribute cost nothing.
//   NUM_LIGHTS        enabled lights, 0 to 8, packed first
//   LIGHT_POINT_MASK  bit i set: light i is a point light; clear: a directional light
//   USE_AMBIENT, USE_DIFFUSE, USE_SPECULAR   the terms that are on and can be non-zero
#ifndef NUM_LIGHTS
#define NUM_LIGHTS 0
#endif
#ifndef LIGHT_POINT_MASK
#define LIGHT_POINT_MASK 0
#endif

#ifdef USE_AMBIENT
uniform vec3 u_globalAmbient;            // g_a
uniform vec3 u_materialAmbient;          // m_a
#endif
#ifdef USE_DIFFUSE
uniform vec3 u_materialDiffuse;          // m_d
#endif
#ifdef USE_SPECULAR
uniform vec3 u_materialSpecular;         // m_s
uniform float u_shininess;               // s, from 1 to 2048
#endif
#if NUM_LIGHTS > 0
uniform vec3 u_lightPosEye[NUM_LIGHTS];  // a point light's position, or the direction toward a directional one
#ifdef USE_AMBIENT
uniform vec3 u_lightAmbient[NUM_LIGHTS]; // l_a,i
#endif
#ifdef USE_DIFFUSE
uniform vec3 u_lightDiffuse[NUM_LIGHTS]; // l_d,i
#endif
#ifdef USE_SPECULAR
uniform vec3 u_lightSpecular[NUM_LIGHTS];// l_s,i
#endif
#endif

struct Terms {
  vec3 ambient;  // I_a
  vec3 diffuse;  // I_d
  vec3 specular; // I_s
};

// Each term at one surface point, before the clamp (lightingTerms() in src/lighting/equation.js).
// A term that is not compiled in is 0.
Terms lightingTerms(vec3 positionEye, vec3 normalEye) {
  Terms t = Terms(vec3(0.0), vec3(0.0), vec3(0.0));
#ifdef USE_AMBIENT
  t.ambient = u_globalAmbient;
#endif
#if NUM_LIGHTS > 0 && (defined(USE_AMBIENT) || defined(USE_DIFFUSE) || defined(USE_SPECULAR))
  // A zero normal (a surface squashed edge-on) has no direction: light it as facing away.
  float nn = dot(normalEye, normalEye);
  vec3 n = nn > 0.0 ? normalEye * inversesqrt(nn) : vec3(0.0);
#ifdef USE_SPECULAR
  float pp = dot(positionEye, positionEye);
  vec3 v = pp > 0.0 ? -positionEye * inversesqrt(pp) : vec3(0.0, 0.0, 1.0);
#endif
  for (int i = 0; i < NUM_LIGHTS; ++i) {
#ifdef USE_AMBIENT
    t.ambient += u_lightAmbient[i] * u_materialAmbient;
#endif
#if defined(USE_DIFFUSE) || defined(USE_SPECULAR)
    // A constant after the loop is unrolled: each light's type is compiled in.
    bool point = ((LIGHT_POINT_MASK >> i) & 1) != 0;
    vec3 toLight = point ? u_lightPosEye[i] - positionEye : u_lightPosEye[i];
    float ll = dot(toLight, toLight);
    if (ll == 0.0) continue; // no direction: a point light at the surface, or a zero direction
    vec3 l = toLight * inversesqrt(ll);

    float ln = dot(l, n);
    if (ln <= 0.0) continue; // the [l̂·n̂ > 0] gate: a surface facing away gets no diffuse and no specular
#ifdef USE_DIFFUSE
    t.diffuse += ln * u_lightDiffuse[i] * u_materialDiffuse;
#endif
#ifdef USE_SPECULAR
    vec3 halfway = l + v;
    float hh = dot(halfway, halfway);
    if (hh > 0.0) { // l̂ = -v̂ leaves ĥ undefined
      float hn = max(dot(halfway * inversesqrt(hh), n), 0.0);
      t.specular += pow(hn, u_shininess) * u_lightSpecular[i] * u_materialSpecular;
    }
#endif
#endif
  }
#endif
  return t;
}

// I = clamp(I_a + I_d + I_s, 0, 1).
vec3 lighting(vec3 positionEye, vec3 normalEye) {
  Terms t = lightingTerms(positionEye, normalEye);
  return clamp(t.ambient + t.diffuse + t.specular, 0.0, 1.0);
}
