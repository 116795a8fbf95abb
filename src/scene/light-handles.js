// The lights in the picture, as handles to see and drag: a directional light is an arrow from the
// object toward it, ending at HANDLE_RADIUS along its direction; a point light is a small disc at its
// position. Pure: where each handle is (eye space and pixels), the line segments that draw it, and
// the light's new position when its handle is dragged to a pixel. Everything here works in eye
// coordinates with the scene's V and P, so the drawing and the picking use the same numbers.

/** The tip of a directional light's arrow: this far from the origin (the objects are about 1 in size). */
export const HANDLE_RADIUS = 1.6;
/** Where the arrow starts: on the unit sphere, the default objects' surface. */
const ARROW_START = 1;
/** The arrowhead's and the disc's size on screen, in drawing-buffer pixels. */
export const HANDLE_PIXELS = 8;
/** A pointerdown this close to a handle (in CSS px) grabs it instead of orbiting. */
export const GRAB_PIXELS = 10;
/** A finger's: it covers the handle it means, so it grabs from farther (a 44 px circle, as WCAG's enhanced target size). */
export const TOUCH_GRAB_PIXELS = 22;
const DISC_SEGMENTS = 12;

/**
 * @typedef {import('./scene.js').Scene} Scene
 * @typedef {[number, number, number]} Vec3
 *
 * One light's handle: `eye` its point in eye space, `pixel` where that lands in the drawing buffer
 * (x right, y down, continuous), `index` the light's index in state.lights.
 * @typedef {object} Handle
 * @property {number} index
 * @property {'directional'|'point'} type
 * @property {Vec3} eye
 * @property {[number, number]|null} pixel null when the handle is behind the eye
 * @property {number[]} color the light's diffuse colour l_d
 */

/** @type {(a: ArrayLike<number>, b: ArrayLike<number>) => number} */
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
/** @type {(a: ArrayLike<number>) => number} */
const norm = (a) => Math.hypot(a[0], a[1], a[2]);
/** @type {(a: ArrayLike<number>, k: number) => Vec3} */
const scaled = (a, k) => [a[0] * k, a[1] * k, a[2] * k];
/** @type {(a: ArrayLike<number>, b: ArrayLike<number>) => Vec3} */
const plus = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
/** @type {(a: ArrayLike<number>, b: ArrayLike<number>) => Vec3} */
const minus = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];

/** The world origin (the orbit's target, the objects' centre) in eye space: V's translation. @param {ArrayLike<number>} V */
const originEye = (V) => /** @type {Vec3} */ ([V[12], V[13], V[14]]);
/**
 * An eye direction taken back to the world by the transpose of V's rotation (V is rigid).
 * @type {(V: ArrayLike<number>, d: ArrayLike<number>) => Vec3}
 */
const toWorld = (V, d) => /** @type {Vec3} */ ([0, 1, 2].map((c) => V[4 * c] * d[0] + V[4 * c + 1] * d[1] + V[4 * c + 2] * d[2]));

/**
 * An eye-space point's place in the drawing buffer, or null behind the eye.
 * @param {Pick<Scene, 'projection'|'viewport'>} scene
 * @param {Vec3} p
 * @returns {[number, number]|null} x from the left, y from the top, in pixels (continuous)
 */
export function eyeToPixel({ projection: P, viewport: [width, height] }, p) {
  if (p[2] >= 0) return null;
  const x = (P[0] * p[0] + P[8] * p[2]) / -p[2];
  const y = (P[5] * p[1] + P[9] * p[2]) / -p[2];
  return [(x + 1) * width / 2, (1 - y) * height / 2];
}

/**
 * The ray from the eye (the origin) through a pixel, in eye space: a direction with z = −1.
 * @param {Pick<Scene, 'projection'|'viewport'>} scene
 * @param {[number, number]} pixel x from the left, y from the top
 * @returns {Vec3}
 */
function rayThrough({ projection: P, viewport: [width, height] }, [px, py]) {
  const x = (2 * px) / width - 1;
  const y = 1 - (2 * py) / height;
  return /** @type {Vec3} */ ([(x + P[8]) / P[0], (y + P[9]) / P[5], -1]);
}

/**
 * The handles of the scene's enabled lights, in the order of state.lights.
 * @param {Scene} scene
 * @param {{enabled: boolean}[]} [lights] state.lights (scene.lights holds the enabled ones, packed), for
 *   each handle's index in it; without, the index in scene.lights
 * @returns {Handle[]}
 */
export function lightHandles(scene, lights) {
  const indices = lights ? lights.flatMap((l, i) => (l.enabled ? [i] : [])) : scene.lights.map((_, k) => k);
  return scene.lights.map((light, k) => {
    const [x, y, z] = light.positionEye;
    const direction = /** @type {Vec3} */ ([x, y, z]);
    const eye = light.type === 'point'
      ? direction
      : plus(originEye(scene.viewMatrix), scaled(direction, HANDLE_RADIUS / (norm(direction) || 1)));
    return { index: indices[k], type: light.type, eye, pixel: eyeToPixel(scene, eye), color: light.diffuse };
  });
}

/** Eye-space units per drawing-buffer pixel at depth −z. @type {(scene: Scene, z: number) => number} */
const unitsPerPixel = (scene, z) => (2 * -z) / (scene.viewport[1] * scene.projection[5]);

/**
 * The line segments that draw the handles, as eye-space end points with the light's colour:
 * a directional light's shaft and arrowhead (facing the camera), a point light's disc outline and cross.
 * @param {Scene} scene
 * @param {Handle[]} handles
 * @returns {{from: Vec3, to: Vec3, color: number[]}[]}
 */
export function handleSegments(scene, handles) {
  /** @type {{from: Vec3, to: Vec3, color: number[]}[]} */
  const segments = [];
  for (const { type, eye, color } of handles) {
    if (eye[2] >= 0) continue; // behind the eye: nothing to draw
    const size = HANDLE_PIXELS * unitsPerPixel(scene, eye[2]);
    /** @type {(from: Vec3, to: Vec3) => number} */
    const add = (from, to) => segments.push({ from, to, color });
    if (type === 'point') {
      for (let i = 0; i < DISC_SEGMENTS; i++) {
        const angle = (/** @type {number} */ j) => (2 * Math.PI * j) / DISC_SEGMENTS;
        const at = (/** @type {number} */ j) => plus(eye, [size * Math.cos(angle(j)), size * Math.sin(angle(j)), 0]);
        add(at(i), at(i + 1));
      }
      add(plus(eye, [-size, 0, 0]), plus(eye, [size, 0, 0]));
      add(plus(eye, [0, -size, 0]), plus(eye, [0, size, 0]));
      continue;
    }
    const origin = originEye(scene.viewMatrix);
    const axis = scaled(minus(eye, origin), 1 / HANDLE_RADIUS);
    add(plus(origin, scaled(axis, ARROW_START)), eye);
    // The head's barbs lie in the plane of the arrow and the line of sight, so they face the camera.
    let side = [axis[1] * eye[2] - axis[2] * eye[1], axis[2] * eye[0] - axis[0] * eye[2], axis[0] * eye[1] - axis[1] * eye[0]];
    if (norm(side) < 1e-9) side = [1, 0, 0]; // the arrow points straight at the eye
    side = scaled(side, size / norm(side));
    const back = minus(eye, scaled(axis, 1.5 * size));
    add(eye, plus(back, side));
    add(eye, minus(back, side));
  }
  return segments;
}

/**
 * The handle within `reach` CSS pixels of a pixel, nearest first; null if none.
 * @param {Handle[]} handles
 * @param {[number, number]} pixel drawing-buffer pixels
 * @param {number} pixelsPerCss drawing-buffer pixels per CSS pixel
 * @param {number} reach GRAB_PIXELS for a mouse or a pen, TOUCH_GRAB_PIXELS for a finger
 * @returns {Handle|null}
 */
export function handleAt(handles, [x, y], pixelsPerCss = 1, reach = GRAB_PIXELS) {
  let best = null;
  let bestDistance = reach * pixelsPerCss;
  for (const handle of handles) {
    if (!handle.pixel) continue;
    const d = Math.hypot(handle.pixel[0] - x, handle.pixel[1] - y);
    if (d <= bestDistance) [best, bestDistance] = [handle, d];
  }
  return best;
}

/**
 * A light's new world position when its handle is dragged to `pixel`. A directional light: the ray
 * through the pixel meets the sphere of HANDLE_RADIUS about the origin (on the side the handle was
 * grabbed on; outside the sphere, at its nearest point to the ray), and the direction keeps its
 * length. A point light moves in the plane through it that faces the camera.
 * @param {Scene} scene the scene the drag started in (the camera does not move during a drag)
 * @param {Handle} handle as grabbed
 * @param {[number, number]} pixel where the handle is now, drawing-buffer pixels
 * @param {Vec3} position the light's world position (or direction) when grabbed
 * @returns {Vec3} the new position, world coordinates
 */
export function dragLight(scene, handle, pixel, position) {
  const V = scene.viewMatrix;
  const ray = rayThrough(scene, pixel);
  if (handle.type === 'point') {
    const hit = scaled(ray, handle.eye[2] / ray[2]);
    return toWorld(V, minus(hit, originEye(V)));
  }
  const center = originEye(V);
  const unit = scaled(ray, 1 / norm(ray));
  const along = dot(center, unit); // the ray's nearest point to the centre
  const nearest = scaled(unit, along);
  const offset = minus(nearest, center);
  const gap2 = HANDLE_RADIUS ** 2 - dot(offset, offset);
  let onSphere;
  if (gap2 <= 0) {
    onSphere = plus(center, scaled(offset, HANDLE_RADIUS / (norm(offset) || 1)));
  } else {
    // Grabbed where the sphere faces away from the eye (beyond its silhouette): stay on that side.
    const far = dot(minus(handle.eye, center), center) > -(HANDLE_RADIUS ** 2);
    onSphere = scaled(unit, along + (far ? 1 : -1) * Math.sqrt(gap2));
  }
  const direction = toWorld(V, scaled(minus(onSphere, center), 1 / HANDLE_RADIUS));
  const length = norm(position) || 1;
  return scaled(direction, length);
}
