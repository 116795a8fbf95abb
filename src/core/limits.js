// Limits shared by the state's schema, the renderer and the shaders' variants: one place for each.

/** The most lights a scene has; the shaders' per-light code is unrolled from NUM_LIGHTS ≤ MAX_LIGHTS. */
export const MAX_LIGHTS = 8;
