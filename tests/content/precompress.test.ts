// The build's Brotli copies (src/content/precompress.ts) and the test server that sends them (tests/browser/server.ts):
// a copy decompresses (with node's own decoder) to its file exactly; small files and pictures get none; the server
// sends the copy only to a browser that accepts Brotli, gzip to one that accepts only gzip, and the file to the rest.
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync, existsSync } from 'node:fs';
import { get } from 'node:http';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { brotliDecompressSync, gunzipSync } from 'node:zlib';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { precompressDir } from '../../src/content/precompress.ts';
import { startStaticServer, type RunningServer } from '../browser/server.ts';

let dir = '';
const page = `<!doctype html><title>t</title>${'<span class="mord mathnormal">x</span>'.repeat(400)}`;
const script = `export const xs = [${Array.from({ length: 600 }, (_, i) => i * 7).join(', ')}];`;

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'tg-precompress-'));
  mkdirSync(join(dir, 'assets'));
  writeFileSync(join(dir, 'index.html'), page);
  writeFileSync(join(dir, 'assets', 'a.js'), script);
  writeFileSync(join(dir, 'assets', 'tiny.css'), 'p{margin:0}');
  writeFileSync(join(dir, 'assets', 'still.png'), Buffer.alloc(4096, 7));
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('precompressDir', () => {
  it('writes a Brotli copy beside each text file of 1 KB or more, in every folder, and no other', () => {
    expect(precompressDir(dir)).toBe(2);
    expect(brotliDecompressSync(readFileSync(join(dir, 'index.html.br'))).toString()).toBe(page);
    expect(brotliDecompressSync(readFileSync(join(dir, 'assets', 'a.js.br'))).toString()).toBe(script);
    expect(readFileSync(join(dir, 'index.html.br')).length).toBeLessThan(page.length / 10);
    expect(existsSync(join(dir, 'assets', 'tiny.css.br')), 'a file under 1 KB').toBe(false);
    expect(existsSync(join(dir, 'assets', 'still.png.br')), 'a picture').toBe(false);
  });
});

describe('the test server', () => {
  let server: RunningServer;
  beforeAll(async () => {
    precompressDir(dir);
    server = await startStaticServer({ dir });
  });
  afterAll(() => server.close());

  const fetchRaw = (path: string, acceptEncoding: string | null) =>
    new Promise<{ encoding: string | undefined; body: Buffer }>((done, fail) => {
      const headers: Record<string, string> = acceptEncoding === null ? {} : { 'Accept-Encoding': acceptEncoding };
      get(new URL(path, server.url), { headers }, (res) => {
        const parts: Buffer[] = [];
        res.on('data', (c: Buffer) => parts.push(c));
        res.on('end', () => done({ encoding: res.headers['content-encoding'], body: Buffer.concat(parts) }));
      }).on('error', fail);
    });

  it('sends the Brotli copy to a browser that accepts Brotli, gzip to one that accepts only gzip, else the file', async () => {
    const br = await fetchRaw('/index.html', 'gzip, deflate, br, zstd');
    expect(br.encoding).toBe('br');
    expect(br.body.equals(readFileSync(join(dir, 'index.html.br')))).toBe(true);
    const gz = await fetchRaw('/index.html', 'gzip, deflate');
    expect(gz.encoding).toBe('gzip');
    expect(gunzipSync(gz.body).toString()).toBe(page);
    const plain = await fetchRaw('/index.html', null);
    expect(plain.encoding).toBeUndefined();
    expect(plain.body.toString()).toBe(page);
    // a text file with no copy (under 1 KB): gzip, even to a browser that accepts Brotli
    const tiny = await fetchRaw('/assets/tiny.css', 'gzip, br');
    expect(tiny.encoding).toBe('gzip');
    expect(gunzipSync(tiny.body).toString()).toBe('p{margin:0}');
  });
});
