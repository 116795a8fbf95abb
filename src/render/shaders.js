// The GLSL sources of the main program, as Vite bundles them (?raw): one place for the page and the
// benchmark. Chunks are spliced in by `#include <name>` (see gl/program.js).
import vertex from '../../shaders/phong.vert?raw';
import fragment from '../../shaders/phong.frag?raw';
import lighting from '../../shaders/lighting.glsl?raw';
import normalError from '../../shaders/normal-error.glsl?raw';

export const PHONG_SHADERS = Object.freeze({ vertex, fragment, chunks: { lighting, 'normal-error': normalError } });
