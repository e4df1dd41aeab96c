/// <reference types="vitest/config" />
// Vite: the chapter page, the iframe embed page and the script-tag embed, built as one static site.
// Pages live in src/pages (the project's top level is fixed); the site works from any sub-path (base './').
import { defineConfig } from 'vite';
import { resolve } from 'node:path';
import { chapterPlugin } from './src/content/vite-plugin.ts';
import { precompressPlugin } from './src/content/precompress.ts';

const root = resolve(import.meta.dirname, 'src/pages');

export default defineConfig({
  root,
  base: './',
  // The chapter page's content: chapters/*.md rendered at build time (and on every change in dev); and, after a build,
  // a Brotli copy of each text file for hosts that send precompressed files (src/content/precompress.ts).
  plugins: [chapterPlugin({ dir: resolve(import.meta.dirname, 'chapters') }), precompressPlugin()],
  publicDir: resolve(import.meta.dirname, 'public'),
  build: {
    outDir: resolve(import.meta.dirname, 'dist'),
    emptyOutDir: true,
    target: 'es2022',
    rollupOptions: {
      input: {
        index: resolve(root, 'index.html'),
        embed: resolve(root, 'embed.html'),
        'tg-embed': resolve(import.meta.dirname, 'src/embed/tg-embed.ts'),
      },
      output: {
        // The script-tag embed keeps a stable, documented name; everything else is content-hashed.
        entryFileNames: (chunk) => (chunk.name === 'tg-embed' ? 'embed/tg-embed.js' : 'assets/[name]-[hash].js'),
      },
    },
  },
  test: {
    projects: [
      {
        extends: true,
        test: { name: 'node', include: ['tests/math/**/*.test.ts', 'tests/content/**/*.test.ts', 'tests/tools/**/*.test.ts', 'tests/embed/**/*.test.ts'], environment: 'node', root: import.meta.dirname },
      },
      {
        extends: true,
        test: {
          name: 'browser',
          include: ['tests/browser/**/*.test.ts'],
          environment: 'node',
          root: import.meta.dirname,
          globalSetup: ['tests/browser/global-setup.ts'],
          testTimeout: 120_000,
          hookTimeout: 300_000,
          fileParallelism: false,
        },
      },
    ],
  },
});
