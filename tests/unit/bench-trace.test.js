// The benchmarks' reading of a Chrome trace (tests/bench/trace-threads.js): a worker's busy time, which
// Chromium's main-thread counters leave out, so what moves into a worker is still reported.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { threadBusy, unionLength } from '../bench/trace-threads.js';

const PID = 7;
const name = (tid, threadName, pid = PID) => ({ name: 'thread_name', ph: 'M', pid, tid, ts: 0, args: { name: threadName } });
const task = (tid, ts, dur, pid = PID) => ({ name: 'RunTask', ph: 'X', pid, tid, ts, dur });
const mark = (label, ts, pid = PID) => ({ name: label, ph: 'R', pid, tid: 1, ts });

test('nested and overlapping spans count once', () => {
  assert.equal(unionLength([[0, 10], [2, 5], [8, 12], [20, 25]]), 17);
  assert.equal(unionLength([[20, 25], [0, 10]]), 15);
  assert.equal(unionLength([]), 0);
});

test('a worker thread is busy while any of its events is open, cut at the marks', () => {
  const events = [
    name(1, 'CrRendererMain'), name(2, 'DedicatedWorker thread'),
    mark('start', 1000), mark('end', 9000),
    task(1, 2000, 1000), task(1, 2500, 200), // nested: 1 ms of the main thread
    task(2, 500, 1500), // begins before the start mark: 1 ms inside
    task(2, 4000, 3000), task(2, 5000, 1000), // 3 ms, a nested event inside
    task(2, 8500, 2000), // ends after the end mark: 0.5 ms inside
  ];
  assert.deepEqual(threadBusy(events, 'start', 'end'), { main: 1, workers: 4.5, workerThreads: 1 });
});

test('only the marked process counts, and a thread pool is no worker', () => {
  const events = [
    name(1, 'CrRendererMain'), name(3, 'ThreadPoolForegroundWorker'), name(4, 'DedicatedWorker thread'),
    name(1, 'CrRendererMain', 8), name(2, 'DedicatedWorker thread', 8),
    mark('start', 0), mark('end', 10000),
    task(3, 0, 5000), // the pool's
    task(4, 1000, 2000),
    task(1, 0, 4000, 8), task(2, 0, 6000, 8), // another tab's renderer
  ];
  assert.deepEqual(threadBusy(events, 'start', 'end'), { main: 0, workers: 2, workerThreads: 1 });
});

test('two workers add up', () => {
  const events = [name(5, 'DedicatedWorker thread'), name(6, 'DedicatedWorker thread'), mark('start', 0), mark('end', 10000),
    task(5, 0, 1000), task(6, 500, 1000)];
  assert.deepEqual(threadBusy(events, 'start', 'end'), { main: 0, workers: 2, workerThreads: 2 });
});

test('a trace without its marks gives nothing rather than a made-up figure', () => {
  assert.equal(threadBusy([name(1, 'CrRendererMain'), task(1, 0, 10), mark('start', 0)], 'start', 'end'), null);
  assert.equal(threadBusy([], 'start', 'end'), null);
});
