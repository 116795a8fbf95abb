// Rendering on demand: request() schedules at most one animation frame, however many changes arrive
// before it runs, and returns a promise that resolves once that frame has been drawn.

export class FrameScheduler {
  /**
   * @param {() => void} drawFrame draws the current state
   * @param {(callback: FrameRequestCallback) => number} [requestFrame]
   */
  constructor(drawFrame, requestFrame = (cb) => requestAnimationFrame(cb)) {
    this.drawFrame = drawFrame;
    this.requestFrame = requestFrame;
    this.pending = null; // {promise, resolve, reject} of the scheduled frame
  }

  /** @returns {Promise<void>} resolves after the next frame is drawn, rejects if drawing threw */
  request() {
    if (!this.pending) {
      let resolve, reject;
      const promise = new Promise((res, rej) => { resolve = res; reject = rej; });
      this.pending = { promise, resolve, reject };
      this.requestFrame(() => this.run());
    }
    return this.pending.promise;
  }

  run() {
    const { resolve, reject } = this.pending;
    this.pending = null;
    try {
      this.drawFrame();
      resolve();
    } catch (error) {
      reject(error);
    }
  }
}
