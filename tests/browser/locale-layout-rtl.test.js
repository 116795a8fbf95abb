// The layout in the rtl test locale (tests/browser/locale-layout.js).
import { layoutTests } from './locale-layout.js';

layoutTests('rtl');
