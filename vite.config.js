import { defineConfig } from 'vite';

export default defineConfig({
  // Relative asset URLs: the built site works from any sub-path, and from a plain folder.
  base: './',
  optimizeDeps: { include: ['gl-matrix'] },
  build: { outDir: 'dist', assetsInlineLimit: 0 },
});
