// Practice, "Predict the highlight": a sphere lit by one directional light, drawn without its specular
// term, and the student clicks where the highlight will be. The true place is the maximum of ĥ·n̂ (so of
// (ĥ·n̂)^s, for any s) over the visible sphere, found from the picture's own scene in eye coordinates with
// v̂ = normalize(eye − p) at every point (perspective: v̂ is not the same everywhere), then projected to
// the picture's pixels. The solution draws the same scene with the specular term on and marks the point.
import { vec3 } from 'gl-matrix';
import { createRandom } from './random.js';
import { decimal, numberList } from './format.js';
import { t } from '../i18n/i18n.js';
import { guardedCheck } from './check.js';
import { pictureScene } from './pictures.js';
import { presetState } from '../scene/presets.js';
import { validate } from '../scene/state.js';
import { SPHERE_RADIUS } from '../scene/meshes.js';

/**
 * @typedef {import('./exercise.js').Exercise} Exercise
 * @typedef {import('./exercise.js').Answer} Answer
 * @typedef {import('./exercise.js').Verdict} Verdict
 * @typedef {import('./exercise.js').PictureSpec} PictureSpec
 * @typedef {import('../scene/scene.js').Scene} Scene
 * @typedef {{x: number, y: number}} Pixel a point in the picture, in pixels from its top left (pixel
 *   (i, j) has its centre at (i + 0.5, j + 0.5))
 *
 * What the checker needs.
 * @typedef {object} HighlightKey
 * @property {Pixel} max where ĥ·n̂ is largest
 * @property {Pixel} diffuse where l̂·n̂ is largest: the brightest point of the prompt's picture
 * @property {Array<Pixel & {kind: 'centre'|'left-right'|'up-down'}>} mirrors mirror images of max far enough from it to
 *   be a mistake: through the disc's centre, left and right swapped, up and down swapped
 * @property {{x: number, y: number, r: number}} disc the sphere's outline in the picture
 * @property {number} radius a click this close to max is right
 * @property {string} [radiusWords] what the radius is, after its pixels (Practice's: 8% of the picture)
 */

/** The picture's width and height in pixels. */
const SIZE = 320;

/**
 * A click within 8% of the picture (25.6 px) of the true maximum is right: about a quarter of the
 * sphere's radius on screen at the usual distance (≈100 px), the precision of a prediction made by
 * reasoning (ĥ halfway between l̂ and v̂) rather than measured. Taking v̂ = +z everywhere (no
 * perspective) lands 5–8 px from the true point, inside it; clicking the diffuse maximum, the brightest
 * point of the picture, lands 8 px or more outside it (the generator keeps it so).
 */
const HIGHLIGHT_RADIUS = 0.08 * SIZE;

/** A mistake's point (the diffuse maximum, a mirror image) is at least this far beyond the radius. */
const CLEARANCE = 6;

const SHININESS = [16, 32, 64, 128];
const DISTANCES = [3, 4, 5];
const ATTEMPTS = 100;
const { dot } = vec3;

/** Directions toward the light with hand-friendly components (hundredths), in front of the sphere. */
const DIRECTIONS = (() => {
  const parts = [0, 28, 36, 48, 60, 64, 80, 96, 100];
  const out = [];
  for (const a of parts) for (const b of parts) for (const c of parts) {
    if (a * a + b * b + c * c !== 10000 || c < 36 || c > 80) continue;
    for (const sx of a ? [1, -1] : [1]) for (const sy of b ? [1, -1] : [1]) out.push([sx * a / 100, sy * b / 100, c / 100]);
  }
  return out;
})();

/** @param {number[]} a */
const unit = (a) => {
  const length = Math.hypot(a[0], a[1], a[2]);
  return [a[0] / length, a[1] / length, a[2] / length];
};

/**
 * The sphere in the picture's scene, in eye coordinates: its centre, radius, the light's l̂ (a
 * directional light's; for a point light the direction from the centre) and l̂ at a surface point p
 * (a point light's changes across the sphere, as v̂ does).
 * @param {Scene} scene
 */
function sphereOf(scene) {
  const mv = scene.objects[0].modelView;
  const light = scene.lights[0].positionEye;
  const centre = [mv[12], mv[13], mv[14]];
  const point = light[3] !== 0;
  const l = point ? unit([0, 1, 2].map((i) => light[i] - centre[i])) : unit([light[0], light[1], light[2]]);
  return {
    centre,
    radius: SPHERE_RADIUS * Math.hypot(mv[0], mv[1], mv[2]), // a uniform scale: every column has this length
    l,
    /** @param {number[]} p */
    toLight: (p) => (point ? unit([0, 1, 2].map((i) => light[i] - p[i])) : l),
  };
}

/**
 * A point of the sphere in eye coordinates to the picture's pixels: P, the perspective divide, and the
 * viewport, with y from the top.
 * @param {Scene} scene
 * @param {number[]} p
 * @returns {Pixel}
 */
function toPixel(scene, p) {
  const m = scene.projection;
  const x = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12];
  const y = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
  const w = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
  const [width, height] = scene.viewport;
  return { x: (x / w + 1) / 2 * width, y: (1 - y / w) / 2 * height };
}

/**
 * The maximum of ĥ·n̂ over the visible sphere, v̂ = normalize(−p) (the eye at the origin): a grid over
 * the sphere seen from the eye (n̂ = normalize(â + x·x̂ + y·ŷ), â toward the eye), then a pattern search
 * that halves its step down to 1e-10.
 * @param {Scene} scene
 * @returns {{p: number[], n: number[], h: number[], v: number[], value: number}}
 */
function highlightMaximum(scene) {
  const { centre, radius, toLight } = sphereOf(scene);
  const toEye = unit(centre.map((x) => -x));
  // Two directions across â: x̂ and ŷ of the eye made perpendicular to â.
  /** @param {number[]} axis */
  const across = (axis) => unit(axis.map((x, i) => x - dot(axis, toEye) * toEye[i]));
  const e1 = across(Math.abs(toEye[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]);
  const e2 = vec3.cross([0, 0, 0], toEye, e1);
  /** @param {number} x @param {number} y */
  const at = (x, y) => {
    const n = unit([0, 1, 2].map((i) => toEye[i] + x * e1[i] + y * e2[i]));
    const p = n.map((c, i) => centre[i] + radius * c);
    const v = unit(p.map((c) => -c));
    const l = toLight(p);
    const h = unit(l.map((c, i) => c + v[i]));
    // Only the side facing the eye: (eye − p)·n̂ > 0.
    return { p, n, h, v, value: dot(v, n) > 0 ? dot(h, n) : -2 };
  };
  let best = { x: 0, y: 0, ...at(0, 0) };
  const limit = Math.sqrt(dot(centre, centre) / (radius * radius) - 1); // tan of the limb's angle from â
  for (let x = -limit; x <= limit; x += limit / 40) {
    for (let y = -limit; y <= limit; y += limit / 40) {
      const point = at(x, y);
      if (point.value > best.value) best = { x, y, ...point };
    }
  }
  for (let step = limit / 40; step > 1e-10;) {
    let moved = false;
    for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
      const point = at(best.x + dx * step, best.y + dy * step);
      if (point.value > best.value) {
        best = { x: best.x + dx * step, y: best.y + dy * step, ...point };
        moved = true;
      }
    }
    if (!moved) step /= 2;
  }
  const { p, n, h, v, value } = best;
  return { p, n, h, v, value };
}

/**
 * The sphere's outline: the sphere is centred on the view axis (the camera looks at it), so it is a
 * circle about the projected centre, of radius P₁₁·tan(asin(r/d))·height/2.
 * @param {Scene} scene
 */
function discOf(scene) {
  const { centre, radius } = sphereOf(scene);
  const d = Math.hypot(centre[0], centre[1], centre[2]);
  const middle = toPixel(scene, centre);
  return { x: middle.x, y: middle.y, r: scene.projection[5] * (radius / Math.sqrt(d * d - radius * radius)) * scene.viewport[1] / 2 };
}

/** @type {(a: {x: number, y: number}, b: {x: number, y: number}) => number} */
const distance = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);

/**
 * Where the highlight of a scene's sphere is, and the points a common mistake lands on: the key a click
 * on its picture is judged with. Practice's exercises and the tour's prediction (src/practice/predict.js)
 * build theirs from their own scenes with it.
 * @param {Scene} scene one sphere, scaled uniformly, centred on the view axis; its first light shines on it
 * @param {number} radius a click this close to the maximum is right, in the scene's pixels
 * @returns {{key: HighlightKey, top: ReturnType<typeof highlightMaximum>, visible: boolean}} visible:
 *   whether the diffuse maximum (n̂ = l̂) is on the side that faces the eye
 */
export function highlightKeyOf(scene, radius) {
  const top = highlightMaximum(scene);
  const max = toPixel(scene, top.p);
  const { centre, radius: r, l } = sphereOf(scene);
  const diffusePoint = l.map((x, i) => centre[i] + r * x);
  // n̂ = l̂ must be on the visible side for the point facing the light to be the diffuse maximum.
  const visible = dot(unit(diffusePoint.map((x) => -x)), l) > 0.05;
  const diffuse = toPixel(scene, diffusePoint);
  const disc = discOf(scene);
  const mirrors = [
    { kind: /** @type {const} */ ('centre'), x: 2 * disc.x - max.x, y: 2 * disc.y - max.y },
    { kind: /** @type {const} */ ('left-right'), x: 2 * disc.x - max.x, y: max.y },
    { kind: /** @type {const} */ ('up-down'), x: max.x, y: 2 * disc.y - max.y },
  ].filter((m) => distance(m, max) >= radius + CLEARANCE && distance(m, diffuse) >= radius + CLEARANCE);
  return { top, visible, key: { max, diffuse, mirrors, disc, radius } };
}

/**
 * The picture of a draw: the lecture's sphere lit by one directional light toward l (world = eye
 * directions, the camera not turned), with the specular term on or off.
 * @param {number[]} l
 * @param {number} shininess
 * @param {number} cameraDistance
 * @param {boolean} specular
 * @returns {PictureSpec|null} null if validate() changed anything (never, for the drawn numbers)
 */
function pictureOf(l, shininess, cameraDistance, specular) {
  const { state, messages } = validate({
    mesh: { kind: 'sphere' },
    camera: { yaw: 0, pitch: 0, distance: cameraDistance },
    lights: [{ enabled: true, type: 'directional', position: l }],
    material: { shininess },
    terms: { ambient: true, diffuse: true, specular },
  }, presetState('lecture'));
  if (messages.length > 0) return null;
  return { state, size: SIZE, normals: 'correct', output: 'shaded' };
}

/**
 * Where the light is, in words (eye coordinates: +x right, +y up, +z toward the viewer).
 * @param {number[]} l
 */
function whereIs(l) {
  const vertical = l[1] > 0.15 ? 'above' : l[1] < -0.15 ? 'below' : 'none';
  const horizontal = l[0] > 0.15 ? 'right' : l[0] < -0.15 ? 'left' : 'none';
  return t('practice-highlight-where', { vertical, horizontal });
}

/**
 * Which way `to` lies from `from` on the picture, in words.
 * @param {Pixel} from
 * @param {Pixel} to
 */
function whichWay(from, to) {
  const dx = to.x - from.x, dy = to.y - from.y;
  const vertical = Math.abs(dy) > 0.4 * Math.abs(dx) ? (dy < 0 ? 'up' : 'down') : 'none';
  const horizontal = Math.abs(dx) > 0.4 * Math.abs(dy) ? (dx > 0 ? 'right' : 'left') : 'none';
  return t('practice-highlight-way', { vertical, horizontal });
}

/** @param {number} x */
const px = (x) => String(Math.round(x));
/** @param {string} t */
const text = (t) => ({ type: /** @type {const} */ ('text'), text: t });
/** @param {number[]} v */
const vectorText = (v) => `(${numberList(v.map((x) => decimal(x, 3)))})`;

/**
 * The exercise for one draw, or null if it is not well posed: the maximum must be well inside the
 * disc, and the diffuse maximum well outside the radius.
 * @param {number} seed
 * @param {number[]} l the direction toward the light, eye (= world) coordinates
 * @param {number} shininess
 * @param {number} cameraDistance
 * @returns {Exercise|null}
 */
function exerciseOf(seed, l, shininess, cameraDistance) {
  const picture = pictureOf(l, shininess, cameraDistance, false);
  const lit = pictureOf(l, shininess, cameraDistance, true);
  if (!picture || !lit) return null;
  const scene = pictureScene(picture);
  const { top, visible, key } = highlightKeyOf(scene, HIGHLIGHT_RADIUS);
  const { max, diffuse, disc } = key;
  const { l: lEye } = sphereOf(scene);
  if (!visible) return null;
  if (distance(max, disc) > 0.8 * disc.r || distance(max, diffuse) < HIGHLIGHT_RADIUS + CLEARANCE) return null;

  const where = whereIs(l);
  const hOrtho = unit([lEye[0], lEye[1], lEye[2] + 1]);
  return {
    kind: 'highlight',
    seed,
    title: t('practice-highlight-title'),
    practises: t('practice-highlight-practises'),
    prompt: [
      text(t('practice-highlight-prompt', { where, light: vectorText(lEye), distance: decimal(cameraDistance), shininess: String(shininess) })),
      text(t('practice-highlight-prompt-click')),
    ],
    form: { type: 'point', label: t('practice-highlight-form'), picture },
    hints: [
      t('practice-highlight-hint-1'),
      t('practice-highlight-hint-2'),
      t('practice-highlight-hint-3', { half: vectorText(hOrtho), way: whichWay(disc, max), share: decimal(distance(max, disc) / disc.r, 1) }),
    ],
    solution: [
      {
        type: 'picture',
        label: t('practice-highlight-solution-picture'),
        picture: { ...lit, marks: [{ x: max.x, y: max.y, label: t('practice-highlight-solution-mark') }] },
      },
      text(t('practice-highlight-solution-maximum', {
        p: vectorText(top.p), n: vectorText(top.n), v: vectorText(top.v), h: vectorText(top.h),
        value: decimal(top.value, 6), x: px(max.x), y: px(max.y),
      })),
      text(t('practice-highlight-solution-diffuse', {
        x: px(diffuse.x), y: px(diffuse.y), distance: px(distance(max, diffuse)), centreX: px(disc.x), centreY: px(disc.y),
      })),
    ],
    key,
  };
}

/**
 * @param {number} seed
 * @returns {Exercise}
 */
function generate(seed) {
  const random = createRandom(seed);
  for (let attempt = 0; attempt < ATTEMPTS; attempt++) {
    const exercise = exerciseOf(seed, random.pick(DIRECTIONS), random.pick(SHININESS), random.pick(DISTANCES));
    if (exercise) return exercise;
  }
  return highlightFallback(seed);
}

/**
 * The fixed exercise generate() falls back on (exported for the tests): the light up and to the right.
 * @param {number} seed
 * @returns {Exercise}
 */
export function highlightFallback(seed) {
  const exercise = exerciseOf(seed, [0.6, 0.48, 0.64], 64, 4);
  if (!exercise) throw new Error('highlight: the fallback draw is not well posed');
  return exercise;
}

/** What a damaged exercise's verdict says (never reached with an exercise from generate()). */
const DAMAGED = { get message() { return t('practice-highlight-damaged'); }, get error() { return t('practice-damaged-open-again'); } };

/**
 * @param {HighlightKey} key
 * @param {any} answer
 * @returns {Verdict}
 */
function checkPoint(key, answer) {
  if (answer === null || typeof answer !== 'object' || answer.type !== 'point') {
    const error = t('practice-highlight-click');
    return { right: false, message: error, errors: [error] };
  }
  const errors = ['x', 'y'].filter((c) => typeof answer[c] !== 'number' || !Number.isFinite(answer[c]))
    .map((c) => t('practice-highlight-click-not-a-number', {
      coordinate: c, given: answer[c] === undefined ? 'missing' : String(answer[c]).slice(0, 24),
    }));
  if (errors.length > 0) return { right: false, message: errors[0], errors };
  const click = { x: answer.x, y: answer.y };
  const { max, diffuse, mirrors, disc, radius } = key;
  const away = distance(click, max);
  const within = t('practice-highlight-within', { radius: decimal(radius, 1), share: key.radiusWords ?? t('practice-highlight-share') });
  if (distance(click, disc) > disc.r + 1) {
    return { right: false, message: t('practice-highlight-off-sphere', { away: px(away) }) };
  }
  if (away <= radius) {
    return { right: true, message: t('practice-highlight-right', { away: px(away), x: px(max.x), y: px(max.y), within }) };
  }
  const far = t('practice-highlight-far', { away: px(away), within });
  if (distance(click, diffuse) <= radius) {
    return { right: false, message: `${far} ${t('practice-highlight-diffuse')}` };
  }
  const mirror = mirrors.find((m) => distance(click, m) <= radius);
  if (mirror) {
    return { right: false, message: `${far} ${t('practice-highlight-mirror', { mirror: mirror.kind })}` };
  }
  return { right: false, message: `${far} ${t('practice-highlight-way-off', { way: whichWay(click, max) })}` };
}

/** @type {import('./exercise.js').ExerciseKind} */
export const highlightKind = {
  id: 'highlight',
  get title() { return t('practice-highlight-title'); },
  generate,
  check: guardedCheck(checkPoint, DAMAGED),
};
