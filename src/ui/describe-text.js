// The picture's description in words: the facts of src/reference/describe.js as whole sentences, each a
// message of src/locales/<language>/describe.ftl looked up by its id with the page's t(), so a translator
// has every sentence whole, with its variants (where a highlight is, which side is dark) inside it, never
// pieced together from translated fragments. Numbers go in as numbers: Fluent formats them in the locale.
// DOM-free.
import { t } from '../i18n/i18n.js';

/**
 * @typedef {import('../reference/describe.js').Facts} Facts
 * @typedef {import('../reference/describe.js').PictureFacts} PictureFacts
 * @typedef {import('../reference/describe.js').Place} Place
 */

/** @param {number} v whole degrees */
const degrees = (v) => Math.round(v);
/** @param {number} v a factor, to two places */
const factor = (v) => Math.round(v * 100) / 100;

/**
 * The sentences about one view's picture: the lit and dark side and the highlight, or the error.
 * @param {PictureFacts} picture
 * @returns {string[]}
 */
export function pictureSentences(picture) {
  if (!picture.visible) return [t('describe-nothing')];
  if (picture.error) {
    const { error } = picture;
    return [t('describe-error-view'), error.place === null ? t('describe-error-none') : t('describe-error', { place: error.place, degrees: degrees(error.maxDegrees) })];
  }
  /** @type {string[]} */
  const out = [];
  const { light, highlight } = picture;
  if (light) {
    if (light.kind === 'flat') out.push(t('describe-flat'));
    else {
      if (light.lit) out.push(t('describe-lit', { place: light.lit }));
      if (light.dark === 'side' && light.darkPlace) out.push(t('describe-dark-side', { place: light.darkPlace }));
      else out.push(t(`describe-dark-${light.dark === 'side' ? 'scattered' : light.dark}`));
    }
  }
  if (highlight) {
    if (highlight.size === 'none' || !highlight.place) out.push(t('describe-highlight-none'));
    else if (highlight.others.length === 0) {
      out.push(t('describe-highlight', { size: highlight.size, side: highlight.side ?? 'center', place: highlight.place }));
    }
    else if (highlight.others.length === 1) out.push(t('describe-highlight-two', { place: highlight.place, other: highlight.others[0] }));
    else out.push(t('describe-highlight-many', { place: highlight.place, count: highlight.others.length + 1 }));
  }
  return out;
}

/**
 * The whole description, sentence by sentence: the object and its placement, the camera, then the
 * picture, or each half of a split.
 * @param {Facts} facts
 * @returns {string[]}
 */
export function describeSentences(facts) {
  const { shape, camera } = facts;
  /** @type {string[]} */
  const out = [];
  if (shape.scene === 'arm' && shape.arm) out.push(t('describe-arm', { base: degrees(shape.arm.base), elbow: degrees(shape.arm.elbow) }));
  else out.push(t('describe-object', { mesh: shape.mesh }));
  const first = facts.picture ?? facts.halves[0]?.picture;
  if (first?.visible && first.objectPlace && first.objectPlace !== 'center') out.push(t('describe-object-place', { place: first.objectPlace }));
  for (const turn of shape.turns) out.push(t('describe-turned', { degrees: degrees(turn.degrees), axis: turn.axis }));
  for (const turn of shape.preTurns) out.push(t('describe-pre-turned', { degrees: degrees(turn.degrees), axis: turn.axis }));
  if (shape.uniform !== null) out.push(t('describe-uniform', { factor: factor(shape.uniform) }));
  for (const s of shape.stretched) out.push(t('describe-stretched', { factor: factor(s.factor), axis: s.axis }));
  for (const s of shape.squashed) out.push(t('describe-squashed', { factor: factor(s.factor), axis: s.axis }));
  for (const axis of shape.flattened) out.push(t('describe-flattened', { axis }));
  if (shape.mirrored) out.push(t('describe-mirrored'));
  if (degrees(camera.yaw) !== 0) out.push(t('describe-camera-yaw', { degrees: Math.abs(degrees(camera.yaw)), side: camera.yaw < 0 ? 'left' : 'right' }));
  if (degrees(camera.pitch) !== 0) out.push(t('describe-camera-pitch', { degrees: Math.abs(degrees(camera.pitch)), side: camera.pitch < 0 ? 'below' : 'above' }));
  if (facts.picture) return [...out, ...pictureSentences(facts.picture)];
  for (const half of facts.halves) {
    // A label hidden from the picture (a prediction not yet answered) is not told either.
    out.push(half.label === null ? t('describe-half-unnamed', { side: half.side }) : t('describe-half', { side: half.side, label: half.label }));
    out.push(...pictureSentences(half.picture));
  }
  return out;
}

/**
 * What changed in one view's picture between two descriptions of it.
 * @param {PictureFacts} before
 * @param {PictureFacts} after
 * @returns {string[]}
 */
function pictureChanges(before, after) {
  if (before.visible !== after.visible || Boolean(before.error) !== Boolean(after.error)) return pictureSentences(after);
  if (!after.visible) return [];
  /** @type {string[]} */
  const out = [];
  if (before.error && after.error) {
    if (before.error.place !== after.error.place) {
      out.push(after.error.place === null ? t('describe-error-none') : t('change-error-moved', { place: after.error.place, degrees: degrees(after.error.maxDegrees) }));
    }
    return out;
  }
  const a = before.highlight, b = after.highlight;
  if (a && b) {
    if (a.size !== 'none' && b.size === 'none') out.push(t('change-highlight-gone'));
    else if (a.size === 'none' && b.size !== 'none' && b.place) out.push(t('change-highlight-back', { place: b.place }));
    else if (b.size !== 'none' && b.place) {
      if (a.place !== b.place) out.push(t('change-highlight-moved', { place: b.place }));
      else if (a.side !== b.side && b.side) out.push(t('change-highlight-side', { side: b.side }));
      if (a.size !== b.size) out.push(t('change-highlight-size', { size: b.size }));
    }
  }
  const l = before.light, m = after.light;
  if (l && m && l.kind !== m.kind) {
    // Flat to shaded or back: the light's sentences whole (where it is brightest, its dark side); what
    // the highlight did is told above.
    out.push(...pictureSentences({ ...after, highlight: null }).filter((s) => !out.includes(s)));
  } else if (l && m && m.kind === 'shaded' && (l.dark !== m.dark || l.darkPlace !== m.darkPlace)) {
    if (m.dark === 'side' && m.darkPlace) out.push(t('change-dark-moved', { place: m.darkPlace }));
    else out.push(t(`change-dark-${m.dark === 'side' ? 'scattered' : m.dark}`));
  }
  return out;
}

/**
 * What a change did to the picture, for announcing it: the moves of the highlight and the dark side (and
 * the camera), or the whole new description when the object, its placement or the view is another.
 * Empty when nothing a description states changed.
 * @param {Facts|null} before the description announced last, null for none
 * @param {Facts} after
 * @returns {string[]}
 */
export function changeSentences(before, after) {
  if (!before || before.split !== after.split || JSON.stringify(before.shape) !== JSON.stringify(after.shape)) {
    return describeSentences(after);
  }
  /** @type {string[]} */
  const out = [];
  const camera = (/** @type {Facts} */ f) => [degrees(f.camera.yaw), degrees(f.camera.pitch)].join();
  if (camera(before) !== camera(after)) {
    const { yaw, pitch } = after.camera;
    if (degrees(yaw) === 0 && degrees(pitch) === 0) out.push(t('change-camera-front'));
    else {
      out.push(t('change-camera', {
        yaw: Math.abs(degrees(yaw)), yawSide: yaw < 0 ? 'left' : 'right', pitch: Math.abs(degrees(pitch)), pitchSide: pitch < 0 ? 'below' : 'above',
      }));
    }
  }
  // A zoom (the wheel, + and −) changes no place a description names: the camera's distance says it.
  const near = after.camera.distance - before.camera.distance;
  if (Math.abs(near) > 1e-6 * Math.max(1, before.camera.distance)) out.push(t(near < 0 ? 'change-camera-closer' : 'change-camera-farther'));
  if (before.picture && after.picture) return [...out, ...pictureChanges(before.picture, after.picture)];
  after.halves.forEach((half, i) => {
    const changes = pictureChanges(before.halves[i].picture, half.picture);
    if (changes.length) out.push(t('change-in-half', { side: half.side }), ...changes);
  });
  return out;
}
