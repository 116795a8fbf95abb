// Hand-built multi-object scenes for the reference-renderer tests: objects taken from one-object scenes.

/** A scene's top-level object as an entry of scene.objects (N used = the correct N unless given). */
export const objectOf = (scene, name, normalMatrix = scene.normalMatrix) => ({
  name,
  mesh: scene.mesh,
  modelView: scene.modelView,
  normalMatrix,
  correctNormalMatrix: scene.normalMatrix,
  frontFace: scene.frontFace,
});

/** The scene's lights and camera with the given objects; the top level is the first object. */
export const withObjects = (scene, objects, extra = {}) => ({
  ...scene,
  objects,
  mesh: objects[0].mesh,
  modelView: objects[0].modelView,
  normalMatrix: objects[0].normalMatrix,
  frontFace: objects[0].frontFace,
  ...extra,
});
