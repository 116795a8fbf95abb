// The layout in German (tests/browser/locale-layout.js): its long compound words, which no test locale has.
import { layoutTests } from './locale-layout.js';

layoutTests('de');
