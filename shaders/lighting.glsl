// The lecture's lighting equation (Blinn-Phong), in eye coordinates, for up to MAX_LIGHTS lights:
//   I   = I_a + I_d + I_s
//   I_a = g_a + Σ l_a,i · m_a
//   I_d = Σ max(l̂_i · n̂, 0) · l_d,i · m_d
//   I_s = Σ [l̂_i · n̂ > 0] · max(ĥ_i · n̂, 0)^s · l_s,i · m_s,   ĥ_i = normalize(l̂_i + v̂),  v̂ = normalize(-p_eye)
// The CPU copy of this equation (float64) must stay term for term the same.

#define MAX_LIGHTS 8

uniform vec3 u_globalAmbient;            // g_a
uniform int u_lightCount;                // enabled lights, packed first
uniform vec4 u_lightPosEye[MAX_LIGHTS];  // w = 1: point light position; w = 0: direction toward the light
uniform vec3 u_lightAmbient[MAX_LIGHTS]; // l_a,i
uniform vec3 u_lightDiffuse[MAX_LIGHTS]; // l_d,i
uniform vec3 u_lightSpecular[MAX_LIGHTS];// l_s,i
uniform vec3 u_materialAmbient;          // m_a
uniform vec3 u_materialDiffuse;          // m_d
uniform vec3 u_materialSpecular;         // m_s
uniform float u_shininess;               // s, from 1 to 2048
uniform vec3 u_terms;                    // 1.0 or 0.0: ambient, diffuse, specular on or off

struct Terms {
  vec3 ambient;  // I_a
  vec3 diffuse;  // I_d
  vec3 specular; // I_s
};

// Each term at one surface point, before the clamp (lightingTerms() in src/lighting/equation.js).
Terms lightingTerms(vec3 positionEye, vec3 normalEye) {
  // A zero normal (a surface squashed edge-on) has no direction: light it as facing away.
  float nn = dot(normalEye, normalEye);
  vec3 n = nn > 0.0 ? normalEye * inversesqrt(nn) : vec3(0.0);
  float pp = dot(positionEye, positionEye);
  vec3 v = pp > 0.0 ? -positionEye * inversesqrt(pp) : vec3(0.0, 0.0, 1.0);

  vec3 ambient = u_globalAmbient;
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  for (int i = 0; i < MAX_LIGHTS; ++i) {
    if (i >= u_lightCount) break;
    ambient += u_lightAmbient[i] * u_materialAmbient;

    vec4 light = u_lightPosEye[i];
    vec3 toLight = light.w == 0.0 ? light.xyz : light.xyz - positionEye;
    float ll = dot(toLight, toLight);
    if (ll == 0.0) continue; // no direction: a point light at the surface, or a zero direction
    vec3 l = toLight * inversesqrt(ll);

    float ln = dot(l, n);
    if (ln <= 0.0) continue; // the [l̂·n̂ > 0] gate: a surface facing away gets no diffuse and no specular
    diffuse += ln * u_lightDiffuse[i] * u_materialDiffuse;

    vec3 halfway = l + v;
    float hh = dot(halfway, halfway);
    if (hh > 0.0) { // l̂ = -v̂ leaves ĥ undefined
      float hn = max(dot(halfway * inversesqrt(hh), n), 0.0);
      specular += pow(hn, u_shininess) * u_lightSpecular[i] * u_materialSpecular;
    }
  }
  return Terms(ambient, diffuse, specular);
}

// I = clamp(I_a + I_d + I_s, 0, 1), with the terms that are switched off left out.
vec3 lighting(vec3 positionEye, vec3 normalEye) {
  Terms t = lightingTerms(positionEye, normalEye);
  return clamp(u_terms.x * t.ambient + u_terms.y * t.diffuse + u_terms.z * t.specular, 0.0, 1.0);
}
