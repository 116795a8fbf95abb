// How long each thread of one renderer process was busy in a Chrome trace, between two user-timing marks:
// the benchmarks' view of a worker's time, which Chromium's Performance.getMetrics (the main thread's
// counters) leaves out. A thread is busy while any complete event ("X") on it is open; nested and
// overlapping events count once, and events are cut at the marks.

/**
 * The length of the union of [start, end) spans (any order, nesting allowed).
 * @param {[number, number][]} spans
 * @returns {number}
 */
export function unionLength(spans) {
  let total = 0;
  let reached = -Infinity;
  for (const [a, b] of [...spans].sort((x, y) => x[0] - y[0])) {
    if (b <= reached) continue;
    total += b - Math.max(a, reached);
    reached = b;
  }
  return total;
}

/** A thread whose tasks the page's scripts run in: its main thread, or a dedicated worker's (not the pools). */
const KIND = (name) => (name === 'CrRendererMain' ? 'main' : /^DedicatedWorker thread/.test(name) ? 'workers' : null);

/**
 * The busy time, in ms, of the main thread and of the dedicated workers (added up) of the process in which
 * `startMark` was set, between that mark and `endMark`.
 * @param {{name: string, ph: string, pid: number, tid: number, ts: number, dur?: number, args?: any}[]} events
 *   a trace's traceEvents (timestamps in µs)
 * @param {string} startMark the name of a performance.mark() set before the work
 * @param {string} endMark one set after it
 * @returns {{main: number, workers: number, workerThreads: number}|null} null when a mark is missing
 */
export function threadBusy(events, startMark, endMark) {
  const begin = events.find((e) => e.name === startMark);
  const finish = events.find((e) => e.name === endMark && e.pid === begin?.pid);
  if (!begin || !finish) return null;
  const kinds = new Map(events.filter((e) => e.name === 'thread_name' && e.ph === 'M' && e.pid === begin.pid)
    .map((e) => [e.tid, KIND(String(e.args?.name ?? ''))]));
  /** @type {Map<number, [number, number][]>} */
  const spans = new Map();
  for (const e of events) {
    if (e.pid !== begin.pid || e.ph !== 'X' || !e.dur || !kinds.get(e.tid)) continue;
    const a = Math.max(e.ts, begin.ts);
    const b = Math.min(e.ts + e.dur, finish.ts);
    if (b > a) spans.set(e.tid, [...(spans.get(e.tid) ?? []), [a, b]]);
  }
  const busy = { main: 0, workers: 0, workerThreads: 0 };
  for (const [tid, list] of spans) {
    const kind = /** @type {'main'|'workers'} */ (kinds.get(tid));
    busy[kind] += unionLength(list) / 1000;
    if (kind === 'workers') busy.workerThreads++;
  }
  return busy;
}
