// The layout in the long test locale (tests/browser/locale-layout.js).
import { layoutTests } from './locale-layout.js';

layoutTests('long');
