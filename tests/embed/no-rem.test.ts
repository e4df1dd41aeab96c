// Inside a figure's shadow root `rem` is the HOST page's root font size (course themes set html { font-size: 62.5% }
// and the like), so the figures' styles size everything in px or em. This reads every source file of the figures
// and the element and fails on a CSS length in rem. The one exception is the :host rule's outer margin, which sits in
// the host page's flow and so is meant to follow the host's type.
import { readdirSync, readFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { expect, it } from 'vitest';

const ROOT = resolve(import.meta.dirname, '../..');
const files = (dir: string): string[] =>
  readdirSync(dir, { withFileTypes: true }).flatMap((d) => (d.isDirectory() ? files(join(dir, d.name)) : d.name.endsWith('.ts') ? [join(dir, d.name)] : []));

it('the figures and <tg-figure> use no rem lengths (rem would follow the host page, not the figure)', () => {
  const found: string[] = [];
  for (const f of [...files(resolve(ROOT, 'src/scenes')), ...files(resolve(ROOT, 'src/embed'))]) {
    readFileSync(f, 'utf8').split('\n').forEach((line, i) => {
      const code = line.replace(/\/\/.*$|\/\*.*?\*\//g, '');
      if (/^\s*:host\s*\{/.test(code)) return;
      if (/(^|[\s:(,])-?\d*\.?\d+rem\b/.test(code)) found.push(`${relative(ROOT, f)}:${i + 1}: ${line.trim()}`);
    });
  }
  expect(found).toEqual([]);
});
