// The canvas' gestures, from pointer, wheel and key events (plain objects with the events' fields)
// to edits through the app: one pointer drags to orbit, or drags a light's handle it went down on;
// two pointers pinch to zoom; the wheel zooms; a press without a drag stays a click (the inspector's).
// DOM-free: main.js passes the events in and does the pointer capture and preventDefault.
import { DRAG_THRESHOLD, cameraKey, orbit, pinchZoom, wheelZoom, zoom } from './orbit.js';
import { GRAB_PIXELS, TOUCH_GRAB_PIXELS, dragLight, handleAt, lightHandles } from '../scene/light-handles.js';
import { roundAt } from '../ui/control-table.js';

/**
 * A camera patch at the precision of the camera's controls (whole degrees, the distance to 0.01): what
 * a drag writes is what the sliders show and the link holds.
 * @param {{yaw?: number, pitch?: number, distance?: number}} camera
 */
const cameraAsShown = (camera) => Object.fromEntries(Object.entries(camera).map(([key, v]) => [key, roundAt(['camera', key], v)]));

/**
 * @typedef {{pointerId: number, clientX: number, clientY: number, pointerType?: string}} PointerLike
 *
 * @typedef {object} GestureHost
 * @property {() => import('../scene/state.js').State} getState
 * @property {() => import('../scene/scene.js').Scene|null} getScene the scene of the latest frame
 * @property {(patch: object) => unknown} update an edit through the app (validated, one frame)
 * @property {() => void} resetView the camera back to the step's preset
 * @property {() => {left: number, top: number, width: number, height: number}} rect the canvas' client rectangle
 * @property {() => [number, number]} size the drawing buffer's size
 */

/** @param {GestureHost} host */
export function createGestures(host) {
  /** @type {Map<number, {x: number, y: number}>} */
  const pointers = new Map();
  /**
   * @typedef {{scene: import('../scene/scene.js').Scene, handle: import('../scene/light-handles.js').Handle,
   *   position: import('../scene/state.js').Vec3, offset: number[]}} Grab a light's handle being dragged
   * @type {null|{mode: 'press'|'orbit'|'light'|'pinch'|'done', x: number, y: number,
   *   camera: import('../scene/state.js').State['camera'], grab?: Grab|null}}
   */
  let gesture = null;
  let swallowClick = false;
  /** @type {null|{exact: number, shown: number}} the wheel's last distance, and the rounded one it wrote */
  let wheeled = null;

  /**
   * A client point in drawing-buffer pixels (continuous), and buffer pixels per CSS pixel.
   * @param {number} x @param {number} y
   */
  function toBuffer(x, y) {
    const rect = host.rect();
    const [width, height] = host.size();
    return { pixel: /** @type {[number, number]} */ ([((x - rect.left) / rect.width) * width, ((y - rect.top) / rect.height) * height]),
      scale: width / (rect.width || 1) };
  }

  /**
   * A handle under the point, with what dragging it needs; null if the handles are hidden or none is near.
   * @param {number} x @param {number} y @param {number} reach @returns {Grab|null}
   */
  function grabAt(x, y, reach) {
    const state = host.getState();
    const scene = host.getScene();
    if (!state.view.lights || !scene) return null;
    const { pixel, scale } = toBuffer(x, y);
    const handle = handleAt(lightHandles(scene, state.lights), pixel, scale, reach);
    // handleAt() passes over handles off the picture, so the one it finds has a pixel.
    if (!handle?.pixel) return null;
    const offset = [handle.pixel[0] - pixel[0], handle.pixel[1] - pixel[1]];
    const position = /** @type {import('../scene/state.js').Vec3} */ (state.lights[handle.index].position.slice());
    return { scene, handle, position, offset };
  }

  const span = () => {
    const [a, b] = [...pointers.values()];
    return Math.hypot(a.x - b.x, a.y - b.y);
  };

  return {
    /** @param {PointerLike} event @returns {boolean} whether the canvas should capture the pointer */
    down(event) {
      pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
      const camera = { ...host.getState().camera };
      if (pointers.size === 1) {
        swallowClick = false;
        const grab = grabAt(event.clientX, event.clientY, event.pointerType === 'touch' ? TOUCH_GRAB_PIXELS : GRAB_PIXELS);
        gesture = { mode: grab ? 'light' : 'press', x: event.clientX, y: event.clientY, camera, grab };
        if (grab) swallowClick = true;
      } else if (pointers.size === 2) {
        gesture = { mode: 'pinch', x: span(), y: 0, camera };
        swallowClick = true;
      }
      return true;
    },
    /** @param {PointerLike} event */
    move(event) {
      const pointer = pointers.get(event.pointerId);
      if (!pointer || !gesture) return;
      pointer.x = event.clientX;
      pointer.y = event.clientY;
      const dx = event.clientX - gesture.x;
      const dy = event.clientY - gesture.y;
      if (gesture.mode === 'press' && Math.hypot(dx, dy) >= DRAG_THRESHOLD) {
        gesture.mode = 'orbit';
        swallowClick = true;
      }
      if (gesture.mode === 'orbit') host.update({ camera: cameraAsShown(orbit(gesture.camera, dx, dy)) });
      else if (gesture.mode === 'pinch' && pointers.size === 2) {
        host.update({ camera: cameraAsShown({ distance: pinchZoom(gesture.camera.distance, gesture.x, span()) }) });
      } else if (gesture.mode === 'light' && gesture.grab) {
        const { scene, handle, position, offset } = gesture.grab;
        const { pixel } = toBuffer(event.clientX, event.clientY);
        const moved = dragLight(scene, handle, [pixel[0] + offset[0], pixel[1] + offset[1]], position);
        // At the position sliders' precision: the state, the link and the sliders say the same numbers.
        const lights = host.getState().lights.map((light, i) => (i === handle.index ? { position: roundAt(['lights', i, 'position'], moved) } : {}));
        host.update({ lights });
      }
    },
    /**
     * A pointer went up or was cancelled.
     * @param {PointerLike} event
     * @param {boolean} [cancelled]
     * @returns {boolean} true for a tap: one pointer up where it went down (give or take DRAG_THRESHOLD)
     */
    up(event, cancelled = false) {
      if (!pointers.delete(event.pointerId)) return false;
      const tap = !cancelled && pointers.size === 0 && gesture?.mode === 'press';
      // After a pinch the last finger does not start an orbit.
      if (pointers.size === 0) gesture = null;
      else if (gesture) gesture.mode = 'done';
      // The tap inspects at once (a touch may bring no click); the click that may follow does not.
      if (tap) swallowClick = true;
      return tap;
    },
    /** A click: true unless it ends a pointer's press (a tap already inspected; a drag, pinch or handle's drag does not). */
    clickInspects() {
      const inspects = !swallowClick;
      swallowClick = false;
      return inspects;
    },
    /** @param {{deltaY: number, deltaMode?: number}} event */
    wheel(event) {
      // A trackpad sends deltas too small to move a rounded distance: the wheel goes on from its own
      // unrounded distance while the state still shows the one it wrote.
      const { distance } = host.getState().camera;
      const from = wheeled && wheeled.shown === distance ? wheeled.exact : distance;
      const exact = wheelZoom(from, event);
      wheeled = { exact, shown: roundAt(['camera', 'distance'], exact) };
      host.update({ camera: { distance: wheeled.shown } });
    },
    /**
     * A key on the focused canvas. @returns {boolean} whether it was a camera key
     * @param {{key: string, shiftKey?: boolean, ctrlKey?: boolean, altKey?: boolean, metaKey?: boolean}} event
     */
    key(event) {
      const action = cameraKey(event);
      if (!action) return false;
      const { camera } = host.getState();
      if ('orbit' in action) host.update({ camera: cameraAsShown(orbit(camera, ...action.orbit)) });
      else if ('zoom' in action) host.update({ camera: cameraAsShown({ distance: zoom(camera.distance, action.zoom) }) });
      else host.resetView();
      return true;
    },
  };
}
