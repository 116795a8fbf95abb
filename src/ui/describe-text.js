// The picture's description in words: the facts of src/reference/describe.js as whole sentences, each a
// message looked up by its id through a translator t(id, args). The English messages are here, in one
// place, in Project Fluent's syntax ({ $place } arguments, select expressions with a default variant
// marked *), so that a Fluent bundle per language can take the translator's place; every sentence is one
// message with its variants inside it, never pieced together from translated fragments. DOM-free.

/**
 * @typedef {import('../reference/describe.js').Facts} Facts
 * @typedef {import('../reference/describe.js').PictureFacts} PictureFacts
 * @typedef {import('../reference/describe.js').Place} Place
 * @typedef {Record<string, string|number>} Args
 * @typedef {(id: string, args?: Args) => string} Translate
 */

/** The English messages, id → Fluent pattern. */
export const MESSAGES = {
  'describe-object': `The picture shows { $mesh ->
    [sphere] a sphere
    [cube] a cube
    [torus] a torus, a ring
    [letter-f] the letter F
    [teapot] a teapot
   *[other] the model from your file
}.`,
  'describe-arm': 'The picture shows a flat base with an arm on a joint, turned { $base }° on the base and bent { $elbow }° at the joint.',
  'describe-object-place': `It sits { $place ->
    [upper-left] in the upper left
    [top] at the top
    [upper-right] in the upper right
    [left] on the left
    [right] on the right
    [lower-left] in the lower left
    [bottom] at the bottom
    [lower-right] in the lower right
   *[center] in the middle
} of the picture.`,
  'describe-turned': 'It is turned { $degrees }° about its { $axis } axis.',
  'describe-pre-turned': 'Before it is scaled, it is turned { $degrees }° about its { $axis } axis.',
  'describe-stretched': 'It is stretched to { $factor } times its length along { $axis }.',
  'describe-squashed': 'It is squashed to { $factor } of its length along { $axis }.',
  'describe-flattened': 'It is flattened along { $axis }: a scale of 0 makes it flat.',
  'describe-uniform': 'It is scaled to { $factor } times its size in every direction.',
  'describe-mirrored': 'It is mirrored: an odd number of its scales are negative, so it reads backwards.',
  'describe-camera-yaw': `The camera has orbited { $degrees }° to the { $side ->
    [left] left
   *[right] right
}.`,
  'describe-camera-pitch': `The camera looks from { $degrees }° { $side ->
    [below] below
   *[above] above
}.`,
  'describe-nothing': 'Nothing of the object is in sight.',
  'describe-failed': 'The picture could not be described.',
  'describe-half': `{ $side ->
    [left] The left half
   *[right] The right half
} shows { $label }.`,
  'describe-flat': 'No light adds diffuse light, so the object has one flat colour.',
  'describe-lit': `It is brightest { $place ->
    [upper-left] toward the upper left
    [top] toward the top
    [upper-right] toward the upper right
    [left] toward the left
    [right] toward the right
    [lower-left] toward the lower left
    [bottom] toward the bottom
    [lower-right] toward the lower right
   *[center] in the middle
}.`,
  'describe-dark-side': `Its { $place ->
    [upper-left] upper left
    [top] top
    [upper-right] upper right
    [left] left
    [right] right
    [lower-left] lower left
    [bottom] bottom
   *[lower-right] lower right
} side faces away from the light and is dark.`,
  'describe-dark-none': 'No part of it faces away from the light: it is lit all over.',
  'describe-dark-all': 'It faces away from every light: only the ambient term lights it.',
  'describe-dark-scattered': 'The parts that face away from the light are dark, in several places.',
  'describe-highlight': `The highlight is { $size ->
    [spot] a small bright spot
   *[sheen] a broad sheen
} { $side ->
    [upper-left] toward its upper left
    [top] toward its top
    [upper-right] toward its upper right
    [left] toward its left
    [right] toward its right
    [lower-left] toward its lower left
    [bottom] toward its bottom
    [lower-right] toward its lower right
   *[center] in its middle
}, { $place ->
    [upper-left] in the upper left
    [top] at the top
    [upper-right] in the upper right
    [left] on the left
    [right] on the right
    [lower-left] in the lower left
    [bottom] at the bottom
    [lower-right] in the lower right
   *[center] in the middle
} of the picture.`,
  'describe-highlight-two': `There are two highlights, about as bright, { $place ->
    [upper-left] in the upper left
    [top] at the top
    [upper-right] in the upper right
    [left] on the left
    [right] on the right
    [lower-left] in the lower left
    [bottom] at the bottom
    [lower-right] in the lower right
   *[center] in the middle
} and { $other ->
    [upper-left] in the upper left
    [top] at the top
    [upper-right] in the upper right
    [left] on the left
    [right] on the right
    [lower-left] in the lower left
    [bottom] at the bottom
    [lower-right] in the lower right
   *[center] in the middle
} of the picture.`,
  'describe-highlight-many': `There are highlights in { $count } places; the brightest is { $place ->
    [upper-left] in the upper left
    [top] at the top
    [upper-right] in the upper right
    [left] on the left
    [right] on the right
    [lower-left] in the lower left
    [bottom] at the bottom
    [lower-right] in the lower right
   *[center] in the middle
} of the picture.`,
  'describe-highlight-none': 'There is no highlight.',
  'describe-error-view': 'The picture shows the normal error: the angle between the normal used and the correct one, as a colour.',
  'describe-error-none': 'The error is 0° everywhere: every normal is right.',
  'describe-error': `The error is largest { $place ->
    [upper-left] in the upper left
    [top] at the top
    [upper-right] in the upper right
    [left] on the left
    [right] on the right
    [lower-left] in the lower left
    [bottom] at the bottom
    [lower-right] in the lower right
   *[center] in the middle
} of the picture: { $degrees }°.`,
  'change-in-half': `{ $side ->
    [left] In the left half:
   *[right] In the right half:
}`,
  'change-highlight-moved': `The highlight moved { $place ->
    [upper-left] to the upper left
    [top] to the top
    [upper-right] to the upper right
    [left] to the left
    [right] to the right
    [lower-left] to the lower left
    [bottom] to the bottom
    [lower-right] to the lower right
   *[center] to the middle
}.`,
  'change-highlight-side': `The highlight moved on the object: it is now { $side ->
    [upper-left] toward its upper left
    [top] toward its top
    [upper-right] toward its upper right
    [left] toward its left
    [right] toward its right
    [lower-left] toward its lower left
    [bottom] toward its bottom
    [lower-right] toward its lower right
   *[center] in its middle
}.`,
  'change-highlight-size': `The highlight is now { $size ->
    [spot] a small bright spot
   *[sheen] a broad sheen
}.`,
  'change-highlight-gone': 'The highlight is gone.',
  'change-highlight-back': `A highlight appeared { $place ->
    [upper-left] in the upper left
    [top] at the top
    [upper-right] in the upper right
    [left] on the left
    [right] on the right
    [lower-left] in the lower left
    [bottom] at the bottom
    [lower-right] in the lower right
   *[center] in the middle
}.`,
  'change-dark-moved': `The dark side is now { $place ->
    [upper-left] the upper left
    [top] the top
    [upper-right] the upper right
    [left] the left
    [right] the right
    [lower-left] the lower left
    [bottom] the bottom
   *[lower-right] the lower right
}.`,
  'change-dark-none': 'Now no part faces away from the light.',
  'change-dark-all': 'Now every part faces away from the light.',
  'change-dark-scattered': 'Now the dark parts are in several places.',
  'change-error-moved': `The error is now largest { $place ->
    [upper-left] in the upper left
    [top] at the top
    [upper-right] in the upper right
    [left] on the left
    [right] on the right
    [lower-left] in the lower left
    [bottom] at the bottom
    [lower-right] in the lower right
   *[center] in the middle
}: { $degrees }°.`,
  'change-camera': `The camera has moved: it looks from { $yaw }° to the { $yawSide ->
    [left] left
   *[right] right
} and { $pitch }° { $pitchSide ->
    [below] below
   *[above] above
}.`,
};

/**
 * The placeable or select expression that starts at text[at] = '{': its end (after the matching '}').
 * @param {string} text
 * @param {number} at
 */
function closing(text, at) {
  let depth = 0;
  for (let i = at; i < text.length; i++) {
    if (text[i] === '{') depth++;
    else if (text[i] === '}' && --depth === 0) return i + 1;
  }
  throw new SyntaxError(`an unclosed { in "${text.slice(at, at + 40)}"`);
}

/**
 * A Fluent pattern with its arguments: { $name } placeables (numbers in the locale's digits) and select
 * expressions, whose variants are each on a line of their own ([key] value, *[key] the default), matched
 * by the value itself or, for a number, by its plural category. Enough of Fluent for these messages; a
 * Fluent bundle formats the same text the same way.
 * @param {string} pattern
 * @param {Args} args
 * @param {string} [locale]
 * @returns {string}
 */
export function formatPattern(pattern, args, locale = 'en') {
  const numbers = new Intl.NumberFormat(locale, { maximumFractionDigits: 2 });
  /** @param {string} name */
  const value = (name) => {
    if (!Object.hasOwn(args, name)) throw new RangeError(`the message needs the argument $${name}`);
    const v = args[name];
    return typeof v === 'number' ? numbers.format(v) : v;
  };
  let out = '';
  for (let i = 0; i < pattern.length;) {
    if (pattern[i] !== '{') { out += pattern[i++]; continue; }
    const end = closing(pattern, i);
    const inner = pattern.slice(i + 1, end - 1);
    const arrow = inner.indexOf('->');
    if (arrow < 0) {
      out += value(inner.trim().replace(/^\$/, ''));
    } else {
      const name = inner.slice(0, arrow).trim().replace(/^\$/, '');
      if (!Object.hasOwn(args, name)) throw new RangeError(`the message needs the argument $${name}`);
      const selector = args[name];
      const variants = inner.slice(arrow + 2).split('\n').map((line) => line.trim()).filter(Boolean).map((line) => {
        const match = /^(\*?)\[([^\]]+)\]\s*(.*)$/.exec(line);
        if (!match) throw new SyntaxError(`not a variant: "${line}"`);
        return { fallback: match[1] === '*', key: match[2].trim(), text: match[3] };
      });
      const category = typeof selector === 'number' ? new Intl.PluralRules(locale).select(selector) : null;
      const chosen = variants.find((v) => v.key === String(selector)) ?? variants.find((v) => v.key === category)
        ?? variants.find((v) => v.fallback);
      if (!chosen) throw new SyntaxError(`a select expression on $${name} without a default variant`);
      out += formatPattern(chosen.text, args, locale);
    }
    i = end;
  }
  return out;
}

/**
 * The translator for a set of messages: t(id, args) formats the message, or says which id is missing.
 * @param {Record<string, string>} [messages] MESSAGES if omitted
 * @param {string} [locale]
 * @returns {Translate}
 */
export function translator(messages = MESSAGES, locale = 'en') {
  return (id, args = {}) => {
    if (!Object.hasOwn(messages, id)) throw new RangeError(`no message ${id}`);
    return formatPattern(messages[id], args, locale);
  };
}

/** The English translator. */
export const english = translator();

/** @param {number} v whole degrees */
const degrees = (v) => Math.round(v);
/** @param {number} v a factor, to two places */
const factor = (v) => Math.round(v * 100) / 100;

/**
 * The sentences about one view's picture: the lit and dark side and the highlight, or the error.
 * @param {PictureFacts} picture
 * @param {Translate} t
 * @returns {string[]}
 */
export function pictureSentences(picture, t) {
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
 * @param {Translate} [t]
 * @returns {string[]}
 */
export function describeSentences(facts, t = english) {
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
  if (facts.picture) return [...out, ...pictureSentences(facts.picture, t)];
  for (const half of facts.halves) out.push(t('describe-half', { side: half.side, label: half.label }), ...pictureSentences(half.picture, t));
  return out;
}

/**
 * What changed in one view's picture between two descriptions of it.
 * @param {PictureFacts} before
 * @param {PictureFacts} after
 * @param {Translate} t
 * @returns {string[]}
 */
function pictureChanges(before, after, t) {
  if (before.visible !== after.visible || Boolean(before.error) !== Boolean(after.error)) return pictureSentences(after, t);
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
  if (l && m && m.kind === 'shaded' && (l.dark !== m.dark || l.darkPlace !== m.darkPlace)) {
    if (m.dark === 'side' && m.darkPlace) out.push(t('change-dark-moved', { place: m.darkPlace }));
    else out.push(t(`change-dark-${m.dark === 'side' ? 'scattered' : m.dark}`));
  } else if (l && m && l.kind !== m.kind) {
    out.push(...pictureSentences(after, t).filter((s) => !out.includes(s)));
  }
  return out;
}

/**
 * What a change did to the picture, for announcing it: the moves of the highlight and the dark side (and
 * the camera), or the whole new description when the object, its placement or the view is another.
 * Empty when nothing a description states changed.
 * @param {Facts|null} before the description announced last, null for none
 * @param {Facts} after
 * @param {Translate} [t]
 * @returns {string[]}
 */
export function changeSentences(before, after, t = english) {
  if (!before || before.split !== after.split || JSON.stringify(before.shape) !== JSON.stringify(after.shape)) {
    return describeSentences(after, t);
  }
  /** @type {string[]} */
  const out = [];
  const camera = (/** @type {Facts} */ f) => [degrees(f.camera.yaw), degrees(f.camera.pitch)].join();
  if (camera(before) !== camera(after)) {
    const { yaw, pitch } = after.camera;
    out.push(t('change-camera', {
      yaw: Math.abs(degrees(yaw)), yawSide: yaw < 0 ? 'left' : 'right', pitch: Math.abs(degrees(pitch)), pitchSide: pitch < 0 ? 'below' : 'above',
    }));
  }
  if (before.picture && after.picture) return [...out, ...pictureChanges(before.picture, after.picture, t)];
  after.halves.forEach((half, i) => {
    const changes = pictureChanges(before.halves[i].picture, half.picture, t);
    if (changes.length) out.push(t('change-in-half', { side: half.side }), ...changes);
  });
  return out;
}
