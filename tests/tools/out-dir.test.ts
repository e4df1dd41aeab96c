// The page tests' build folder (TG_OUT_DIR) can never be the project: vite empties its output folder before building.
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { buildOutDir } from '../browser/out-dir.ts';

const ROOT = resolve(import.meta.dirname, '../..');

describe('buildOutDir (TG_OUT_DIR)', () => {
  it('unset or blank means dist/', () => {
    expect(buildOutDir(undefined)).toBe(join(ROOT, 'dist'));
    expect(buildOutDir('')).toBe(join(ROOT, 'dist'));
    expect(buildOutDir('   ')).toBe(join(ROOT, 'dist'));
  });

  it('takes a folder of its own, relative or absolute', () => {
    expect(buildOutDir('dist-2')).toBe(join(ROOT, 'dist-2'));
    expect(buildOutDir(join(tmpdir(), 'tg-out'))).toBe(join(tmpdir(), 'tg-out'));
  });

  it('refuses the project, its ancestors and its source folders', () => {
    for (const bad of ['.', ROOT, '..', '/', 'src', 'src/pages', 'tests', 'chapters', 'public', 'node_modules']) {
      expect(() => buildOutDir(bad), bad).toThrow(/refusing to build into/);
    }
  });
});
