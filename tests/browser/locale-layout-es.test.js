// The layout in Spanish (tests/browser/locale-layout.js): real words, as a translator wrote them.
import { layoutTests } from './locale-layout.js';

layoutTests('es');
