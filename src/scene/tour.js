// The guided tour: every preset once, in the lecture's order (../shared/LECTURE.md), grouped in the
// lecture's sections. A step is its preset, so a link names the step by the preset's name
// (#preset=diffuse-only), which survives a reordering of the tour; #step=3 opens a step by number, in
// the numbering of the link's format (src/scene/link-format.js keeps each format's).
// The preset menu follows the same order and groups.
/**
 * One step: the preset it loads, a short title, the values that matter for it (state paths that
 * presentation mode shows in large type beside the picture), and the panel that carries the step's
 * point when its caption points at one (presentation mode shows it beside the picture; the normal
 * layout opens it under the tour's box).
 * A step may also have work of its own in the tour's box (src/ui/step-activity.js), which Next and
 * Previous go through before they leave the step: 'stages' applies M one factor at a time; 'predict'
 * asks for a prediction before it shows the picture.
 * @typedef {'matrices'|'stack'|'inspector'} StepPanel
 * @typedef {'stages'|'predict'} StepActivity
 * @typedef {{preset: string, title: string, values: string[], panel?: StepPanel, activity?: StepActivity}} TourStep
 * @typedef {{title: string, steps: TourStep[]}} TourSection
 */

/** @type {(preset: string, title: string, values?: string[], panel?: StepPanel) => TourStep} */
const step = (preset, title, values = [], panel = undefined) => (panel ? { preset, title, values, panel } : { preset, title, values });
/** @type {(activity: StepActivity, s: TourStep) => TourStep} */
const withActivity = (activity, s) => ({ ...s, activity });

/** @type {TourSection[]} */
export const TOUR_SECTIONS = [
  { title: 'The lighting equation', steps: [
    step('lecture', 'The three terms: ambient, diffuse, specular', ['material.shininess']),
    step('ambient-only', 'Ambient alone', ['globalAmbient']),
    step('diffuse-only', 'Diffuse alone'),
    step('specular-only', 'Specular alone', ['material.shininess']),
    withActivity('predict', step('high-shininess', 'The shininess exponent s', ['material.shininess'])),
    step('phong-specular', 'Phong against Blinn-Phong', ['specularModel', 'material.shininess']),
  ] },
  { title: 'Many lights', steps: [
    step('two-lights', 'The sum over lights'),
  ] },
  { title: 'Transforming normals', steps: [
    step('normals-are-directions', 'Normals are directions', ['transform.scale', 'view.normalMatrix']),
    step('translation-only', 'Translation leaves normals alone', ['transform.translate', 'view.normalMatrix']),
    step('rotation-only', 'Rotation turns them with the surface', ['transform.rotate', 'view.normalMatrix']),
    step('uniform-scale', 'A uniform scale only changes their length', ['transform.scale', 'view.normalMatrix']),
    step('non-uniform-scale', 'A non-uniform scale needs N', ['transform.scale', 'transform.rotate']),
    step('tangent-argument', 'Why N: normals stay perpendicular to tangents', ['transform.scale'], 'inspector'),
    withActivity('predict', step('naive-normals', 'The naive M against N', ['transform.scale', 'view.normalMatrix'])),
    step('normal-error', 'How wrong M is, pixel by pixel', ['transform.scale', 'view.output']),
    step('rotate-scale-rotate', 'M = R1·S·R2, N = R1·S⁻¹·R2', ['transform.preRotate', 'transform.scale', 'transform.rotate'], 'matrices'),
    withActivity('stages', step('derivation-stages', 'One factor at a time: R2, then S, then R1', ['transform.preRotate', 'transform.scale', 'transform.rotate'], 'matrices')),
    withActivity('predict', step('mirrored', 'A mirror: det M < 0', ['transform.scale'])),
    step('flattened', 'Flattened: M has no inverse', ['transform.scale']),
  ] },
  { title: 'Where the lighting happens', steps: [
    step('eye-coordinates', 'Eye coordinates', ['camera.yaw', 'camera.pitch'], 'inspector'),
    step('object-space-normals', 'Normals left in object space', ['view.normalMatrix']),
    step('matrix-stack', 'The matrix stack', ['arm.base', 'arm.elbow'], 'stack'),
  ] },
  { title: 'Shading', steps: [
    withActivity('predict', step('per-vertex', 'Per vertex against per fragment', ['shading', 'mesh.segments'])),
  ] },
];

/** Every step in order. */
export const STEPS = TOUR_SECTIONS.flatMap((section) => section.steps);

/** The one line under the first step that says how to use the page, with a keyboard and a mouse. */
export const HINT = 'Step through the lecture with Next (→ or Page Down); drag the sliders; click the picture to inspect a pixel; P presents.';

/** The same on a touch screen, where there are no keys to press: taps, drags and pinches. */
export const TOUCH_HINT = 'Step through the lecture with Next; drag the sliders; tap the picture to inspect a pixel, drag on it to turn the view, pinch to zoom; Present shows the picture large.';

/** Where the hint speaks of touch: a coarse pointer (a finger) or a phone-narrow screen. */
export const TOUCH_MEDIA = '(pointer: coarse), (max-width: 600px)';

/**
 * The hint for the device the page is on.
 * @param {boolean} touch whether TOUCH_MEDIA matches
 */
export const hintFor = (touch) => (touch ? TOUCH_HINT : HINT);

/**
 * The index (0-based) of the step that shows a preset, or -1.
 * @param {string|null} preset
 */
export const stepOf = (preset) => STEPS.findIndex((s) => s.preset === preset);
