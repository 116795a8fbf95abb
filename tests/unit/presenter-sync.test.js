// The presenter protocol without a browser (src/app/presenter-sync.js): windows on a fake
// BroadcastChannel, each a fake page whose panel pass reports what it shows. A change in either window
// reaches the other once and is not sent back; a window that opens adopts the one already open; presence
// by hello, bye and heartbeats counted in ticks of a fake timer; a clicker press an activity takes; the
// lecture each plays; and messages that are not ours, ignored without a throw.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  CHANNEL_NAME, HEARTBEAT_MS, HIDDEN_HEARTBEAT_MS, MISSED_BEATS, createPresenterSync, fingerprint, readMessage,
} from '../../src/app/presenter-sync.js';
import { elapsedText, openerLanguage, presenterUrl, readPresenterQuery } from '../../src/ui/presenter.js';
import { LANGUAGE_KEY, SOURCE, setLanguage } from '../../src/i18n/i18n.js';

/** The most messages one flush may deliver: a ping-pong between two windows would never stop. */
const DELIVERY_LIMIT = 500;

/**
 * A BroadcastChannel's fake: a message goes to every other end, later (in flush), as a structured clone.
 */
function fakeBus() {
  /** @type {{end: any, data: unknown}[]} */
  const queue = [];
  const ends = new Set();
  const windows = [];
  const bus = {
    channel() {
      const end = {
        onmessage: null,
        closed: false,
        postMessage(data) {
          if (end.closed) throw new Error('InvalidStateError: the channel is closed');
          for (const other of ends) if (other !== end) queue.push({ end: other, data: structuredClone(data) });
        },
        close() { end.closed = true; ends.delete(end); },
      };
      ends.add(end);
      return end;
    },
    windows,
    delivered: 0,
    /** Delivers every message, and runs every window's due panel pass, until nothing is left. */
    flush() {
      for (let guard = 0; ; guard++) {
        assert.ok(guard < DELIVERY_LIMIT, 'the windows keep sending to each other');
        const item = queue.shift();
        if (item) {
          bus.delivered++;
          if (!item.end.closed) item.end.onmessage?.({ data: item.data });
          continue;
        }
        const due = windows.find((w) => w.due && !w.closed);
        if (!due) return;
        due.due = false;
        due.sync.report();
      }
    },
    /** Posts raw data to every window, as another page of the origin could. */
    inject(data) {
      for (const end of ends) queue.push({ end, data });
    },
  };
  return bus;
}

let nextId = 0;

/**
 * A page: what it shows, its doors, and a panel pass (due) after each change, as the app's.
 * @param {ReturnType<typeof fakeBus>} bus
 * @param {'audience'|'presenter'} role
 * @param {{hash?: string, step?: number, lecture?: object|null, source?: string}} [start]
 */
function fakeWindow(bus, role, { hash = 'v=3&preset=lecture', step = 0, lecture = null, source = 'builtin' } = {}) {
  const timers = [];
  const win = {
    role,
    shown: { hash, step, playing: false },
    applied: [],
    presses: [],
    presence: [],
    started: null,
    active: lecture ? { source, lecture } : null,
    adopted: [],
    due: true, // the first frame's panel pass
    closed: false,
    timers,
    /** A change made in this window (a key, a slider): its panel pass follows. */
    show(next) {
      win.shown = { ...win.shown, ...next };
      win.due = true;
    },
    /** Runs each running heartbeat timer once. */
    tick() { for (const t of timers.filter((x) => !x.stopped)) t.callback(); },
    close() { win.closed = true; win.sync.close(); },
  };
  win.id = `${role}-${nextId++}`;
  win.sync = createPresenterSync({
    role,
    id: win.id,
    channel: bus.channel(),
    every: (callback, ms) => {
      const timer = { callback, ms, stopped: false };
      timers.push(timer);
      return () => { timer.stopped = true; };
    },
    doors: {
      shown: () => ({ ...win.shown }),
      apply(shown) {
        win.applied.push(shown);
        const same = JSON.stringify(shown) === JSON.stringify(win.shown);
        win.show(shown);
        if (same) win.due = false;
        return !same;
      },
      press: (delta) => win.presses.push(delta),
      presence: (on) => win.presence.push(on),
      clock: (started) => { win.started = started; },
      started: () => win.started,
      lecture: {
        active: () => win.active,
        adopt(data, from) {
          if (!('steps' in data)) return false;
          win.adopted.push(from);
          win.active = { source: from, lecture: data };
          return true;
        },
      },
    },
  });
  bus.windows.push(win);
  return win;
}

/** An audience window and a presenter window that has opened beside it, both settled. */
function pair(options = {}) {
  const bus = fakeBus();
  const audience = fakeWindow(bus, 'audience', options.audience);
  bus.flush();
  const presenter = fakeWindow(bus, 'presenter', options.presenter);
  bus.flush();
  return { bus, audience, presenter };
}

const sentStates = (...windows) => windows.reduce((n, w) => n + (w.sync.counts().sent.state ?? 0), 0);

test('the channel is the one both windows of the page open', () => {
  assert.equal(CHANNEL_NAME, 'phong-presenter');
});

test('a presenter that opens adopts the audience\'s step and scene, and sends nothing of its own start', () => {
  const { bus, audience, presenter } = pair({
    audience: { hash: 'v=3&preset=diffuse-only&state={"material":{"shininess":12}}', step: 2 },
    presenter: { hash: 'v=3&preset=lecture', step: 0 },
  });
  assert.deepEqual(presenter.shown, audience.shown, 'the presenter shows the audience\'s scene');
  assert.equal(presenter.applied.length, 1);
  assert.deepEqual(audience.applied, [], 'the audience never took the presenter\'s stale start');
  assert.equal(sentStates(presenter), 0, 'the presenter\'s start and its adopted scene are not sent');
  assert.equal(sentStates(audience), 1, 'one answer to the hello');
  const before = bus.delivered;
  bus.flush();
  assert.equal(bus.delivered, before, 'quiet once settled');
});

test('a step taken in the presenter reaches the audience once, and is not sent back', () => {
  const { bus, audience, presenter } = pair();
  const before = sentStates(audience, presenter);
  presenter.show({ hash: 'v=3&preset=ambient-only', step: 1 });
  bus.flush();
  assert.deepEqual(audience.shown, presenter.shown);
  assert.equal(sentStates(audience, presenter) - before, 1, 'one message for one step');
  assert.equal(audience.sync.counts().sent.state, 1, 'the audience sent only its hello answer');
});

test('a step taken in the audience reaches the presenter once, and is not sent back', () => {
  const { bus, audience, presenter } = pair();
  audience.show({ hash: 'v=3&preset=diffuse-only', step: 2 });
  bus.flush();
  assert.deepEqual(presenter.shown, audience.shown);
  assert.equal(presenter.sync.counts().sent.state ?? 0, 0, 'the presenter sends nothing back');
  assert.equal(audience.sync.counts().sent.state, 2, 'the hello answer and the step');
});

test('a panel pass with nothing changed (a redraw, the same preset again) sends nothing', () => {
  const { bus, audience, presenter } = pair();
  const before = sentStates(audience, presenter);
  for (let i = 0; i < 5; i++) { audience.due = true; presenter.due = true; bus.flush(); }
  assert.equal(sentStates(audience, presenter), before);
});

test('a slider dragged in the presenter: every change arrives, in order, the last one shown', () => {
  const { bus, audience, presenter } = pair();
  for (let s = 1; s <= 20; s++) {
    presenter.show({ hash: `v=3&preset=lecture&state={"material":{"shininess":${s}}}` });
    if (s % 3 === 0) bus.flush(); // some changes share a panel pass, as a fast drag does
  }
  bus.flush();
  assert.equal(audience.shown.hash, 'v=3&preset=lecture&state={"material":{"shininess":20}}');
  assert.equal(audience.sync.counts().sent.state, 1, 'the audience only answered the hello');
});

test('two changes made at once in both windows end the same in both (the later clock, then the id, wins)', () => {
  const { bus, audience, presenter } = pair();
  audience.show({ hash: 'v=3&preset=mirrored', step: 16 });
  presenter.show({ hash: 'v=3&preset=flattened', step: 17 });
  // Both panel passes run before either window hears the other.
  for (const w of [audience, presenter]) { w.due = false; w.sync.report(); }
  bus.flush();
  assert.deepEqual(audience.shown, presenter.shown, 'not swapped');
});

test('closing the presenter and opening it again: the new one opens at the audience\'s step', () => {
  const { bus, audience, presenter } = pair();
  presenter.close();
  bus.flush();
  assert.deepEqual(audience.presence, [true, false], 'the audience saw the presenter come and go');
  assert.equal(audience.sync.connected, false);
  audience.show({ hash: 'v=3&preset=two-lights', step: 6 });
  bus.flush();
  assert.equal(audience.sync.counts().sent.state, 1, 'nothing sent while no presenter is open');
  const again = fakeWindow(bus, 'presenter', { hash: 'v=3&preset=lecture', step: 0 });
  bus.flush();
  assert.deepEqual(again.shown, audience.shown);
  assert.equal(audience.sync.connected, true);
});

test('closing the audience and opening it again: the new one opens at the presenter\'s step', () => {
  const { bus, audience, presenter } = pair();
  audience.close();
  bus.flush();
  assert.equal(presenter.sync.connected, false);
  presenter.show({ hash: 'v=3&preset=per-vertex', step: 23 });
  bus.flush();
  const again = fakeWindow(bus, 'audience', { hash: 'v=3&preset=lecture', step: 0 });
  bus.flush();
  assert.deepEqual(again.shown, presenter.shown);
  assert.deepEqual(presenter.shown.hash, 'v=3&preset=per-vertex', 'the presenter kept its step');
  assert.deepEqual(again.presence, [true]);
});

test('two ordinary tabs of the page never follow each other', () => {
  const bus = fakeBus();
  const a = fakeWindow(bus, 'audience');
  const b = fakeWindow(bus, 'audience', { hash: 'v=3&preset=mirrored', step: 16 });
  bus.flush();
  a.show({ hash: 'v=3&preset=flattened', step: 17 });
  bus.flush();
  assert.deepEqual(b.shown.hash, 'v=3&preset=mirrored');
  assert.deepEqual(a.applied, []);
  assert.equal(sentStates(a, b), 0);
  assert.deepEqual(a.timers, [], 'no heartbeat without a presenter');
});

test('a window alone reads nothing of its scene per panel pass, and follows it again once a presenter opens', () => {
  const bus = fakeBus();
  const audience = fakeWindow(bus, 'audience');
  bus.flush();
  let reads = 0;
  // The doors read the fake's own field: counted through a getter.
  const original = audience.shown;
  Object.defineProperty(audience, 'shown', {
    get() { reads++; return this._shown; }, set(v) { this._shown = v; }, configurable: true,
  });
  audience._shown = original;
  for (let i = 0; i < 10; i++) audience.show({ hash: `v=3&preset=lecture&state={"material":{"shininess":${i + 2}}}` });
  reads = 0;
  for (let i = 0; i < 10; i++) { audience.due = true; bus.flush(); }
  assert.equal(reads, 0, 'no reads while alone');
  const presenter = fakeWindow(bus, 'presenter');
  bus.flush();
  assert.deepEqual(presenter.shown, audience._shown);
  audience.show(original); // back to where it started alone: a change for the presenter
  bus.flush();
  assert.deepEqual(presenter.shown, original, 'the first change after the presenter came is sent');
});

test('a presenter that vanished without a bye is noticed when its heartbeats stop, counted in ticks', () => {
  const { bus, audience, presenter } = pair();
  assert.equal(audience.timers.length, 1, 'a heartbeat once a presenter is there');
  assert.equal(audience.timers[0].ms, HEARTBEAT_MS);
  // Both beat: the audience keeps the presenter however many beats go by.
  for (let i = 0; i < 10; i++) { audience.tick(); presenter.tick(); bus.flush(); }
  assert.equal(audience.sync.connected, true);
  // The presenter crashes: no bye, no more beats.
  presenter.closed = true;
  const allowed = 1 + MISSED_BEATS; // its promise (one beat a tick) and the beats it may miss beyond it
  for (let i = 0; i < allowed + 1; i++) {
    assert.equal(audience.sync.connected, true, `still there after ${i} silent ticks`);
    audience.tick();
    bus.flush();
  }
  assert.equal(audience.sync.connected, false, 'gone after more silent ticks than allowed');
  assert.deepEqual(audience.presence, [true, false]);
  assert.equal(audience.timers[0].stopped, true, 'the heartbeat stops with no peer');
});

test('a hidden presenter asks for longer: its peer waits that many more ticks', () => {
  const { bus, audience, presenter } = pair();
  presenter.sync.visible(false);
  bus.flush();
  const allowed = Math.ceil(HIDDEN_HEARTBEAT_MS / HEARTBEAT_MS) + MISSED_BEATS;
  for (let i = 0; i < allowed; i++) audience.tick();
  bus.flush();
  assert.equal(audience.sync.connected, true, `waits ${allowed} ticks`);
  audience.tick();
  assert.equal(audience.sync.connected, false);
});

test('a press the step\'s activity took is taken by the other window only at the same step', () => {
  const { bus, audience, presenter } = pair({ audience: { step: 19 }, presenter: { step: 19 } });
  presenter.sync.pressed(1, 19);
  bus.flush();
  assert.deepEqual(audience.presses, [1]);
  presenter.sync.pressed(-1, 3);
  bus.flush();
  assert.deepEqual(audience.presses, [1], 'not at that step: ignored');
});

test('Play travels with the scene', () => {
  const { bus, audience, presenter } = pair();
  presenter.show({ playing: true });
  bus.flush();
  assert.equal(audience.shown.playing, true);
  audience.show({ playing: false, hash: 'v=3&preset=lecture&state={"transform":{"rotate":[0,40,0]}}' });
  bus.flush();
  assert.deepEqual(presenter.shown, audience.shown);
});

test('the clock is the presenter\'s: the audience keeps it for a presenter that opens again', () => {
  const { bus, audience, presenter } = pair();
  presenter.started = 1_700_000_000_000;
  presenter.sync.clockStarted();
  bus.flush();
  assert.equal(audience.started, 1_700_000_000_000);
  audience.started = 5; // an audience's own copy never overrides the presenter's
  audience.tick();
  bus.flush();
  assert.equal(presenter.started, 1_700_000_000_000);
  presenter.close();
  bus.flush();
  audience.started = 1_700_000_000_000;
  const again = fakeWindow(bus, 'presenter');
  bus.flush();
  assert.equal(again.started, 1_700_000_000_000);
});

test('a window that plays another lecture is sent the lecture, plays it, then shows the step', () => {
  const mine = { format: 'phong-lecture', version: 1, title: 'Mine', steps: [{ scene: 'v=3&preset=mirrored' }] };
  const builtin = { format: 'phong-lecture', version: 1, title: 'Tour', steps: [] };
  const { bus, audience, presenter } = pair({
    audience: { lecture: mine, source: 'file', step: 0, hash: 'v=3&preset=mirrored' },
    presenter: { lecture: builtin, source: 'builtin', step: 4 },
  });
  bus.flush();
  assert.deepEqual(presenter.adopted, ['file']);
  assert.equal(presenter.active.lecture.title, 'Mine');
  assert.deepEqual(presenter.shown, audience.shown);
  // Now the same lecture on both: a step is just a step.
  presenter.show({ step: 0, hash: 'v=3&preset=mirrored&state={"material":{"shininess":3}}' });
  bus.flush();
  assert.equal(audience.shown.hash, presenter.shown.hash);
  assert.equal(audience.sync.counts().sent.lecture, 1, 'the lecture was sent once');
});

test('a lecture opened in one window reaches the other, even one whose first step is the scene shown', () => {
  const tour = { format: 'phong-lecture', version: 1, title: 'Tour', steps: [{ scene: 'v=3&preset=lecture' }] };
  const { bus, audience, presenter } = pair({ audience: { lecture: tour }, presenter: { lecture: tour } });
  const mine = { format: 'phong-lecture', version: 1, title: 'Mine', steps: [{ scene: 'v=3&preset=lecture' }] };
  presenter.active = { source: 'file', lecture: mine }; // opened from a file: the same step 1, the same scene
  presenter.due = true;
  bus.flush();
  assert.equal(audience.active.lecture.title, 'Mine');
  assert.deepEqual(audience.adopted, ['file']);
});

test('a lecture that cannot be read is not played, and its step is not shown', () => {
  const mine = { format: 'phong-lecture', title: 'Mine', steps: [] };
  const { bus, audience, presenter } = pair({ audience: { lecture: mine, source: 'file' }, presenter: { lecture: mine, source: 'file' } });
  presenter.active = { source: 'link', lecture: { broken: true } }; // what the audience's adopt door rejects
  presenter.show({ step: 5, hash: 'v=3&preset=high-shininess' });
  bus.flush();
  assert.equal(audience.sync.counts().sent['want-lecture'], 1, 'the audience asked for the lecture');
  assert.notEqual(audience.shown.hash, 'v=3&preset=high-shininess', 'the step of a lecture it could not play');
  assert.equal(audience.active.lecture, mine);
  assert.deepEqual(audience.adopted, []);
});

test('an unrequested lecture is never played', () => {
  const { bus, audience, presenter } = pair();
  bus.inject({ type: 'lecture', id: 'x', role: 'presenter', to: audience.id, source: 'file', data: { steps: [] } });
  bus.inject({ type: 'lecture', id: 'y', role: 'audience', to: presenter.id, source: 'file', data: { steps: [] } });
  bus.flush();
  assert.deepEqual(audience.adopted, []);
  assert.deepEqual(presenter.adopted, []);
});

test('messages that are not ours are ignored, never thrown on, and change nothing', () => {
  const { bus, audience, presenter } = pair();
  const shown = structuredClone(audience.shown);
  const state = { type: 'state', id: 'intruder', role: 'presenter', seq: 1e6, step: 3, playing: false, hash: 'v=3&preset=flattened' };
  const poisoned = Object.create(null);
  Object.defineProperty(poisoned, 'type', { get() { throw new Error('boom'); }, enumerable: true });
  const bad = [
    null, undefined, 0, 'state', [], [state], true, NaN,
    { type: 'nonsense', id: 'x', role: 'presenter' },
    { ...state, type: 'State' },
    { ...state, id: '' }, { ...state, id: 'x'.repeat(65) }, { ...state, id: 7 },
    { ...state, role: 'student' }, { ...state, role: undefined },
    { ...state, hash: 5 }, { ...state, hash: 'x'.repeat(20000) },
    { ...state, step: -1 }, { ...state, step: 1.5 }, { ...state, step: NaN }, { ...state, step: '3' }, { ...state, step: Infinity },
    { ...state, seq: -1 }, { ...state, seq: 'many' },
    { ...state, playing: 'yes' },
    { ...state, lecture: 'tour' }, { ...state, lecture: { source: 'evil', fingerprint: 'abc' } },
    { ...state, to: 42 },
    { type: 'press', id: 'x', role: 'presenter', delta: 5, at: 0 },
    { type: 'press', id: 'x', role: 'presenter', delta: 1, at: -2 },
    { type: 'want-lecture', id: 'x', role: 'presenter' },
    { type: 'lecture', id: 'x', role: 'presenter', source: 'file', data: 'not an object' },
    JSON.parse('{"type":"state","__proto__":{"polluted":true},"id":"x","role":"presenter"}'),
    poisoned,
  ];
  bad.forEach((data, i) => assert.equal(readMessage(data), null, `bad message ${i}`));
  for (const data of bad) bus.inject(data);
  assert.doesNotThrow(() => bus.flush());
  assert.deepEqual(audience.shown, shown);
  assert.equal(/** @type {any} */ ({}).polluted, undefined);
  assert.equal(presenter.sync.connected, true);
});

test('a window ignores its own messages and messages meant for another window', () => {
  const bus = fakeBus();
  const audience = fakeWindow(bus, 'audience');
  bus.flush();
  bus.inject({ type: 'state', id: 'p', role: 'presenter', to: 'someone-else', seq: 9, step: 3, playing: false, hash: 'v=3&preset=flattened' });
  bus.flush();
  assert.deepEqual(audience.applied, []);
  assert.equal(audience.sync.connected, false, 'a message to someone else says nothing of presence');
});

test('a closed window sends nothing more', () => {
  const { bus, audience, presenter } = pair();
  presenter.close();
  bus.flush();
  const sent = presenter.sync.counts().sent;
  presenter.sync.report();
  presenter.sync.pressed(1, 0);
  presenter.sync.visible(false);
  assert.deepEqual(presenter.sync.counts().sent, sent);
  assert.equal(sent.bye, 1);
  assert.equal(audience.sync.connected, false);
});

test('a fingerprint tells two lectures apart and is the same for the same text', () => {
  assert.equal(fingerprint('{"a":1}'), fingerprint('{"a":1}'));
  assert.notEqual(fingerprint('{"a":1}'), fingerprint('{"a":2}'));
  assert.match(fingerprint(''), /^[0-9a-f]{8}$/);
  assert.equal(fingerprint(''), '811c9dc5', 'FNV-1a of nothing is its offset basis');
});

test('the clock reads m:ss, then h:mm:ss from an hour, and 0:00 for nonsense', () => {
  assert.equal(elapsedText(0), '0:00');
  assert.equal(elapsedText(999), '0:00');
  assert.equal(elapsedText(61_000), '1:01');
  assert.equal(elapsedText(59 * 60_000 + 59_999), '59:59');
  assert.equal(elapsedText(3600_000 + 5 * 60_000 + 7_000), '1:05:07');
  for (const bad of [-5, NaN, Infinity]) assert.equal(elapsedText(bad), '0:00');
});

test('the presenter view opens this page with its query and hash, plus ?presenter, without ?present', () => {
  assert.equal(presenterUrl('https://x.org/c/phong/?present&lecture=l.json#v=3&preset=mirrored'),
    'https://x.org/c/phong/?presenter&lecture=l.json#v=3&preset=mirrored');
  assert.equal(presenterUrl('http://127.0.0.1:5/#v=3&preset=lecture'), 'http://127.0.0.1:5/?presenter#v=3&preset=lecture');
  assert.equal(presenterUrl('http://127.0.0.1:5/?presenter&theme=light'), 'http://127.0.0.1:5/?presenter&theme=light');
  assert.equal(readPresenterQuery('?presenter&lecture=x.json'), true);
  assert.equal(readPresenterQuery('?present'), false);
});

test('the presenter window is told the opener\'s language only when it would not pick it by itself', (t) => {
  t.after(() => setLanguage(SOURCE));
  /** A window with this stored choice and these browser languages. @param {string|null} stored @param {string[]} languages */
  const view = (stored, languages) => /** @type {Window} */ (/** @type {unknown} */ ({
    localStorage: { getItem: (key) => (key === LANGUAGE_KEY ? stored : null) }, navigator: { languages },
  }));
  setLanguage('es');
  assert.equal(openerLanguage(view(null, ['en-US'])), 'es', '?lang=es in an English browser: told');
  assert.equal(openerLanguage(view('es', ['en-US'])), null, 'the stored choice: the window picks it too');
  assert.equal(openerLanguage(view(null, ['es-MX', 'en'])), null, 'the browser\'s language: the window picks it too');
  const refusing = /** @type {Window} */ (/** @type {unknown} */ ({ get localStorage() { throw new Error('denied'); }, navigator: { languages: ['de'] } }));
  assert.equal(openerLanguage(refusing), 'es', 'storage refused: the browser decides, and it would pick German');
  setLanguage('rtl');
  assert.equal(openerLanguage(view(null, ['en'])), 'rtl', 'a test locale comes only from ?lang=');
  setLanguage(SOURCE);
  assert.equal(openerLanguage(view(null, ['en'])), null);
  assert.equal(presenterUrl('http://127.0.0.1:5/?lang=de&present#v=3&preset=lecture', 'es'), 'http://127.0.0.1:5/?presenter&lang=es#v=3&preset=lecture');
  assert.equal(presenterUrl('http://127.0.0.1:5/#v=3&preset=lecture', 'de'), 'http://127.0.0.1:5/?presenter&lang=de#v=3&preset=lecture');
});
