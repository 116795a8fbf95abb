// The GLSL sources of the main program and of the line overlays (render/lines.js), as Vite bundles
// them (?raw): one place for the page and the benchmark. Chunks are spliced in by `#include <name>` (see gl/program.js).
import vertex from '../../shaders/phong.vert?raw';
import fragment from '../../shaders/phong.frag?raw';
import lighting from '../../shaders/lighting.glsl?raw';
import normalError from '../../shaders/normal-error.glsl?raw';
import linesVertex from '../../shaders/lines.vert?raw';
import linesFragment from '../../shaders/lines.frag?raw';

export const PHONG_SHADERS = Object.freeze({ vertex, fragment, chunks: { lighting, 'normal-error': normalError } });

export const LINE_SHADERS = Object.freeze({ vertex: linesVertex, fragment: linesFragment });
