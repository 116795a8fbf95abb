// Compiling and linking GLSL programs: variants by #define lines, chunks by `#include <name>`, and
// errors that name the shader and show its source with line numbers (as ogl's addLineNumbers does),
// and the cache of compiled variants.
import { Uniforms } from './uniforms.js';
import { unrollLoops } from './unroll.js';

export class ShaderError extends Error {
  /**
   * @param {string} message
   * @param {string} details the info log and the numbered source
   * @param {{kind: 'compile'|'link', name: string}|null} [failed] what failed, for the reader's words (the
   *   page says it in its language; the worker, which made the error, knows none)
   */
  constructor(message, details, failed = null) {
    super(`${message}\n${details}`);
    this.name = 'ShaderError';
    this.summary = message;
    this.details = details;
    this.failed = failed;
  }
}

/**
 * The final source of a shader: `#define NAME` lines right after `#version`, then every
 * `#include <name>` line replaced by the chunk of that name, then every `#pragma unroll_loop_start`
 * loop expanded (see unroll.js).
 * @param {string} source GLSL whose first line is `#version 300 es`
 * @param {string[]} defines macro names to define
 * @param {Record<string, string>} chunks
 * @returns {string}
 */
export function buildSource(source, defines = [], chunks = {}) {
  const lines = source.split('\n');
  if (!lines[0].startsWith('#version')) throw new Error('a shader must start with its #version line');
  const body = lines.slice(1).join('\n').replace(/^[ \t]*#include <([\w-]+)>[ \t]*$/gm, (line, name) => {
    if (!Object.hasOwn(chunks, name)) throw new Error(`#include <${name}>: no such shader chunk`);
    return chunks[name].trimEnd();
  });
  return unrollLoops([lines[0], ...defines.map((d) => `#define ${d}`), body].join('\n'), defines);
}

/**
 * The source with each line numbered, as compiler logs count them (from 1).
 * @param {string} source
 * @returns {string}
 */
export function addLineNumbers(source) {
  const lines = source.split('\n');
  const width = String(lines.length).length;
  return lines.map((line, i) => `${String(i + 1).padStart(width)}: ${line}`).join('\n');
}

/**
 * One active uniform of a linked program, as introspection found it.
 * @typedef {{location: WebGLUniformLocation|null, type: number, size: number}} UniformInfo location null for a member of a uniform block
 *
 * @typedef {object} StartedProgram a program whose compile and link the GPU may still be running
 * @property {WebGLProgram} program
 * @property {WebGLShader} vs
 * @property {WebGLShader} fs
 * @property {{name: string, vertex: string, vertexName: string, fragment: string, fragmentName: string}} sources
 */

/**
 * Sends a program's compile and link to the GPU and asks nothing back: a status query waits for the
 * compiler, so finishProgram asks later (three.js's habit too), and the GPU compiles while the page
 * goes on (its first paint, say).
 * @param {WebGL2RenderingContext} gl
 * @param {{name: string, vertex: string, vertexName: string, fragment: string, fragmentName: string}} sources
 *   final GLSL sources; the names are shown in errors
 * @param {Record<string, number>} attributeLocations bound before linking, so every variant shares one VAO layout
 * @returns {StartedProgram}
 */
export function startProgram(gl, sources, attributeLocations) {
  /** @type {(type: number, source: string) => WebGLShader} */
  const shader = (type, source) => {
    // Null only on a lost context, where the calls below are no-ops and finishProgram sees the loss.
    const s = /** @type {WebGLShader} */ (gl.createShader(type));
    gl.shaderSource(s, source);
    gl.compileShader(s);
    return s;
  };
  const vs = shader(gl.VERTEX_SHADER, sources.vertex);
  const fs = shader(gl.FRAGMENT_SHADER, sources.fragment);
  const program = /** @type {WebGLProgram} */ (gl.createProgram()); // null only on a lost context, as above
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  for (const [attribute, location] of Object.entries(attributeLocations)) {
    gl.bindAttribLocation(program, location, attribute);
  }
  gl.linkProgram(program);
  return { program, vs, fs, sources };
}

/**
 * Waits for a started program and checks it: a shader that failed to compile, or else the link,
 * throws a ShaderError with the log and numbered source (as ogl's addLineNumbers shows it).
 * @param {WebGL2RenderingContext} gl
 * @param {StartedProgram} started
 * @returns {{program: WebGLProgram, uniforms: Map<string, UniformInfo>}}
 */
export function finishProgram(gl, { program, vs, fs, sources }) {
  const { name, vertex, fragment, vertexName, fragmentName } = sources;
  const linked = gl.getProgramParameter(program, gl.LINK_STATUS) || gl.isContextLost();
  let error = null;
  if (!linked) {
    // The link fails when a shader did not compile: name that shader, as a compile error.
    /** @type {[WebGLShader, string, string][]} */
    const shaders = [[vs, vertexName, vertex], [fs, fragmentName, fragment]];
    for (const [shader, shaderName, source] of shaders) {
      if (!error && !gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
        const log = gl.getShaderInfoLog(shader) || '(the compiler gave no log)';
        error = new ShaderError(`The shader ${shaderName} failed to compile.`, `${log.trim()}\n\n${addLineNumbers(source)}`, { kind: 'compile', name: shaderName });
      }
    }
    if (!error) {
      const log = gl.getProgramInfoLog(program) || '(the linker gave no log)';
      error = new ShaderError(`The program ${name} failed to link.`,
        `${log.trim()}\n\n${vertexName}:\n${addLineNumbers(vertex)}\n\n${fragmentName}:\n${addLineNumbers(fragment)}`, { kind: 'link', name });
    }
  }
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (error) {
    gl.deleteProgram(program);
    throw error;
  }
  return { program, uniforms: introspectUniforms(gl, program) };
}

/**
 * Compiles and links a program, or throws a ShaderError with the log and numbered source.
 * @param {WebGL2RenderingContext} gl
 * @param {{name: string, vertex: string, vertexName: string, fragment: string, fragmentName: string}} sources
 *   final GLSL sources; the names are shown in errors
 * @param {Record<string, number>} attributeLocations bound before linking, so every variant shares one VAO layout
 * @returns {{program: WebGLProgram, uniforms: Map<string, UniformInfo>}}
 */
export function createProgram(gl, sources, attributeLocations) {
  return finishProgram(gl, startProgram(gl, sources, attributeLocations));
}

/**
 * Every active uniform, once, by its name without a trailing `[0]`.
 * @param {WebGL2RenderingContext} gl
 * @param {WebGLProgram} program linked
 * @returns {Map<string, UniformInfo>}
 */
function introspectUniforms(gl, program) {
  /** @type {Map<string, UniformInfo>} */
  const uniforms = new Map();
  const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS);
  for (let i = 0; i < count; i++) {
    // Never null for an index below ACTIVE_UNIFORMS.
    const info = /** @type {WebGLActiveInfo} */ (gl.getActiveUniform(program, i));
    const name = info.name.replace(/\[0\]$/, '');
    uniforms.set(name, { location: gl.getUniformLocation(program, info.name), type: info.type, size: info.size });
  }
  return uniforms;
}

/**
 * The one compile-and-cache helper: the programs made from one pair of shader sources, one per
 * variant (a set of #define lines), each compiled on first use and kept with its uniform cache.
 */
export class ProgramCache {
  /**
   * @param {WebGL2RenderingContext} gl
   * @param {object} shaders
   * @param {string} shaders.name shown in errors, e.g. 'phong'
   * @param {string} shaders.vertex GLSL whose first line is #version
   * @param {string} shaders.fragment
   * @param {string} shaders.vertexName e.g. 'shaders/phong.vert', shown in errors
   * @param {string} shaders.fragmentName
   * @param {Record<string, string>} [shaders.chunks] for #include <name>
   * @param {Record<string, number>} attributeLocations
   * @param {() => void} [onCompile] called once per program compiled (for the stats)
   */
  constructor(gl, shaders, attributeLocations, onCompile = () => {}) {
    this.gl = gl;
    this.shaders = shaders;
    this.attributeLocations = attributeLocations;
    this.onCompile = onCompile;
    /** @type {Map<string, {program: WebGLProgram, uniforms: Uniforms}>} */
    this.entries = new Map();
    /** @type {Map<string, StartedProgram>} compiles sent by prepare() that no frame has used yet */
    this.started = new Map();
  }

  /**
   * The program of a variant, compiled on first use.
   * @param {string} key names the variant (equal keys must mean equal defines)
   * @param {string[]} defines
   * @returns {{program: WebGLProgram, uniforms: Uniforms}}
   */
  get(key, defines) {
    let entry = this.entries.get(key);
    if (!entry) {
      const started = this.started.get(key) ?? this.start(key, defines);
      this.started.delete(key);
      const { program, uniforms } = finishProgram(this.gl, started);
      entry = { program, uniforms: new Uniforms(this.gl, uniforms) };
      this.entries.set(key, entry);
    }
    return entry;
  }

  /**
   * Starts compiling a variant that a frame will soon need, without waiting for it: get() finishes it
   * (and reports its errors). Nothing happens for a variant already compiled or started.
   * @param {string} key
   * @param {string[]} defines
   */
  prepare(key, defines) {
    if (!this.entries.has(key) && !this.started.has(key)) this.started.set(key, this.start(key, defines));
  }

  /**
   * @param {string} key
   * @param {string[]} defines
   * @returns {StartedProgram}
   */
  start(key, defines) {
    const { name, vertex, fragment, vertexName, fragmentName, chunks = {} } = this.shaders;
    this.onCompile();
    return startProgram(this.gl, {
      name: `${name} (${key})`,
      vertexName,
      fragmentName,
      vertex: buildSource(vertex, defines, chunks),
      fragment: buildSource(fragment, defines, chunks),
    }, this.attributeLocations);
  }

  /**
   * Deletes every program.
   * @param {import('./gl-state.js').GLState} state
   */
  dispose(state) {
    for (const { program } of this.entries.values()) {
      state.forget(program);
      this.gl.deleteProgram(program);
    }
    for (const { program, vs, fs } of this.started.values()) {
      for (const shader of [vs, fs]) this.gl.deleteShader(shader);
      this.gl.deleteProgram(program);
    }
    this.entries.clear();
    this.started.clear();
  }
}
