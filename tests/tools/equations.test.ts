// The equation check of `npm run equations`, run as a test: every (6.1)–(6.64) has an implementation and a test,
// and the chapter's {#eq-6.N} labels agree with the tags. Also checks that the checker catches what it should.
import { afterEach, describe, expect, it } from 'vitest';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { CLAIMS, LAST, checkEquations, formatReport, scanLabels, scanTags, scanTitles } from './equations.ts';

const ROOT = resolve(import.meta.dirname, '../..');

describe('equations: the project', () => {
  it('every equation (6.1)–(6.64) has an implementation (or, for a claim, a property test) and a test; the chapter numbering agrees', () => {
    const report = checkEquations(ROOT);
    expect(report.problems, formatReport(report)).toEqual([]);
    expect(report.rows).toHaveLength(64);
  });
});

describe('equations: the checker', () => {
  let dir = '';
  const write = (path: string, text: string) => {
    const p = join(dir, path);
    mkdirSync(dirname(p), { recursive: true });
    writeFileSync(p, text);
  };
  /** A complete fake project: one tagged function and one test per equation, and the chapter labels. */
  const complete = (skip: { fn?: number; test?: number } = {}) => {
    dir = mkdtempSync(join(tmpdir(), 'equations-'));
    const fns: string[] = [], its: string[] = [], labels: string[] = [];
    for (let n = 1; n <= LAST; n++) {
      if (n !== skip.fn && !CLAIMS.has(n)) fns.push(`/**\n * f\n * @equation 6.${n}\n */\nexport function f${n}() {}\n`);
      if (n !== skip.test) its.push(`it('(6.${n}) works', () => {});`);
      labels.push(`$$ x $$ {#eq-6.${n}}`);
    }
    write('src/math/a.ts', fns.join('\n'));
    write('tests/math/a.test.ts', `fc.assert(x);\n${its.join('\n')}`);
    write('chapters/06.md', labels.join('\n\n'));
  };
  afterEach(() => {
    if (dir) rmSync(dir, { recursive: true, force: true });
    dir = '';
  });

  it('passes a complete project', () => {
    complete();
    expect(checkEquations(dir).problems).toEqual([]);
  });

  it('fails when a construction has no implementation', () => {
    complete({ fn: 58 });
    expect(checkEquations(dir).problems).toEqual(['(6.58) has no implementation (no function tagged @equation 6.58)']);
  });

  it('fails when an equation has no test', () => {
    complete({ test: 12 });
    expect(checkEquations(dir).problems).toEqual(['(6.12) has no test (no describe/it title in tests/math names "(6.12)")']);
  });

  it('lets a claim stand on a property test, but not on a plain test', () => {
    complete();
    write('tests/math/a.test.ts', Array.from({ length: LAST }, (_, i) => `it('(6.${i + 1}) works', () => {});`).join('\n'));
    const problems = checkEquations(dir).problems;
    expect(problems).toContain('(6.10) has no implementation and no property test (no function tagged @equation 6.10)');
    expect(problems).toHaveLength(CLAIMS.size);
  });

  it('fails when the chapter labels are out of order, missing or unknown, and when a tag names a number the chapter lacks', () => {
    complete();
    write('chapters/06.md', Array.from({ length: LAST }, (_, i) => `{#eq-6.${i === 3 ? 5 : i === 4 ? 4 : i + 1}}`).join('\n'));
    expect(checkEquations(dir).problems.join('\n')).toMatch(/out of order from label #4 \(\{#eq-6\.5\} where 6\.4 was expected\)/);
    write('chapters/06.md', Array.from({ length: 60 }, (_, i) => `{#eq-6.${i + 1}}`).join('\n'));
    const p = checkEquations(dir).problems.join('\n');
    expect(p).toMatch(/missing 6\.61, 6\.62, 6\.63, 6\.64/);
    expect(p).toMatch(/@equation 6\.61 \(f61\) names a number the chapter lacks/);
    write('src/math/b.ts', '/** @equation 6.65 */\nexport function g() {}\n');
    expect(checkEquations(dir).problems.join('\n')).toMatch(/g is tagged @equation 6\.65, outside 6\.1–6\.64/);
  });

  it('skips the chapter check with a note when chapters/ has no Markdown', () => {
    complete();
    rmSync(join(dir, 'chapters'), { recursive: true });
    const r = checkEquations(dir);
    expect(r.problems).toEqual([]);
    expect(r.notes.join()).toMatch(/chapter numbering check is skipped/);
    expect(r.chapterLabels).toBeNull();
  });

  it('reads tags, titles (ranges and it.each) and labels', () => {
    expect(scanTags('/**\n * @equation 6.2\n * @equation 6.3\n */\nexport function scale(s: number): M;').tagged).toEqual([['scale', [2, 3]]]);
    expect(scanTags('/** @equation 6.9 */\nfunction hidden() {}').loose).toEqual(['6.9']);
    expect(scanTitles("it.each(AXES)('(6.23)–(6.25) right-handed %s', () => {}); describe(\"(6.58) R\", () => {});")).toEqual([
      ['(6.23)–(6.25) right-handed %s', [23, 24, 25]],
      ['(6.58) R', [58]],
    ]);
    expect(scanLabels('$$ a $$ {#eq-6.1}\ntext\n$$ b $$ {#eq-6.2}')).toEqual([1, 2]);
  });
});
