// `npm run build`'s second pass: the whole page as one HTML file, dist/phong-lighting.html, with its
// JavaScript, CSS, shaders (already strings, `?raw`) and KaTeX's fonts inlined, so that it works opened
// from disk (file://, where Chrome blocks module scripts loaded from files) and from any plain file
// server, with no request but its own. It is the normal build (vite.config.js, merged: the same
// plugins and settings) plus vite-plugin-singlefile, and writes only that file: dist/ is not emptied,
// so the multi-file build that ran before stays beside it.
import { defineConfig, mergeConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import baseConfig from './vite.config.js';

export const SINGLE_FILE = 'phong-lighting.html';

/**
 * The KaTeX fonts the page's typeset equation uses: KaTeX runs at build time only, on equation-source.js'
 * pieces (ALL_TEX), so this is known before the page runs. tests/browser/single-file.test.js typesets
 * every piece in the browser and checks that the faces it loads are these, and no others.
 */
export const KATEX_FONTS = Object.freeze(['KaTeX_Main-Regular', 'KaTeX_Main-Italic', 'KaTeX_Main-Bold', 'KaTeX_Math-Italic',
  'KaTeX_SansSerif-Regular', 'KaTeX_Size1-Regular']);

/**
 * KaTeX's CSS gives each of its 20 fonts an @font-face with three sources, woff2, woff and ttf; inlined, all
 * of them would make the file about five times the size of the fonts the page uses. Every browser that runs
 * WebGL2 reads woff2, so the single file keeps only that source, and only for KATEX_FONTS: the other faces
 * are removed whole (the multi-file build keeps them all; a browser fetches only the faces it uses). A
 * KaTeX whose CSS no longer has this shape, or lacks one of KATEX_FONTS, stops the build rather than
 * inlining fonts nobody loads or dropping one the page needs.
 */
function katexWoff2Only() {
  const katexCss = /[\\/]katex[\\/]dist[\\/]katex(?:\.min)?\.css$/;
  const otherSource = /,\s*url\([^)]*\.(?:woff|ttf)\)\s*format\(["'](?:woff|truetype)["']\)/g;
  const fontOf = (face) => /url\([^)]*?([\w-]+)\.woff2\)/.exec(face)?.[1];
  return {
    name: 'katex-woff2-only',
    enforce: 'pre',
    transform(code, id) {
      if (!katexCss.test(id.split('?')[0])) return null;
      const faces = code.match(/@font-face\s*\{[^}]*\}/g) ?? [];
      const kept = code.replace(otherSource, '').replace(/@font-face\s*\{[^}]*\}/g, (face) => (KATEX_FONTS.includes(fontOf(face)) ? face : ''));
      const left = kept.match(/@font-face\s*\{[^}]*\}/g) ?? [];
      const woff2Only = (face) => /url\([^)]*\.woff2\)\s*format\(["']woff2["']\)\s*[;}]/.test(face) && !/\.(?:woff|ttf)\)/.test(face);
      const missing = KATEX_FONTS.filter((font) => !left.some((face) => fontOf(face) === font));
      if (faces.length === 0 || !left.every(woff2Only) || missing.length > 0) {
        this.error(`katex-woff2-only: ${id} does not have the @font-face sources this plugin expects (woff2, woff, ttf)` +
          `${missing.length ? `; no face for ${missing.join(', ')}` : ''}`);
      }
      return { code: kept, map: null };
    },
  };
}

/**
 * No render worker in the single file: inlined (Vite's `?worker&inline`, a Blob of its code) it made the
 * file 617 kB, over single-file.test.js' MAX_BYTES, for the second copy of the renderer it carries. The
 * file's page draws on its own canvas, the fallback (src/render/worker-graphics.js); the site has the worker.
 */
function noRenderWorker() {
  const id = '\0no-render-worker';
  return {
    name: 'no-render-worker',
    enforce: 'pre',
    resolveId: (source) => (/render-worker\.js\?worker$/.test(source) ? id : null),
    load: (resolved) => (resolved === id
      ? 'export default class { constructor() { throw new Error("the single file draws on the page"); } }' : null),
  };
}

/** Stops the build if anything but the one HTML file was written (an asset the plugin could not inline). */
function onlyTheSingleFile() {
  return {
    name: 'only-the-single-file',
    writeBundle(_options, bundle) {
      const others = Object.keys(bundle).filter((name) => name !== SINGLE_FILE);
      if (!(SINGLE_FILE in bundle) || others.length > 0) {
        this.error(`the single-file build wrote ${Object.keys(bundle).join(', ')}; it should write only ${SINGLE_FILE}`);
      }
    },
  };
}

export default mergeConfig(baseConfig, defineConfig({
  // vite-plugin-singlefile's recommended config inlines every asset whatever its size (it replaces
  // the multi-file build's assetsInlineLimit: 0), puts the CSS in one file and turns code splitting off.
  plugins: [katexWoff2Only(), noRenderWorker(), viteSingleFile({ outputFileName: SINGLE_FILE }), onlyTheSingleFile()],
  // Nothing is copied beside the file: it must not need anything beside it.
  publicDir: false,
  build: { emptyOutDir: false },
}));
