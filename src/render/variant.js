// Which shader variant a scene needs: the #define lines that compile in only what can contribute.
// Pure (no GL), so the choice is unit-tested; the renderer compiles each distinct variant once.

/** @param {ArrayLike<number>} rgb */
const anyPositive = (rgb) => rgb[0] > 0 || rgb[1] > 0 || rgb[2] > 0;

/**
 * @param {import('../scene/scene.js').Scene} scene
 * @returns {{key: string, defines: string[]}} defines in a fixed order; key names the variant
 */
export function variantOf(scene) {
  // The error view draws no lighting at all: only the two normals.
  if (scene.view.output === 'normal-error') return { key: 'NORMAL_ERROR', defines: ['NORMAL_ERROR'] };
  const { lights, material, terms, globalAmbient } = scene;
  /** @param {'ambient'|'diffuse'|'specular'} key */
  const someLight = (key) => lights.some((l) => anyPositive(l[key]));
  const ambient = terms.ambient && (anyPositive(globalAmbient) || (anyPositive(material.ambient) && someLight('ambient')));
  const diffuse = terms.diffuse && anyPositive(material.diffuse) && someLight('diffuse');
  const specular = terms.specular && anyPositive(material.specular) && someLight('specular');
  let pointMask = 0;
  lights.forEach((l, i) => { if (l.type === 'point') pointMask |= 1 << i; });
  const defines = [
    ...(scene.shading === 'vertex' ? ['PER_VERTEX'] : []),
    `NUM_LIGHTS ${lights.length}`,
    `LIGHT_POINT_MASK ${pointMask}`,
    ...(ambient ? ['USE_AMBIENT'] : []),
    ...(diffuse ? ['USE_DIFFUSE'] : []),
    ...(specular ? ['USE_SPECULAR'] : []),
    ...(specular && scene.specularModel === 'phong' ? ['PHONG_SPECULAR'] : []),
  ];
  return { key: defines.join(';'), defines };
}
