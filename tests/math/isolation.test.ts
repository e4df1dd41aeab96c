// src/math imports nothing outside itself, touches no DOM or Node API, and compiles under its own no-DOM tsconfig.
import { describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, relative, resolve } from 'node:path';

const ROOT = resolve(import.meta.dirname, '../..');
const MATH = join(ROOT, 'src/math');
const TSC = join(ROOT, 'node_modules/.bin/tsc');

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? sourceFiles(p) : /\.(ts|js|mjs|cjs|mts|cts)$/.test(name) ? [p] : [];
  });
}

/** Every problem with one math source file: imports leaving src/math, and mentions of DOM, global or Node APIs. */
function isolationProblems(file: string, text: string): string[] {
  const problems: string[] = [];
  const specifiers = [
    ...text.matchAll(/\b(?:import|export)\s[^'"`;]*?\bfrom\s*['"]([^'"]+)['"]/g),
    ...text.matchAll(/\bimport\s*['"]([^'"]+)['"]/g),
    ...text.matchAll(/\bimport\s*\(\s*['"`]([^'"`]+)['"`]\s*\)/g),
    ...text.matchAll(/\brequire\s*\(\s*['"`]([^'"`]+)['"`]\s*\)/g),
  ].map((m) => m[1] as string);
  for (const s of specifiers) {
    const inside = s.startsWith('.') && !relative(MATH, resolve(dirname(file), s)).startsWith('..');
    if (!inside) problems.push(`imports "${s}"`);
  }
  if (/\bimport\s*\(/.test(text.replace(/\bimport\s*\(\s*['"`]\.[^'"`]*['"`]\s*\)/g, ''))) problems.push('uses a dynamic import()');
  if (/\brequire\s*\(/.test(text)) problems.push('uses require()');
  for (const word of ['document', 'window', 'globalThis', 'navigator', 'HTMLElement', 'requestAnimationFrame', 'localStorage', 'process', 'Buffer', '__dirname']) {
    if (new RegExp(`\\b${word}\\b`).test(text)) problems.push(`mentions ${word}`);
  }
  return problems;
}

describe('src/math is self-contained', () => {
  const files = sourceFiles(MATH);

  it('has source files to check', () => {
    expect(files.length).toBeGreaterThanOrEqual(10);
  });

  it('imports nothing outside src/math (no three, katex, node:…) and mentions no document/window/globalThis', () => {
    const report = files.flatMap((f) => isolationProblems(f, readFileSync(f, 'utf8')).map((p) => `${relative(ROOT, f)}: ${p}`));
    expect(report).toEqual([]);
  });

  it('the checker itself catches bad files', () => {
    const f = join(MATH, 'x.ts');
    expect(isolationProblems(f, "import * as THREE from 'three';")).toEqual(['imports "three"']);
    expect(isolationProblems(f, "import { readFileSync } from 'node:fs';")).toEqual(['imports "node:fs"']);
    expect(isolationProblems(f, "export { a } from '../scenes/a.ts';")).toEqual(['imports "../scenes/a.ts"']);
    expect(isolationProblems(f, "import katex from 'katex';")).toEqual(['imports "katex"']);
    expect(isolationProblems(f, 'const w = window.innerWidth;')).toEqual(['mentions window']);
    expect(isolationProblems(f, 'document.body.append(x);')).toEqual(['mentions document']);
    expect(isolationProblems(f, 'globalThis.foo = 1;')).toEqual(['mentions globalThis']);
    expect(isolationProblems(f, "import { dot } from './dot.ts';")).toEqual([]);
  });

  it('compiles with `tsc -p src/math/tsconfig.json --noEmit` (lib ES2022, no DOM, no types)', () => {
    const config = JSON.parse(readFileSync(join(MATH, 'tsconfig.json'), 'utf8')) as { compilerOptions: { lib: string[]; types: string[] } };
    expect(config.compilerOptions.lib).toEqual(['ES2022']);
    expect(config.compilerOptions.types).toEqual([]);
    const r = spawnSync(TSC, ['-p', join(MATH, 'tsconfig.json'), '--noEmit'], { encoding: 'utf8' });
    expect(r.stdout + r.stderr).toBe('');
    expect(r.status).toBe(0);
  }, 60_000);

  it('that tsconfig really refuses DOM code (a control file using document fails to compile)', () => {
    const dir = mkdtempSync(join(tmpdir(), 'math-tsconfig-'));
    try {
      writeFileSync(join(dir, 'dom.ts'), 'export const title: string = document.title;\n');
      writeFileSync(join(dir, 'tsconfig.json'), JSON.stringify({ extends: join(MATH, 'tsconfig.json'), include: [join(dir, 'dom.ts')] }));
      const r = spawnSync(TSC, ['-p', join(dir, 'tsconfig.json'), '--noEmit'], { encoding: 'utf8' });
      expect(r.status).not.toBe(0);
      expect(r.stdout).toMatch(/Cannot find name 'document'/);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }, 60_000);
});
