import { defineConfig } from 'vite';
import katex from 'katex';
import { ALL_TEX } from './src/ui/equation-source.js';

/**
 * `virtual:typeset-equation`: KaTeX's HTML for every piece of the equation, made in node when the page
 * is served or built, so the page ships the HTML (and KaTeX's CSS and fonts) but not KaTeX's 270 kB of
 * JavaScript, and typesets nothing before its first frame. A piece KaTeX rejects maps to null and
 * the page shows its plain text; the build says which.
 */
function typesetEquation() {
  const id = 'virtual:typeset-equation';
  return {
    name: 'typeset-equation',
    resolveId: (source) => (source === id ? `\0${id}` : null),
    load(resolved) {
      if (resolved !== `\0${id}`) return null;
      const html = {};
      for (const tex of ALL_TEX) {
        try {
          html[tex] = katex.renderToString(tex, { displayMode: false, throwOnError: true });
        } catch (error) {
          this.warn(`KaTeX could not typeset ${tex}: ${error.message}`);
          html[tex] = null;
        }
      }
      return `export default ${JSON.stringify(html)};`;
    },
  };
}

// vite.single.config.js builds on this config (mergeConfig): what changes here changes in both builds.
export default defineConfig({
  // Relative asset URLs: the built site works from any sub-path, and from a plain folder.
  base: './',
  plugins: [typesetEquation()],
  optimizeDeps: { include: ['gl-matrix'] },
  build: { outDir: 'dist', assetsInlineLimit: 0 },
});
