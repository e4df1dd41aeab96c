// A small static server for the built site: serves dist/ at / and under a sub-path, with the CSP and COOP, and
// compressed: the build's Brotli copy (NAME.br, src/content/precompress.ts) when the browser accepts Brotli, as the
// hosts the site is meant for do, else gzip.
import { createServer, type Server, type IncomingMessage, type ServerResponse } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { gzipSync } from 'node:zlib';
import { COMPRESSIBLE } from '../../src/content/precompress.ts';

export const CSP = "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:";
/** The pages open in a browsing-context group of their own: no other site's window keeps a handle on them, and the
 * browser gives them a renderer process of their own (so nothing left over from the page before shares their main
 * thread). public/_headers asks the same of Netlify and Cloudflare Pages (tests/embed/headers.test.ts). */
export const COOP = 'same-origin';

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.webp': 'image/webp',
  '.jpg': 'image/jpeg',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.webmanifest': 'application/manifest+json',
};

export interface StaticServerOptions {
  /** Folder to serve. */
  dir: string;
  /** URL prefixes the folder is mounted at, e.g. ['/', '/course/book/']. */
  mounts?: string[];
  /** Send the Content-Security-Policy header (default true). */
  csp?: boolean;
  /** Send the build's Brotli copies to browsers that accept Brotli (default true; false: gzip only). */
  brotli?: boolean;
  /** Extra handler tried first; return true when it answered. */
  extra?: (req: IncomingMessage, res: ServerResponse) => boolean | Promise<boolean>;
}

export interface RunningServer {
  url: string;
  port: number;
  close(): Promise<void>;
}

export async function startStaticServer(options: StaticServerOptions): Promise<RunningServer> {
  const root = resolve(options.dir);
  const mounts = (options.mounts ?? ['/']).map((m) => (m.endsWith('/') ? m : `${m}/`)).sort((a, b) => b.length - a.length);
  const cache = new Map<string, Buffer>();

  const server: Server = createServer(async (req, res) => {
    try {
      if (options.extra && (await options.extra(req, res))) return;
      const url = new URL(req.url ?? '/', 'http://localhost');
      const mount = mounts.find((m) => url.pathname.startsWith(m) || `${url.pathname}/` === m);
      if (!mount) return send(res, 404, 'text/plain; charset=utf-8', Buffer.from('not found'));
      if (`${url.pathname}/` === mount) {
        res.writeHead(301, { Location: mount });
        return void res.end();
      }
      let rel = decodeURIComponent(url.pathname.slice(mount.length));
      if (rel === '' || rel.endsWith('/')) rel += 'index.html';
      const file = normalize(join(root, rel));
      if (file !== root && !file.startsWith(root + sep)) return send(res, 403, 'text/plain; charset=utf-8', Buffer.from('forbidden'));
      const info = await stat(file).catch(() => null);
      if (!info || !info.isFile()) return send(res, 404, 'text/plain; charset=utf-8', Buffer.from('not found'));
      const ext = extname(file);
      const headers: Record<string, string> = {
        'Content-Type': TYPES[ext] ?? 'application/octet-stream',
        'Cache-Control': /\/assets\//.test(file) ? 'public, max-age=31536000, immutable' : 'no-cache',
        'X-Content-Type-Options': 'nosniff',
      };
      if (options.csp !== false && ext === '.html') headers['Content-Security-Policy'] = CSP;
      if (ext === '.html') headers['Cross-Origin-Opener-Policy'] = COOP;
      const accepts = String(req.headers['accept-encoding'] ?? '');
      if (options.brotli !== false && /\bbr\b/.test(accepts) && COMPRESSIBLE.has(ext)) {
        const br = await readFile(`${file}.br`).catch(() => null);
        if (br) {
          headers['Content-Encoding'] = 'br';
          headers['Vary'] = 'Accept-Encoding';
          return send(res, 200, headers, br, req.method === 'HEAD');
        }
      }
      if (/\bgzip\b/.test(accepts) && COMPRESSIBLE.has(ext)) {
        let gz = cache.get(file);
        if (!gz) cache.set(file, (gz = gzipSync(await readFile(file))));
        headers['Content-Encoding'] = 'gzip';
        headers['Vary'] = 'Accept-Encoding';
        return send(res, 200, headers, gz, req.method === 'HEAD');
      }
      return send(res, 200, headers, await readFile(file), req.method === 'HEAD');
    } catch (error) {
      send(res, 500, 'text/plain; charset=utf-8', Buffer.from(String(error)));
    }
  });

  await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
  const address = server.address();
  const port = typeof address === 'object' && address ? address.port : 0;
  return {
    url: `http://127.0.0.1:${port}/`,
    port,
    close: () => new Promise<void>((done) => server.close(() => done())),
  };
}

function send(res: ServerResponse, status: number, headers: string | Record<string, string>, body: Buffer, headOnly = false) {
  const h = typeof headers === 'string' ? { 'Content-Type': headers } : headers;
  res.writeHead(status, { ...h, 'Content-Length': String(body.length) });
  res.end(headOnly ? undefined : body);
}
