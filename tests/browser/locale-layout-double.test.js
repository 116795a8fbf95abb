// The layout in the double test locale (tests/browser/locale-layout.js).
import { layoutTests } from './locale-layout.js';

layoutTests('double');
