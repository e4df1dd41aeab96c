// A build step: every text file of the built site gets a Brotli copy beside it (NAME.br, quality 11), for hosts that
// send a precompressed copy when the browser accepts it (nginx's brotli_static, Caddy's `precompressed`; Netlify and
// Cloudflare Pages compress with Brotli by themselves). The page tests and `npm run bench:pages` serve them so
// (tests/browser/server.ts). The chapter's HTML, 1.3 MB of KaTeX markup, is 73 KB with gzip and 41 KB with Brotli.
import { readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { extname, join, resolve } from 'node:path';
import { brotliCompressSync, constants } from 'node:zlib';
import type { Plugin } from 'vite';

/** The kinds of file worth compressing (fonts and pictures are compressed already). */
export const COMPRESSIBLE = new Set(['.html', '.js', '.mjs', '.css', '.json', '.svg', '.txt', '.ttf', '.webmanifest']);
/** Smaller files are sent as they are: a compressed copy would save less than a packet. */
const MIN_BYTES = 1024;

/** The Brotli copy of `body` (as the build writes it). */
export function brotli(body: Buffer): Buffer {
  return brotliCompressSync(body, {
    params: { [constants.BROTLI_PARAM_QUALITY]: 11, [constants.BROTLI_PARAM_SIZE_HINT]: body.length, [constants.BROTLI_PARAM_MODE]: constants.BROTLI_MODE_TEXT },
  });
}

/** Writes NAME.br beside every compressible file under `dir` of at least MIN_BYTES; returns how many. */
export function precompressDir(dir: string): number {
  let n = 0;
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    const info = statSync(path);
    if (info.isDirectory()) n += precompressDir(path);
    else if (COMPRESSIBLE.has(extname(name)) && info.size >= MIN_BYTES) {
      writeFileSync(`${path}.br`, brotli(readFileSync(path)));
      n++;
    }
  }
  return n;
}

/** The Vite plugin: after a build has written its files, their Brotli copies. */
export function precompressPlugin(): Plugin {
  let outDir = '';
  return {
    name: 'tg-precompress',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    closeBundle() {
      precompressDir(outDir);
    },
  };
}
