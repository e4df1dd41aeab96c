// Vite plugin: renders chapters/ into the chapter page (dev and build, sent as ASCII), ships KaTeX's CSS with woff2
// fonts only and (in a build) only the rules the chapter's markup can match, preloads the first screen's two faces,
// and adds the tiny boot script (the part that must run before first paint, and the rest of the chapter's faces
// asked for right after it).
//
// Content errors fail `vite build` with file:line; in dev they are shown on the page. TG_CONTENT_ERRORS=warn turns
// them into warnings for a build of a chapter that is still being written.
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import type { Plugin, ResolvedConfig } from 'vite';
import { renderChapter, renderToc, type Chapter } from './render.ts';
import { escapeHtml } from './math.ts';
import { CHAPTER_FACES, faceDescriptors, FIRST_SCREEN_FACES } from './katex-faces.ts';
import { placeYields, YIELD_SOURCE } from './parser-yields.ts';
import { asciiHtml } from './ascii-html.ts';
import { classesIn, pruneRules } from './css-prune.ts';

export interface ChapterPluginOptions {
  /** Folder of the chapter's *.md files. */
  dir: string;
}

/** Classic scripts sent as ONE blocking script (the CSP forbids inline ones, and each extra blocking request delays
 *  the first paint), each with its own job: the remembered theme and the first layout in slices, which must run
 *  before first paint, and the chapter's KaTeX faces, asked for right after it. */
const BOOT_SOURCES = ['../app/theme-boot.js', '../app/reveal-boot.js', '../app/fonts-boot.js'].map((f) => resolve(import.meta.dirname, f));
const BOOT_DEV_URL = '/@tg/boot.js';
const YIELD_DEV_URL = '/@tg/yield.js';
const FACES_SLOT = '/*tg:faces*/ []';

/** The boot sources joined, without their whole-line comments (they are read here, not by the browser), with the
 *  chapter's KaTeX faces (src/content/katex-faces.ts) filled in for fonts-boot.js. */
export function bootSource(): string {
  const source = BOOT_SOURCES.map((f) => readFileSync(f, 'utf8').replace(/^[ \t]*\/\/.*\n/gm, '')).join('\n');
  if (!source.includes(FACES_SLOT)) throw new Error(`[tg-chapter] the boot scripts have no ${FACES_SLOT} for the chapter's faces`);
  return source.replace(FACES_SLOT, JSON.stringify(CHAPTER_FACES.map(faceDescriptors)));
}

/** Keeps only the woff2 source of each KaTeX @font-face (every browser that runs this page reads woff2). */
export function woff2Only(css: string): string {
  return css.replace(/,\s*url\([^)]*\.woff\)\s*format\(["']woff["']\)/g, '').replace(/,\s*url\([^)]*\.ttf\)\s*format\(["']truetype["']\)/g, '');
}

export function chapterPlugin(options: ChapterPluginOptions): Plugin[] {
  const dir = resolve(options.dir);
  let config: ResolvedConfig;
  let cached: Chapter | null = null;
  let bootFile = '';
  let yieldFile = '';
  const chapter = () => (cached ??= renderChapter(dir));
  const lenient = process.env.TG_CONTENT_ERRORS === 'warn';
  let building = false;

  return [
    {
      name: 'tg-chapter:katex-css',
      enforce: 'pre',
      config: () => ({
        // The CSP (font-src from default-src 'self') refuses data: fonts, so fonts are never inlined.
        build: { assetsInlineLimit: (file: string) => (/\.(woff2?|ttf|otf)$/.test(file) ? false : undefined) },
      }),
      configResolved(resolved) {
        building = resolved.command === 'build';
      },
      transform(code, id) {
        if (!/[\\/]katex[\\/]dist[\\/]katex(\.min)?\.css($|\?)/.test(id)) return null;
        // In a build, without the rules for markup the chapter lacks (src/content/css-prune.ts); in dev the chapter
        // changes under the server, so KaTeX's stylesheet is served whole.
        const css = woff2Only(code);
        if (!building) return { code: css, map: null };
        const c = chapter();
        return { code: pruneRules(css, classesIn(c.html + renderToc(c.toc))).css, map: null };
      },
    },
    {
      // In dev, a page's `<script src="../app/main.ts">` would resolve above the root (src/pages): serve it via /@fs/.
      name: 'tg-chapter:dev-paths',
      apply: 'serve',
      transformIndexHtml: {
        order: 'pre',
        handler(html, ctx) {
          const dirOfPage = dirname(ctx.filename);
          return html.replace(/(<script\b[^>]*\bsrc=")(\.\.\/[^"]+)(")/g, (_m, a: string, src: string, b: string) => `${a}/@fs${resolve(dirOfPage, src)}${b}`);
        },
      },
    },
    {
      name: 'tg-chapter',
      configResolved(resolved) {
        config = resolved;
      },
      buildStart() {
        cached = null;
        for (const file of chapter().files) this.addWatchFile(file);
        for (const file of BOOT_SOURCES) this.addWatchFile(file);
        if (config.command === 'build') {
          const emitScript = (name: string, source: string): string => {
            const fileName = `assets/${name}-${createHash('sha256').update(source).digest('base64url').slice(0, 8)}.js`;
            this.emitFile({ type: 'asset', fileName, source });
            return fileName;
          };
          bootFile = emitScript('boot', bootSource());
          yieldFile = emitScript('yield', YIELD_SOURCE);
        }
      },
      configureServer(server) {
        server.watcher.add(dir);
        const onChange = (file: string) => {
          if (!resolve(file).startsWith(dir) || !file.endsWith('.md')) return;
          cached = null;
          server.ws.send({ type: 'full-reload' });
        };
        server.watcher.on('change', onChange);
        server.watcher.on('add', onChange);
        server.watcher.on('unlink', onChange);
        server.middlewares.use(BOOT_DEV_URL, (_req, res) => {
          res.setHeader('Content-Type', 'text/javascript; charset=utf-8');
          res.end(bootSource());
        });
        server.middlewares.use(YIELD_DEV_URL, (_req, res) => {
          res.setHeader('Content-Type', 'text/javascript; charset=utf-8');
          res.end(YIELD_SOURCE);
        });
      },
      transformIndexHtml: {
        order: 'post',
        handler(html, ctx) {
          if (!html.includes('<!--tg:chapter-->')) return html;
          const dev = !ctx.bundle;
          const c = chapter();
          let body = placeYields(c.html, dev ? YIELD_DEV_URL : `./${yieldFile}`);
          if (c.errors.length) {
            const report = `The chapter has ${c.errors.length} problem${c.errors.length > 1 ? 's' : ''}:\n  ${c.errors.join('\n  ')}`;
            if (!dev && !lenient) throw new Error(`${report}\n(set TG_CONTENT_ERRORS=warn to build anyway)`);
            config.logger.warn(report);
            if (dev) body = `<div class="build-errors" role="alert"><pre>${escapeHtml(report)}</pre></div>\n${body}`;
          }
          if (c.files.length === 0) config.logger.warn(`[tg-chapter] no chapter files in ${dir}`);
          for (const w of c.warnings) config.logger.warn(`[tg-chapter] ${w}`);

          const toc = renderToc(c.toc);
          const out = html.split('<!--tg:chapter-->').join(body).split('<!--tg:toc-->').join(toc);

          const head: string[] = [`<script src="${dev ? BOOT_DEV_URL : `./${bootFile}`}"></script>`];
          if (ctx.bundle) {
            for (const face of FIRST_SCREEN_FACES) {
              const asset = Object.keys(ctx.bundle).find((f) => new RegExp(`(^|/)${face}-[\\w-]+\\.woff2$`).test(f));
              if (asset) head.push(`<link rel="preload" href="./${asset}" as="font" type="font/woff2" crossorigin>`);
              else config.logger.warn(`[tg-chapter] no ${face}.woff2 in the bundle to preload`);
            }
          }
          // Right after the CSP meta, before any stylesheet: the theme must be set before first paint. The page goes out
          // as ASCII (ascii-html.ts: its 1.3 MB decode on the browser's fast path).
          return asciiHtml(out.replace(/(<meta http-equiv="Content-Security-Policy"[^>]*>)/, (m) => `${m}\n    ${head.join('\n    ')}`));
        },
      },
    },
  ];
}
