// Hand-built multi-object scenes for the reference-renderer tests: objects taken from one-object scenes.

/** A one-object scene's object under another name (N used = the correct N unless given). */
export const objectOf = (scene, name, normalMatrix = scene.objects[0].normalMatrix) => ({
  ...scene.objects[0],
  name,
  normalMatrix,
  correctNormalMatrix: scene.objects[0].normalMatrix,
});

/** The scene's lights and camera with the given objects, and any other fields replaced by `extra`. */
export const withObjects = (scene, objects, extra = {}) => ({ ...scene, objects, ...extra });

/** The same scene in the normal-error view. */
export const inErrorView = (scene) => ({ ...scene, view: { ...scene.view, output: 'normal-error' } });
