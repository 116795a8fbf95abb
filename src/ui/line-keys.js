// The keys beside the normals' and the axes' switches: which colour is which line, in the colours the
// overlays draw (src/core/colors.js).
import { t } from '../i18n/i18n.js';
import { h } from './dom.js';
import { LINE_COLORS } from '../core/colors.js';
import { swatch } from './swatch.js';

/** @returns {Node[]} */
export const normalsKey = () => [h('span', { class: 'hint' }, swatch(LINE_COLORS.correct), ` ${t('controls-key-correct')}, `, swatch(LINE_COLORS.naive), ` ${t('controls-key-naive')}`)];

/** @returns {Node[]} */
export const axesKey = () => [h('span', { class: 'hint' }, 'x ', swatch(LINE_COLORS.axes[0]), ' y ', swatch(LINE_COLORS.axes[1]), ' z ', swatch(LINE_COLORS.axes[2]),
  `; ${t('controls-key-axes')}`)];
