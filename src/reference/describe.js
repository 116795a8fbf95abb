// What a description of the picture states, as plain data (ids and numbers, no words): the object, how
// it is turned and stretched, where it is lit and where it is dark, where the highlight is and how big,
// where the normal error is largest, and for a split view each half apart. The facts about the picture
// come from a small float64 picture drawn with the reference pipeline's own stages (pipeline.js), so
// they say what the page draws; the words are src/ui/describe-text.js'. DOM-free.
import { SceneBuilder } from '../scene/scene.js';
import { lightFactors, surfaceVectors } from '../lighting/equation.js';
import { angleDegrees } from '../lighting/normal-error.js';
import {
  CORRECT_NORMAL, NORMAL, POSITION, VARYINGS, covers, depthAt, drawCalls, forEachTriangle, fragmentShader, frameOf,
  interpolate, nearer, vertexStage,
} from './pipeline.js';

/**
 * @typedef {import('../scene/state.js').State} State
 * @typedef {import('../scene/scene.js').Scene} Scene
 *
 * A place: on the picture's 3×3 grid (the highlight, the error, the object), or a side of the object
 * seen from its middle (the lit and the dark side).
 * @typedef {'upper-left'|'top'|'upper-right'|'left'|'center'|'right'|'lower-left'|'bottom'|'lower-right'} Place
 *
 * @typedef {{axis: 'x'|'y'|'z', degrees: number}} Turn
 * @typedef {{axis: 'x'|'y'|'z', factor: number}} AxisScale
 *
 * How the object is placed, from the state's transform (the sliders' own numbers).
 * @typedef {object} ShapeFacts
 * @property {string} mesh the mesh kind (MESH_KINDS, or 'file')
 * @property {'single'|'arm'} scene
 * @property {{base: number, elbow: number}|null} arm the arm scene's angles, degrees
 * @property {Turn[]} turns rotate R, in the order applied (x, then y, then z)
 * @property {Turn[]} preTurns R₂, applied before the scale
 * @property {AxisScale[]} stretched axes whose |scale| > 1 (a non-uniform scale)
 * @property {AxisScale[]} squashed axes whose 0 < |scale| < 1 (a non-uniform scale)
 * @property {('x'|'y'|'z')[]} flattened axes whose scale is 0
 * @property {number|null} uniform the one |scale| of a uniform scale other than 1
 * @property {boolean} mirrored det S < 0: an odd number of negative scales
 * @property {boolean} moved translate T is not 0
 *
 * The lit and the dark side, for the lights that add diffuse light.
 * @typedef {object} LightFacts
 * @property {'flat'|'shaded'} kind 'flat': no light adds diffuse light (the terms, the colours), one colour
 * @property {number[]} lights the scene's light indices (enabled lights, scene.lights) that add diffuse light
 * @property {Place|null} lit where the diffuse light is brightest, as a side of the object
 * @property {'none'|'all'|'side'|'scattered'} dark 'none': no part faces away from every light; 'all':
 *   every part does; 'side': one side does (darkPlace); 'scattered': dark parts in several places
 * @property {Place|null} darkPlace the dark side, for dark = 'side'
 * @property {number} darkFraction of the object's pixels, those where l̂·n̂ ≤ 0 for every such light
 *
 * @typedef {object} HighlightFacts
 * @property {'none'|'spot'|'sheen'} size
 * @property {Place|null} place the brightest specular pixel's cell of the picture's 3×3 grid
 * @property {Place|null} side where that pixel is on the object, seen from the object's middle
 * @property {Place[]} others the cells of other highlights nearly as bright (RIVAL), brightest first: two
 *   lights, or a torus' inner and outer side, make two highlights a reader cannot rank
 * @property {[number, number]|null} pixel that pixel, [x, y] from the top left of the small picture
 * @property {number} peak its specular colour, r + g + b, clamped as drawn (0 to 3)
 * @property {number} fraction of the object's pixels, those at least half as bright as the peak
 *
 * @typedef {object} ErrorFacts
 * @property {number} maxDegrees the largest angle between the normal used and the correct one
 * @property {Place|null} place the cell of the grid where it is (null when it is under ERROR_NONE)
 * @property {[number, number]|null} pixel
 *
 * One view (the whole picture, or one half of a split).
 * @typedef {object} PictureFacts
 * @property {'shaded'|'normal-error'} output
 * @property {'fragment'|'vertex'} shading
 * @property {boolean} visible whether any of the objects covers a pixel
 * @property {Place|null} objectPlace the cell of the grid holding the object's middle
 * @property {number} coverage of the picture's pixels, those the objects cover
 * @property {LightFacts|null} light (null in the error view and when nothing is visible)
 * @property {HighlightFacts|null} highlight (null in the error view and when nothing is visible)
 * @property {ErrorFacts|null} error the error view's (null otherwise)
 * @property {[number, number]} size the small picture's width and height
 *
 * @typedef {object} Facts
 * @property {ShapeFacts} shape
 * @property {{yaw: number, pitch: number, distance: number}} camera
 * @property {State['view']['split']} split
 * @property {PictureFacts|null} picture the single view's (null when split)
 * @property {{side: 'left'|'right', label: string|null, picture: PictureFacts}[]} halves the split's, left first;
 *   label: what the half's label on the picture says, null while it is hidden
 */

/** The small picture's side in pixels: the facts' resolution (a ninth of it is a grid cell's third). */
export const DESCRIBE_SIZE = 48;
/** A highlight dimmer than this (r + g + b of its brightest pixel, 0 to 3) is not seen: about 5 of 255 a channel. */
export const HIGHLIGHT_NONE = 0.06;
/** A highlight whose half-bright pixels are under this share of the object is a spot; above it, a sheen. */
export const HIGHLIGHT_SPOT = 0.06;
/** Another highlight at least this share of the brightest one's peak is named beside it. */
export const RIVAL = 0.75;
/** Two pixels closer than this (in pixels of the small picture) are in the same highlight. */
const SAME_HIGHLIGHT = 3;
/** Under this share of the object, the dark (or the lit) part is not mentioned. */
export const DARK_NONE = 0.02;
/** The side said to be dark must be at least this dark at its far end; else the dark parts are scattered. */
export const DARK_SIDE = 0.65;
/**
 * The far end of the object in a direction: this share of its pixels, the farthest that way, or half the
 * dark share if that is less (a thin dark crescent is all of its side's far end).
 */
export const FAR_END = 0.1;
/** A normal error under this many degrees is none. */
export const ERROR_NONE = 0.5;
/**
 * An object covering fewer pixels than this is drawn again larger (up to MAX_ZOOM times the size), so a
 * highlight's size and a dark side are judged from enough pixels.
 */
export const MIN_PIXELS = 400;
const MAX_ZOOM = 3;
/** A side closer than this share of the object's radius to its middle is the middle. */
const MIDDLE = 0.25;

const AXES = /** @type {const} */ (['x', 'y', 'z']);
const GRID = /** @type {const} */ ([['upper-left', 'top', 'upper-right'], ['left', 'center', 'right'], ['lower-left', 'bottom', 'lower-right']]);
/** The eight sides, counter-clockwise from the right, for angles measured with y up. */
const SIDES = /** @type {const} */ (['right', 'upper-right', 'top', 'upper-left', 'left', 'lower-left', 'bottom', 'lower-right']);

/**
 * The cell of a 3×3 grid over a width × height picture that holds pixel (x, y) (from the top left).
 * @param {number} x
 * @param {number} y
 * @param {number} width
 * @param {number} height
 * @returns {Place}
 */
export function gridPlace(x, y, width, height) {
  const col = Math.min(2, Math.max(0, Math.floor((3 * (x + 0.5)) / width)));
  const row = Math.min(2, Math.max(0, Math.floor((3 * (y + 0.5)) / height)));
  return GRID[row][col];
}

/**
 * The side a direction points to, in picture coordinates (x right, y down).
 * @param {number} dx
 * @param {number} dy
 * @returns {Place}
 */
export function sideOf(dx, dy) {
  const angle = Math.atan2(-dy, dx); // y up, as a student reads "upper"
  const sector = Math.round(angle / (Math.PI / 4));
  return SIDES[(sector + 8) % 8];
}

/**
 * A side's unit direction in picture coordinates (x right, y down); [0, 0] for the middle.
 * @param {Place} place
 * @returns {[number, number]}
 */
export function sideDirection(place) {
  const k = SIDES.indexOf(/** @type {typeof SIDES[number]} */ (place));
  if (k < 0) return [0, 0];
  const angle = (k * Math.PI) / 4;
  return [Math.cos(angle), -Math.sin(angle)];
}

/**
 * The state's placement of the object in words' terms.
 * @param {State} state
 * @returns {ShapeFacts}
 */
export function shapeFacts(state) {
  const { translate, rotate, scale, preRotate } = state.transform;
  /** @param {number[]} angles @returns {Turn[]} */
  const turns = (angles) => AXES.flatMap((axis, i) => (angles[i] !== 0 ? [{ axis, degrees: angles[i] }] : []));
  const sizes = scale.map(Math.abs);
  const uniform = sizes.every((s) => s === sizes[0]) && sizes[0] !== 0;
  return {
    mesh: state.mesh.kind,
    scene: state.scene,
    arm: state.scene === 'arm' ? { ...state.arm } : null,
    turns: turns(rotate),
    preTurns: turns(preRotate),
    stretched: uniform ? [] : AXES.flatMap((axis, i) => (sizes[i] > 1 ? [{ axis, factor: sizes[i] }] : [])),
    squashed: uniform ? [] : AXES.flatMap((axis, i) => (sizes[i] > 0 && sizes[i] < 1 ? [{ axis, factor: sizes[i] }] : [])),
    flattened: AXES.filter((_, i) => scale[i] === 0),
    uniform: uniform && sizes[0] !== 1 ? sizes[0] : null,
    mirrored: scale[0] * scale[1] * scale[2] < 0,
    moved: translate.some((v) => v !== 0),
  };
}

/**
 * What one single-view scene shows, pixel by pixel: which pixels an object covers, the diffuse light
 * there (Σ max(l̂·n̂, 0)·weight over the lights that add some), whether every one of those lights has
 * l̂·n̂ ≤ 0, the specular colour as drawn (r + g + b, per fragment or Gouraud as the scene shades) and
 * the normal's error in degrees. The depth test keeps the nearest fragment, as renderReference does.
 * @param {Scene} scene a single-view scene (no halves)
 * @param {number[]} lightIndices the lights of scene.lights to weigh
 * @param {number[]} weights each one's diffuse weight (l_d·m_d, summed over the channels)
 */
export function samplePicture(scene, lightIndices, weights) {
  const frame = frameOf(scene, undefined, [0, 0]);
  const { width, height } = frame;
  const count = width * height;
  const covered = new Uint8Array(count);
  const diffuse = new Float64Array(count);
  const dark = new Uint8Array(count);
  const specular = new Float64Array(count);
  const error = new Float64Array(count);
  const depth = new Float64Array(count).fill(1);
  // The specular term alone, drawn as the scene draws it: Gouraud shading lights only the vertices.
  const specularScene = {
    ...scene,
    terms: { ambient: false, diffuse: false, specular: scene.terms.specular },
    view: { ...scene.view, output: /** @type {const} */ ('shaded') },
  };
  const attr = new Float64Array(VARYINGS);
  const shadeSpecular = fragmentShader(specularScene, attr);
  const color = [0, 0, 0];
  const w = new Float64Array(3);
  for (const draw of drawCalls(scene)) {
    forEachTriangle(draw, vertexStage(specularScene, draw, frame), frame, (tri) => {
      for (let py = tri.minY; py <= tri.maxY; py++) {
        for (let px = tri.minX; px <= tri.maxX; px++) {
          if (!covers(tri, px + 0.5, py + 0.5, w)) continue;
          const z = depthAt(tri, w);
          const pixel = (height - 1 - py) * width + px;
          if (!nearer(z, depth[pixel])) continue;
          depth[pixel] = z;
          interpolate(attr, tri, w);
          const { p, n, v } = surfaceVectors(attr.subarray(POSITION, POSITION + 3), attr.subarray(NORMAL, NORMAL + 3));
          let lit = 0, facing = false;
          scene.lights.forEach((light, i) => {
            const k = lightIndices.indexOf(i);
            if (k < 0) return;
            const { ln } = lightFactors(light, p, n, v, scene.material.shininess, scene.specularModel);
            if (ln > 0) { facing = true; lit += ln * weights[k]; }
          });
          shadeSpecular(color);
          covered[pixel] = 1;
          diffuse[pixel] = lit;
          dark[pixel] = facing ? 0 : 1;
          specular[pixel] = color[0] + color[1] + color[2];
          error[pixel] = angleDegrees(attr.subarray(NORMAL, NORMAL + 3), attr.subarray(CORRECT_NORMAL, CORRECT_NORMAL + 3));
        }
      }
    });
  }
  return { width, height, covered, diffuse, dark, specular, error };
}

/**
 * The lights of a scene that add diffuse light, with their weights (l_d·m_d summed over r, g, b).
 * @param {Scene} scene
 * @returns {{indices: number[], weights: number[]}}
 */
export function diffuseLights(scene) {
  /** @type {number[]} */
  const indices = [];
  /** @type {number[]} */
  const weights = [];
  if (!scene.terms.diffuse) return { indices, weights };
  scene.lights.forEach((light, i) => {
    const weight = light.diffuse.reduce((sum, c, k) => sum + c * scene.material.diffuse[k], 0);
    if (weight > 0) { indices.push(i); weights.push(weight); }
  });
  return { indices, weights };
}

/**
 * The pixel of a picture with the largest value, among ties the one nearest the ties' middle (a clamped
 * highlight is a patch of equal pixels: its middle is where it is).
 * @param {Float64Array} values
 * @param {Uint8Array} covered
 * @param {number} width
 * @returns {{index: number, value: number}} index -1 where nothing is covered
 */
function brightest(values, covered, width) {
  let max = -Infinity;
  for (let i = 0; i < values.length; i++) if (covered[i] && values[i] > max) max = values[i];
  if (max === -Infinity) return { index: -1, value: 0 };
  const tied = [];
  for (let i = 0; i < values.length; i++) if (covered[i] && values[i] >= max - 1e-9) tied.push(i);
  const mx = tied.reduce((s, i) => s + (i % width), 0) / tied.length;
  const my = tied.reduce((s, i) => s + Math.floor(i / width), 0) / tied.length;
  let best = tied[0], bestDistance = Infinity;
  for (const i of tied) {
    const d = (i % width - mx) ** 2 + (Math.floor(i / width) - my) ** 2;
    if (d < bestDistance) { best = i; bestDistance = d; }
  }
  return { index: best, value: max };
}

/**
 * The facts of one view, from its scene at the describing size, or larger for a small object.
 * @param {(zoom: number) => Scene} sceneAt the view's single-view scene at zoom times the size
 * @returns {PictureFacts}
 */
export function viewFacts(sceneAt) {
  const facts = pictureFacts(sceneAt(1));
  const pixels = facts.coverage * facts.size[0] * facts.size[1];
  if (!facts.visible || pixels >= MIN_PIXELS) return facts;
  return pictureFacts(sceneAt(Math.min(MAX_ZOOM, Math.ceil(Math.sqrt(MIN_PIXELS / pixels)))));
}

/**
 * The facts of one single-view scene.
 * @param {Scene} scene
 * @returns {PictureFacts}
 */
export function pictureFacts(scene) {
  const output = scene.view.output;
  const { indices, weights } = diffuseLights(scene);
  const s = samplePicture(scene, indices, weights);
  const { width, height, covered } = s;
  /** @type {PictureFacts} */
  const facts = {
    output, shading: scene.shading, visible: false, objectPlace: null, coverage: 0,
    light: null, highlight: null, error: null, size: [width, height],
  };
  let n = 0, sx = 0, sy = 0;
  for (let i = 0; i < covered.length; i++) {
    if (!covered[i]) continue;
    n++; sx += i % width; sy += Math.floor(i / width);
  }
  if (n === 0) return facts;
  const cx = sx / n, cy = sy / n;
  facts.visible = true;
  facts.coverage = n / (width * height);
  facts.objectPlace = gridPlace(cx, cy, width, height);

  if (output === 'normal-error') {
    const { index, value } = brightest(s.error, covered, width);
    const none = value < ERROR_NONE;
    facts.error = {
      maxDegrees: value,
      place: none ? null : gridPlace(index % width, Math.floor(index / width), width, height),
      pixel: none ? null : [index % width, Math.floor(index / width)],
    };
    return facts;
  }
  facts.light = lightFacts(s, indices, n, cx, cy);
  facts.highlight = highlightFacts(s, n, cx, cy);
  return facts;
}

/**
 * @param {ReturnType<typeof samplePicture>} s
 * @param {number[]} indices
 * @param {number} n covered pixels
 * @param {number} cx the object's middle
 * @param {number} cy
 * @returns {LightFacts}
 */
function lightFacts(s, indices, n, cx, cy) {
  const { width, covered, dark } = s;
  if (indices.length === 0) return { kind: 'flat', lights: [], lit: null, dark: 'none', darkPlace: null, darkFraction: 0 };
  const radius = Math.sqrt(n / Math.PI);
  let darkCount = 0, dx = 0, dy = 0;
  for (let i = 0; i < covered.length; i++) {
    if (!covered[i] || !dark[i]) continue;
    darkCount++; dx += i % width - cx; dy += Math.floor(i / width) - cy;
  }
  const darkFraction = darkCount / n;
  const { index } = brightest(s.diffuse, covered, width);
  const lx = index % width - cx, ly = Math.floor(index / width) - cy;
  const lit = darkFraction > 1 - DARK_NONE ? null : Math.hypot(lx, ly) < MIDDLE * radius ? 'center' : sideOf(lx, ly);
  /** @type {LightFacts} */
  const facts = { kind: 'shaded', lights: indices, lit, dark: 'none', darkPlace: null, darkFraction };
  if (darkFraction < DARK_NONE) return facts;
  if (darkFraction > 1 - DARK_NONE) return { ...facts, dark: 'all' };
  const place = sideOf(dx, dy);
  const farEnd = farEndDarkness(s, cx, cy, sideDirection(place), Math.min(FAR_END, darkFraction / 2));
  const coherent = Math.hypot(dx, dy) / darkCount > MIDDLE * radius && farEnd >= DARK_SIDE;
  return coherent ? { ...facts, dark: 'side', darkPlace: place } : { ...facts, dark: 'scattered' };
}

/**
 * The share of dark pixels among the object's pixels farthest in a direction.
 * @param {{width: number, covered: Uint8Array, dark: Uint8Array}} s
 * @param {number} cx the object's middle
 * @param {number} cy
 * @param {[number, number]} direction
 * @param {number} share how many of the object's pixels are its far end
 */
export function farEndDarkness({ width, covered, dark }, cx, cy, [ux, uy], share) {
  const along = [];
  for (let i = 0; i < covered.length; i++) {
    if (covered[i]) along.push({ d: (i % width - cx) * ux + (Math.floor(i / width) - cy) * uy, dark: dark[i] });
  }
  along.sort((a, b) => b.d - a.d);
  const far = along.slice(0, Math.max(1, Math.round(share * along.length)));
  return far.reduce((sum, p) => sum + p.dark, 0) / far.length;
}

/**
 * @param {ReturnType<typeof samplePicture>} s
 * @param {number} n covered pixels
 * @param {number} cx the object's middle
 * @param {number} cy
 * @returns {HighlightFacts}
 */
function highlightFacts(s, n, cx, cy) {
  const { width, height, covered, specular } = s;
  const { index, value } = brightest(specular, covered, width);
  if (value < HIGHLIGHT_NONE) return { size: 'none', place: null, side: null, others: [], pixel: null, peak: value, fraction: 0 };
  let bright = 0;
  for (let i = 0; i < specular.length; i++) if (covered[i] && specular[i] >= 0.5 * value) bright++;
  const x = index % width, y = Math.floor(index / width);
  const place = gridPlace(x, y, width, height);
  /** @type {Place[]} */
  const others = [];
  for (const i of localPeaks(specular, covered, width, height)) {
    if (i === index || specular[i] < RIVAL * value) continue;
    const other = gridPlace(i % width, Math.floor(i / width), width, height);
    if (other !== place && !others.includes(other)) others.push(other);
  }
  return {
    size: bright / n < HIGHLIGHT_SPOT ? 'spot' : 'sheen',
    place,
    side: Math.hypot(x - cx, y - cy) < MIDDLE * Math.sqrt(n / Math.PI) ? 'center' : sideOf(x - cx, y - cy),
    others,
    pixel: [x, y],
    peak: value,
    fraction: bright / n,
  };
}

/**
 * The pixels brighter than every other within SAME_HIGHLIGHT of them (the first of equals), brightest first.
 * @param {Float64Array} values
 * @param {Uint8Array} covered
 * @param {number} width
 * @param {number} height
 * @returns {number[]}
 */
function localPeaks(values, covered, width, height) {
  const peaks = [];
  const r = SAME_HIGHLIGHT;
  for (let i = 0; i < values.length; i++) {
    if (!covered[i] || values[i] <= 0) continue;
    const x = i % width, y = Math.floor(i / width);
    let peak = true;
    for (let v = Math.max(0, y - r); v <= Math.min(height - 1, y + r) && peak; v++) {
      for (let u = Math.max(0, x - r); u <= Math.min(width - 1, x + r); u++) {
        const j = v * width + u;
        if (covered[j] && (values[j] > values[i] || (values[j] === values[i] && j < i))) { peak = false; break; }
      }
    }
    if (peak) peaks.push(i);
  }
  return peaks.sort((a, b) => values[b] - values[a]);
}

/**
 * Everything a description of the picture says, for a valid state: the object's placement from the
 * state, the rest from a size × size float64 picture of it (split: each half of a 2·size square, so a
 * half keeps the page's tall shape at size columns).
 * @param {State} state a valid state
 * @param {{size?: number, builder?: SceneBuilder, labels?: [string, string]|null}} [options] builder: reused
 *   between calls (its caches); labels: the split's labels as the picture shows them, when they may differ
 *   from the state's (a prediction hides them): a half whose label is not its own is described unnamed
 * @returns {Facts}
 */
export function describePicture(state, { size = DESCRIBE_SIZE, builder = new SceneBuilder(), labels } = {}) {
  const split = state.view.split;
  /** @param {number} zoom */
  const build = (zoom) => {
    const side = Math.round(zoom * size) * (split === 'none' ? 1 : 2);
    return builder.build(state, [side, side]);
  };
  const scene = build(1);
  return {
    shape: shapeFacts(state),
    camera: { ...state.camera },
    split,
    picture: scene.halves ? null : viewFacts(build),
    halves: (scene.halves ?? []).map((half, i) => ({
      side: half.side,
      label: labels === undefined || labels?.[i] === half.label ? half.label : null,
      picture: viewFacts((zoom) => /** @type {import('../scene/scene.js').SceneHalf[]} */ (build(zoom).halves)[i].scene),
    })),
  };
}
