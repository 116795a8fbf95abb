// The one owner of the WebGL state that the passes share (ogl's Renderer.state, three.js' WebGLState):
// the program and vertex array in use, the capabilities, the depth function, the front face and the
// viewport. Every pass sets what it needs through here, so a call that would change nothing is
// skipped and no pass ever reads GL state back with getParameter or isEnabled. One instance per
// context: a restored context starts from the defaults again, so it gets a new one.

export class GLState {
  /** @param {WebGL2RenderingContext} gl */
  constructor(gl) {
    this.gl = gl;
    // undefined: not yet set through this object, so the first set always reaches GL.
    /** @type {WebGLProgram|null|undefined} */
    this.program = undefined;
    /** @type {WebGLVertexArrayObject|null|undefined} */
    this.vertexArray = undefined;
    /** @type {Map<number, boolean>} capability -> enabled */
    this.capabilities = new Map();
    /** @type {number|undefined} */
    this.depthFunction = undefined;
    /** @type {number|undefined} */
    this.frontFaceMode = undefined;
    this.viewportBox = [NaN, NaN, NaN, NaN];
    this.scissorBox = [NaN, NaN, NaN, NaN];
  }

  /** @param {WebGLProgram|null} program */
  useProgram(program) {
    if (this.program === program) return;
    this.gl.useProgram(program);
    this.program = program;
  }

  /** @param {WebGLVertexArrayObject|null} vertexArray */
  bindVertexArray(vertexArray) {
    if (this.vertexArray === vertexArray) return;
    this.gl.bindVertexArray(vertexArray);
    this.vertexArray = vertexArray;
  }

  /**
   * gl.enable or gl.disable, only when it changes something.
   * @param {number} capability gl.DEPTH_TEST, gl.CULL_FACE, gl.DITHER, gl.BLEND, …
   * @param {boolean} enabled
   */
  set(capability, enabled) {
    if (this.capabilities.get(capability) === enabled) return;
    if (enabled) this.gl.enable(capability);
    else this.gl.disable(capability);
    this.capabilities.set(capability, enabled);
  }

  /** @param {number} func gl.LESS, gl.LEQUAL, … */
  depthFunc(func) {
    if (this.depthFunction === func) return;
    this.gl.depthFunc(func);
    this.depthFunction = func;
  }

  /** @param {number} mode gl.CCW or gl.CW */
  frontFace(mode) {
    if (this.frontFaceMode === mode) return;
    this.gl.frontFace(mode);
    this.frontFaceMode = mode;
  }

  /**
   * @param {number} width
   * @param {number} height
   * @param {number} [x] the lower-left corner (a half of the split view starts at its first column)
   * @param {number} [y]
   */
  viewport(width, height, x = 0, y = 0) {
    const box = this.viewportBox;
    if (box[2] === width && box[3] === height && box[0] === x && box[1] === y) return;
    this.gl.viewport(x, y, width, height);
    box[0] = x; box[1] = y; box[2] = width; box[3] = height;
  }

  /**
   * Limits clears and drawing to a box (gl.SCISSOR_TEST on, gl.scissor), or, with null, to nothing less
   * than the drawing buffer (the test off; GL's default, so an unsplit page never makes the call).
   * @param {number[]|null} box [x, y, width, height]
   */
  scissor(box) {
    const { gl } = this;
    if (!box) {
      if (this.capabilities.get(gl.SCISSOR_TEST)) this.set(gl.SCISSOR_TEST, false);
      return;
    }
    this.set(gl.SCISSOR_TEST, true);
    const s = this.scissorBox;
    if (s[0] === box[0] && s[1] === box[1] && s[2] === box[2] && s[3] === box[3]) return;
    gl.scissor(box[0], box[1], box[2], box[3]);
    s[0] = box[0]; s[1] = box[1]; s[2] = box[2]; s[3] = box[3];
  }

  /**
   * Forgets a program or vertex array that is being deleted, so a new object that happens to be
   * equal can never be mistaken for it.
   * @param {WebGLProgram|WebGLVertexArrayObject} object
   */
  forget(object) {
    if (this.program === object) this.program = undefined;
    if (this.vertexArray === object) this.vertexArray = undefined;
  }
}
