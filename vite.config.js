import { readFileSync, readdirSync } from 'node:fs';
import { defineConfig } from 'vite';
import katex from 'katex';
import { FluentBundle, FluentResource } from '@fluent/bundle';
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

/**
 * The file:// box's words (index.html's last script, which runs where the page's module cannot, so it
 * cannot ask src/i18n/): every language's `embed-file-warning` from src/locales/<language>/embed.ftl,
 * formatted here in node, put into the script as a map language → [heading, text], the text with
 * {link} and {command} where the script puts the link and the command.
 */
function fileWarningWords() {
  const locales = new URL('./src/locales/', import.meta.url);
  const marker = '/* file-warning */ {}';
  return {
    name: 'file-warning-words',
    transformIndexHtml(html) {
      if (!html.includes(marker)) return html;
      /** @type {Record<string, [string, string]>} */
      const texts = {};
      for (const language of readdirSync(locales).sort()) {
        let source;
        try { source = readFileSync(new URL(`${language}/embed.ftl`, locales), 'utf8'); } catch { continue; }
        const bundle = new FluentBundle(language, { useIsolating: false });
        bundle.addResource(new FluentResource(source));
        const message = bundle.getMessage('embed-file-warning');
        if (!message?.value || !message.attributes.heading) continue;
        texts[language] = [
          bundle.formatPattern(message.attributes.heading),
          bundle.formatPattern(message.value, { link: '{link}', command: '{command}' }),
        ];
      }
      // Inside a <script>: no "</" may end it early.
      return html.replace(marker, JSON.stringify(texts).replace(/</g, '\\u003c'));
    },
  };
}

/**
 * The message files (src/locales/…/*.ftl?raw, src/i18n/catalog.js) without their comments: a comment is
 * for translators, and a line that starts with # is always one in Fluent (a pattern's next lines are
 * indented), so the page carries only the messages. The files themselves keep their comments.
 * @returns {import('vite').Plugin}
 */
function messagesWithoutComments() {
  return {
    name: 'messages-without-comments',
    enforce: 'pre',
    load(id) {
      if (!/\.ftl\?raw$/.test(id)) return null;
      const text = readFileSync(id.replace(/\?raw$/, ''), 'utf8');
      return `export default ${JSON.stringify(text.split('\n').filter((line) => !line.startsWith('#')).join('\n'))};`;
    },
  };
}

// vite.single.config.js builds on this config (mergeConfig): what changes here changes in both builds.
export default defineConfig({
  // Relative asset URLs: the built site works from any sub-path, and from a plain folder.
  base: './',
  plugins: [typesetEquation(), fileWarningWords(), messagesWithoutComments()],
  optimizeDeps: { include: ['gl-matrix'] },
  build: { outDir: 'dist', assetsInlineLimit: 0 },
});
