// Rendering on demand: request() schedules at most one animation frame, however many changes arrive
// before it runs, and returns a promise that resolves once that frame has been drawn. A frame drawn
// elsewhere (a worker) is a promise: while one is in flight the next waits for it, so there is at
// most one in flight and the one after it draws the latest state, never a queue of stale frames.

export class FrameScheduler {
  /**
   * @param {() => (void|Promise<void>)} drawFrame draws the current state; a promise: drawn once it resolves
   * @param {(callback: () => void) => unknown} [requestFrame] requestAnimationFrame by default
   */
  constructor(drawFrame, requestFrame = (cb) => requestAnimationFrame(cb)) {
    this.drawFrame = drawFrame;
    this.requestFrame = requestFrame;
    /** @type {{promise: Promise<void>, resolve: () => void, reject: (error: unknown) => void}|null} the scheduled frame */
    this.pending = null;
    /** @type {Promise<void>|null} the frame drawn elsewhere and not back yet */
    this.inFlight = null;
    /** Whether the scheduled frame's time came while another was in flight: it runs when that one is back. */
    this.waiting = false;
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
    if (this.inFlight) { this.waiting = true; return; }
    const { resolve, reject } = /** @type {NonNullable<FrameScheduler['pending']>} */ (this.pending);
    this.pending = null;
    try {
      const drawn = this.drawFrame();
      if (!(drawn instanceof Promise)) { resolve(); return; }
      const inFlight = drawn.then(resolve, reject).finally(() => {
        this.inFlight = null;
        if (this.waiting) { this.waiting = false; this.run(); }
      });
      this.inFlight = inFlight;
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
