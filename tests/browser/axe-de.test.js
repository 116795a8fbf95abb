// axe-core's rules over the page in German, in every setup and both themes (tests/browser/axe.js).
import { after, before } from 'node:test';
import { axeTests } from './axe.js';
import { startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

axeTests(() => session, 'de');
