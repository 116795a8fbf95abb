// Rendering on demand: request() schedules at most one animation frame, however many changes arrive
// before it runs, and returns a promise that resolves once that frame has been drawn.

export class FrameScheduler {
  /**
   * @param {() => void} drawFrame draws the current state
   * @param {(callback: () => void) => unknown} [requestFrame] requestAnimationFrame by default
   */
  constructor(drawFrame, requestFrame = (cb) => requestAnimationFrame(cb)) {
    this.drawFrame = drawFrame;
    this.requestFrame = requestFrame;
    /** @type {{promise: Promise<void>, resolve: () => void, reject: (error: unknown) => void}|null} the scheduled frame */
    this.pending = null;
  }

  /** @returns {Promise<void>} resolves after the next frame is drawn, rejects if drawing threw */
  request() {
    if (!this.pending) {
      let resolve = () => {};
      let reject = (/** @type {unknown} */ _error) => {};
      /** @type {Promise<void>} */
      const promise = new Promise((res, rej) => { resolve = () => res(); reject = rej; });
      this.pending = { promise, resolve, reject };
      this.requestFrame(() => this.run());
    }
    return this.pending.promise;
  }

  /** Draws the scheduled frame; only the frame request() asked for calls it, so one is pending. */
  run() {
    const { resolve, reject } = /** @type {NonNullable<FrameScheduler['pending']>} */ (this.pending);
    this.pending = null;
    try {
      this.drawFrame();
      resolve();
    } catch (error) {
      reject(error);
    }
  }
}

/**
 * A task after the current one, through a MessageChannel (setTimeout(0) is clamped to 4 ms when nested).
 * @returns {(callback: () => void) => void} posts callback to run in its own task, in the order posted
 */
export function nextTask() {
  const channel = new MessageChannel();
  /** @type {(() => void)[]} */
  const queue = [];
  channel.port1.onmessage = () => /** @type {() => void} */ (queue.shift())(); // one message per callback pushed
  return (callback) => { queue.push(callback); channel.port2.postMessage(null); };
}
