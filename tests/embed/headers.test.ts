// public/_headers (what Netlify and Cloudflare Pages send) asks for the headers the page tests and the bench are
// served with (tests/browser/server.ts): the pages measured are the pages deployed.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { COOP, CSP } from '../browser/server.ts';

/** The `_headers` format: a path line, then its headers indented, one "Name: value" a line; # starts a comment. */
function parseHeaders(text: string): Map<string, Map<string, string>> {
  const rules = new Map<string, Map<string, string>>();
  let current: Map<string, string> | null = null;
  for (const line of text.split('\n')) {
    if (!line.trim() || line.trimStart().startsWith('#')) continue;
    if (!/^\s/.test(line)) rules.set(line.trim(), (current = new Map()));
    else {
      const m = /^\s+([A-Za-z-]+):\s*(.+)$/.exec(line);
      if (!m || !current) throw new Error(`not a header line: ${line}`);
      current.set(m[1]!.toLowerCase(), m[2]!.trim());
    }
  }
  return rules;
}

describe('public/_headers', () => {
  it('sends every path the CSP and the COOP the test server sends, and CORS for the script-tag embed', () => {
    const rules = parseHeaders(readFileSync(resolve(import.meta.dirname, '../../public/_headers'), 'utf8'));
    expect([...rules.keys()]).toEqual(['/*']);
    const all = rules.get('/*')!;
    expect(all.get('content-security-policy')).toBe(CSP);
    expect(all.get('cross-origin-opener-policy')).toBe(COOP);
    expect(all.get('access-control-allow-origin')).toBe('*'); // a module script from another site is fetched with CORS
    expect(all.get('x-content-type-options')).toBe('nosniff');
  });
});
