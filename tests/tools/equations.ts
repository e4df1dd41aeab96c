// `npm run equations`: the table equation → function(s) → test(s) for (6.1)–(6.64), and the check that every number has both.
//
// Sources scanned (relative to the project root):
// - src/math/**/*.ts:  `@equation 6.N` tags in the doc comment of an exported function → implementations;
// - tests/math/**/*.ts: describe/it/test titles containing "(6.N)" (or a range "(6.19)–(6.25)") → tests; a test in a
//   file that runs fast-check (`fc.assert`) counts as a property test;
// - chapters/*.md (in file-name order): `{#eq-6.N}` labels → the chapter's numbering.
// Fails (exit 1) when a number lacks an implementation — except the identities that ARCHITECTURE.md lists as claims,
// which may be covered by a property test alone — or lacks a test; when the chapter's labels are not exactly
// 6.1 … 6.64 in order; or when a tag names a number outside 6.1 … 6.64 or absent from the chapter.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

export const FIRST = 1;
export const LAST = 64;
/** Identities that are claims rather than constructions (ARCHITECTURE.md): a property test may stand in for a function. */
export const CLAIMS: ReadonlySet<number> = new Set([10, 11, 19, 20, 21, 22, 23, 24, 25, 27, 28, 29, 30, 31, 40, 41, 44, 45, 46, 47]);

export interface TestRef { readonly title: string; readonly file: string; readonly property: boolean }
export interface Row { readonly n: number; readonly functions: readonly string[]; readonly tests: readonly TestRef[]; readonly claim: boolean; readonly ok: boolean }
export interface Report { readonly rows: readonly Row[]; readonly problems: readonly string[]; readonly notes: readonly string[]; readonly chapterLabels: readonly number[] | null }

function walk(dir: string, ext: RegExp): string[] {
  if (!existsSync(dir)) return [];
  return readdirSync(dir).sort().flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? walk(p, ext) : ext.test(name) ? [p] : [];
  });
}

/** `@equation` tags attached to exported functions: [function, numbers][], plus tags attached to nothing exported. */
export function scanTags(text: string): { tagged: [string, number[]][]; loose: string[] } {
  const tagged: [string, number[]][] = [];
  const attached = new Set<number>();
  const re = /\/\*\*([\s\S]*?)\*\/\s*export\s+(?:async\s+)?function\s*\*?\s*([A-Za-z_$][\w$]*)/g;
  for (const m of text.matchAll(re)) {
    const nums = [...(m[1] as string).matchAll(/@equation\s+([0-9.,\s]+)/g)].flatMap((t) => [...(t[1] as string).matchAll(/6\.(\d+)/g)].map((x) => Number(x[1])));
    attached.add(m.index as number);
    if (nums.length > 0) tagged.push([m[2] as string, nums]);
  }
  // every @equation must sit in a doc comment that one of the regex matches consumed
  const loose: string[] = [];
  const spans = [...text.matchAll(re)].map((m) => [m.index as number, (m.index as number) + m[0].length] as const);
  for (const t of text.matchAll(/@equation\s+(6\.\d+)/g)) {
    const at = t.index as number;
    if (!spans.some(([a, b]) => at >= a && at < b)) loose.push((t[1] as string).trim());
  }
  return { tagged, loose };
}

/** describe/it/test titles in a test file, with the equation numbers each names. */
export function scanTitles(text: string): [string, number[]][] {
  const out: [string, number[]][] = [];
  const re = /\b(?:describe|it|test)(?:\.(?:each|only|skip|concurrent|sequential)(?:\([^)]*\))?)*\s*\(\s*(['"`])((?:\\.|(?!\1)[^\\])*)\1/g;
  for (const m of text.matchAll(re)) {
    const title = (m[2] as string).replace(/\\(.)/g, '$1');
    const nums = new Set<number>();
    for (const r of title.matchAll(/\(6\.(\d+)\)\s*[–—-]\s*\(6\.(\d+)\)/g)) {
      for (let k = Number(r[1]); k <= Number(r[2]); k++) nums.add(k);
    }
    for (const s of title.matchAll(/\(6\.(\d+)\)/g)) nums.add(Number(s[1]));
    if (nums.size > 0) out.push([title, [...nums].sort((a, b) => a - b)]);
  }
  return out;
}

/** `{#eq-6.N}` labels in chapter Markdown, in order. */
export function scanLabels(text: string): number[] {
  return [...text.matchAll(/\{#eq-6\.(\d+)\}/g)].map((m) => Number(m[1]));
}

export function checkEquations(root: string): Report {
  const problems: string[] = [];
  const notes: string[] = [];
  const functions = new Map<number, string[]>();
  const tests = new Map<number, TestRef[]>();
  const outOfRange = (n: number) => n < FIRST || n > LAST;

  for (const file of walk(join(root, 'src/math'), /\.ts$/)) {
    const { tagged, loose } = scanTags(readFileSync(file, 'utf8'));
    for (const [fn, nums] of tagged) {
      for (const n of nums) {
        if (outOfRange(n)) problems.push(`${relative(root, file)}: ${fn} is tagged @equation 6.${n}, outside 6.${FIRST}–6.${LAST}`);
        functions.set(n, [...new Set([...(functions.get(n) ?? []), fn])]);
      }
    }
    for (const l of loose) problems.push(`${relative(root, file)}: "@equation ${l}" is not in the doc comment of an exported function`);
  }
  if (functions.size === 0) problems.push('no @equation tags found in src/math');

  for (const file of walk(join(root, 'tests/math'), /\.ts$/)) {
    const text = readFileSync(file, 'utf8');
    const property = /\bfc\.assert\s*\(/.test(text);
    for (const [title, nums] of scanTitles(text)) {
      for (const n of nums) {
        if (outOfRange(n)) problems.push(`${relative(root, file)}: test "${title}" names (6.${n}), outside 6.${FIRST}–6.${LAST}`);
        tests.set(n, [...(tests.get(n) ?? []), { title, file: relative(root, file), property }]);
      }
    }
  }

  let chapterLabels: number[] | null = null;
  const chapterFiles = walk(join(root, 'chapters'), /\.md$/);
  if (chapterFiles.length === 0) {
    notes.push('chapters/ has no .md files yet: the chapter numbering check is skipped');
  } else {
    chapterLabels = chapterFiles.flatMap((f) => scanLabels(readFileSync(f, 'utf8')));
    const expected = Array.from({ length: LAST - FIRST + 1 }, (_, i) => FIRST + i);
    const same = chapterLabels.length === expected.length && chapterLabels.every((n, i) => n === expected[i]);
    if (!same) {
      const seen = new Set<number>();
      const dup = chapterLabels.filter((n) => (seen.has(n) ? true : (seen.add(n), false)));
      const missing = expected.filter((n) => !seen.has(n));
      const extra = [...seen].filter(outOfRange);
      const firstOut = chapterLabels.findIndex((n, i) => n !== expected[i]);
      const parts = [
        missing.length ? `missing ${missing.map((n) => `6.${n}`).join(', ')}` : '',
        dup.length ? `repeated ${dup.map((n) => `6.${n}`).join(', ')}` : '',
        extra.length ? `unknown ${extra.map((n) => `6.${n}`).join(', ')}` : '',
        firstOut >= 0 ? `out of order from label #${firstOut + 1} ({#eq-6.${chapterLabels[firstOut]}} where 6.${expected[firstOut] ?? '—'} was expected)` : '',
      ].filter(Boolean);
      problems.push(`chapters/*.md: the {#eq-6.N} labels are not exactly 6.${FIRST} … 6.${LAST} in order: ${parts.join('; ')}`);
    }
    const labelled = new Set(chapterLabels);
    for (const n of functions.keys()) {
      if (!labelled.has(n) && !outOfRange(n)) problems.push(`@equation 6.${n} (${(functions.get(n) ?? []).join(', ')}) names a number the chapter lacks`);
    }
  }

  const rows: Row[] = [];
  for (let n = FIRST; n <= LAST; n++) {
    const fns = functions.get(n) ?? [];
    const ts = tests.get(n) ?? [];
    const claim = CLAIMS.has(n);
    const implemented = fns.length > 0 || (claim && ts.some((t) => t.property));
    if (!implemented) problems.push(`(6.${n}) has no implementation${claim ? ' and no property test' : ''} (no function tagged @equation 6.${n})`);
    if (ts.length === 0) problems.push(`(6.${n}) has no test (no describe/it title in tests/math names "(6.${n})")`);
    rows.push({ n, functions: fns, tests: ts, claim, ok: implemented && ts.length > 0 });
  }
  return { rows, problems, notes, chapterLabels };
}

export function formatReport(r: Report): string {
  const cut = (s: string, w: number) => (s.length > w ? `${s.slice(0, w - 1)}…` : s);
  const lines = ['equation | function(s)                                   | tests', '-------- | --------------------------------------------- | -----'];
  for (const row of r.rows) {
    const fns = row.functions.length ? row.functions.join(', ') : row.claim ? '(claim: property test)' : '—';
    const props = row.tests.filter((t) => t.property).length;
    const first = row.tests[0];
    const t = first ? `${row.tests.length} (${props} in property files): "${cut(first.title, 60)}"` : '—';
    lines.push(`${row.ok ? ' ' : '✗'} (6.${row.n})${row.n < 10 ? ' ' : ''} | ${cut(fns, 45).padEnd(45)} | ${t}`);
  }
  if (r.chapterLabels) lines.push('', `chapter labels: ${r.chapterLabels.length} ({#eq-6.N} in chapters/*.md)`);
  for (const n of r.notes) lines.push(`note: ${n}`);
  lines.push('', r.problems.length ? `${r.problems.length} problem(s):` : `all of (6.${FIRST})–(6.${LAST}) have an implementation and a test.`);
  for (const p of r.problems) lines.push(`  ✗ ${p}`);
  return lines.join('\n');
}

const isMain = process.argv[1] !== undefined && import.meta.url === pathToFileURL(resolve(process.argv[1])).href;
if (isMain) {
  const report = checkEquations(resolve(import.meta.dirname, '../..'));
  console.log(formatReport(report));
  process.exitCode = report.problems.length ? 1 : 0;
}
