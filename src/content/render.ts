// renderChapter(dir): chapters/*.md in file-name order → the chapter's HTML, its contents and every build error as file:line.
import { readdirSync, readFileSync, existsSync } from 'node:fs';
import { join, relative } from 'node:path';
import type { Token } from 'markdown-it';
import { createMarkdown, newCtx, type Ctx, type Env, type EquationInfo, type FigureInfo, type SectionInfo } from './markdown.ts';
import { checkFigureState, stepRange } from './figure-states.ts';
import { escapeHtml } from './math.ts';

export type { EquationInfo, FigureInfo, SectionInfo, HeadingInfo } from './markdown.ts';

export interface TocEntry {
  id: string;
  number?: string;
  title: string;
  titleHtml: string;
  children: TocEntry[];
}

export interface Chapter {
  /** The article's inner HTML: the title, the intro and one <section id="sec-6.N"> per section. */
  html: string;
  toc: TocEntry[];
  title: string | null;
  equations: EquationInfo[];
  sections: SectionInfo[];
  figures: FigureInfo[];
  /** Words of prose (math and code left out). */
  words: number;
  /** Each as "file:line: message"; a non-empty list fails the build. */
  errors: string[];
  warnings: string[];
  files: string[];
}

export function chapterFiles(dir: string): string[] {
  if (!existsSync(dir)) return [];
  return readdirSync(dir)
    .filter((f) => f.endsWith('.md') && !f.startsWith('.'))
    .sort()
    .map((f) => join(dir, f));
}

/** Renders every `*.md` in `dir`, concatenated in file-name order. Never throws on content errors: they are returned. */
export function renderChapter(dir: string): Chapter {
  const files = chapterFiles(dir);
  const sources = files.map((path) => ({ name: relative(process.cwd(), path) || path, src: readFileSync(path, 'utf8') }));
  return renderSources(sources, files);
}

/** The same, from in-memory sources (tests and tools). */
export function renderSources(sources: Array<{ name: string; src: string }>, files: string[] = sources.map((s) => s.name)): Chapter {
  const md = createMarkdown();
  const ctx = newCtx();

  // Pass 1: parse everything, so references may point forward.
  const parsed: Array<{ env: Env; tokens: Token[] }> = [];
  for (const { name, src } of sources) {
    const env: Env = { ctx, file: name };
    parsed.push({ env, tokens: md.parse(src.replace(/\r\n?/g, '\n'), env) });
  }
  if (sources.length === 0) ctx.errors.push(`no chapter files (*.md) found`);
  else if (ctx.title === null) ctx.errors.push(`${sources[0].name}:1: the chapter needs a title: "# Chapter 6: …" in its first file`);
  validate(ctx);

  // Pass 2: render.
  let html = '';
  for (const { env, tokens } of parsed) html += md.renderer.render(tokens, md.options, env);
  if (ctx.sectionOpen) html += '</section>\n';
  // Heading titles again for the contents (links dropped; problems were already reported above).
  const quiet: Env = { ctx: { ...ctx, errors: [], warnings: [] }, file: '' };
  for (const h of ctx.headings) {
    if (h.token) h.titleHtml = md.renderer.renderInline(h.token.children ?? [], md.options, quiet).replace(/<a\b[^>]*>|<\/a>/g, '');
    delete h.token;
  }

  const toc: TocEntry[] = ctx.sections.map((s) => ({
    id: s.id,
    number: s.number,
    title: s.title,
    titleHtml: s.titleHtml,
    children: s.subsections.map((h) => ({ id: h.id, title: h.title, titleHtml: h.titleHtml, children: [] })),
  }));
  return {
    html,
    toc,
    title: ctx.title,
    equations: ctx.equations,
    sections: ctx.sections,
    figures: ctx.figures,
    words: ctx.words,
    errors: ctx.errors,
    warnings: ctx.warnings,
    files,
  };
}

/** Checks that need the whole chapter: numbering, and that every directive and link points at something. */
function validate(ctx: Ctx): void {
  const err = (loc: { file: string; line: number }, message: string) => ctx.errors.push(`${loc.file}:${loc.line}: ${message}`);
  const chapter = ctx.chapter ?? 6;

  // Equations: the k-th numbered equation is (C.k), each exactly once.
  const seen = new Map<string, EquationInfo>();
  let expected = 1;
  for (const eq of ctx.equations) {
    const [c, n] = eq.number.split('.').map(Number);
    const prior = seen.get(eq.number);
    if (c !== chapter) err(eq, `equation (${eq.number}) is not in chapter ${chapter}`);
    else if (prior) err(eq, `equation (${eq.number}) is numbered twice (first at ${prior.file}:${prior.line})`);
    else if (n !== expected) {
      err(eq, n > expected ? `equation (${eq.number}) comes after (${chapter}.${expected - 1}): ${missing(chapter, expected, n)}` : `equation (${eq.number}) is out of order: expected (${chapter}.${expected})`);
    }
    if (!prior) {
      seen.set(eq.number, eq);
      if (!ctx.ids.has(eq.id)) ctx.ids.set(eq.id, eq);
    }
    if (c === chapter && n >= expected) expected = n + 1;
  }

  // Sections: 6.1, 6.2, … in order.
  let expectedSection = 1;
  const seenSections = new Set<string>();
  for (const s of ctx.sections) {
    const [c, n] = s.number.split('.').map(Number);
    if (c !== chapter) err(s, `section ${s.number} is not in chapter ${chapter}`);
    else if (seenSections.has(s.number)) err(s, `section ${s.number} appears twice`);
    else if (n !== expectedSection) err(s, `section ${s.number} is out of order: expected ${chapter}.${expectedSection}`);
    seenSections.add(s.number);
    if (c === chapter && n >= expectedSection) expectedSection = n + 1;
  }

  const placed = new Set(ctx.figures.map((f) => f.name));
  for (const e of ctx.errata) if (!seen.has(e.equation)) err(e, `::: erratum ${e.equation}: the chapter has no equation (${e.equation})`);
  for (const s of ctx.steps) {
    if (!placed.has(s.figure)) err(s, `::: howto ${s.figure}: that figure is not placed in the chapter (add "::: figure ${s.figure}")`);
    const range = stepRange(s.figure);
    if (range === null) err(s, `::: howto ${s.figure}: that figure has no steps`);
    else if (s.count > range) err(s, `::: howto ${s.figure} lists ${s.count} steps; the figure has ${range}`);
  }
  for (const link of ctx.tryLinks) {
    if (!placed.has(link.figure)) {
      err(link, link.figure === '' ? 'a #figure= link names no figure' : `a #figure= link names "${link.figure}", which is not placed in the chapter`);
      continue;
    }
    const problem = checkFigureState(link.figure, link.state);
    if (problem) err(link, `#figure=${link.figure}: ${problem}`);
  }
  for (const link of ctx.pageLinks) if (!ctx.ids.has(link.id)) err(link, `a link to #${link.id}, which is not on the page`);
}

function missing(chapter: number, from: number, to: number): string {
  const list = [];
  for (let k = from; k < to && list.length < 4; k++) list.push(`(${chapter}.${k})`);
  return `${list.join(', ')}${to - from > 4 ? ', …' : ''} missing`;
}

/** The contents as nested lists of links (used twice on the page: the sidebar and the narrow-screen menu). */
export function renderToc(toc: TocEntry[]): string {
  const item = (e: TocEntry): string => {
    const num = e.number ? `<span class="toc-number">${escapeHtml(e.number)}</span> ` : '';
    const kids = e.children.length ? `<ol>${e.children.map(item).join('')}</ol>` : '';
    return `<li><a href="#${escapeHtml(e.id)}">${num}${e.titleHtml || escapeHtml(e.title)}</a>${kids}</li>`;
  };
  return `<ol class="toc-list">${toc.map(item).join('')}</ol>`;
}
