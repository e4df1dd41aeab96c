// The chapter's markdown-it: TeX math, numbered equations, @eq/@sec references, ::: directives, ids, step cards, try-links.
// Parsing records what it finds into `env.ctx`; rendering (after every file is parsed) resolves references against it.
import markdownIt from 'markdown-it';
import type { Env as MarkdownEnv, MarkdownIt, MarkdownItOptions, Renderer, StateBlock, StateCore, StateInline, Token } from 'markdown-it';
import { FIGURE_NAMES } from '../embed/figure-names.ts';
import { escapeHtml, renderTex, texToPlain } from './math.ts';
import { YIELD_MARK } from './parser-yields.ts';

export interface Loc {
  file: string;
  line: number; // 1-based
}
export interface EquationInfo extends Loc {
  number: string; // '6.36'
  id: string; // 'eq-6.36'
}
export interface HeadingInfo extends Loc {
  id: string;
  level: number;
  number?: string; // sections only: '6.4'
  title: string; // plain text
  titleHtml: string; // filled in at render time
  token?: Token; // the heading's inline token, rendered for titleHtml
}
export interface SectionInfo extends HeadingInfo {
  number: string;
  subsections: HeadingInfo[];
}
export interface FigureInfo extends Loc {
  name: string;
  id: string;
  caption: string; // plain words, also the still's alt text
}
export interface TryLink extends Loc {
  figure: string;
  state: Record<string, string>;
}

/** What the parse of all files collects, and what rendering reads. */
export interface Ctx {
  chapter: number | null;
  title: string | null;
  equations: EquationInfo[];
  sections: SectionInfo[];
  headings: HeadingInfo[];
  figures: FigureInfo[];
  tryLinks: TryLink[];
  steps: Array<Loc & { figure: string; count: number }>;
  errata: Array<Loc & { equation: string }>;
  pageLinks: Array<Loc & { id: string }>;
  ids: Map<string, Loc>;
  words: number;
  errors: string[];
  warnings: string[];
  /** Render-time: is a <section> open? (sections span files). */
  sectionOpen: boolean;
}

export interface Env extends MarkdownEnv {
  ctx: Ctx;
  file: string;
  /** 0-based line of the inline token being parsed (set by our core 'inline' rule). */
  inlineLine?: number;
}

export function newCtx(): Ctx {
  return {
    chapter: null, title: null, equations: [], sections: [], headings: [], figures: [], tryLinks: [], steps: [], errata: [],
    pageLinks: [], ids: new Map(), words: 0, errors: [], warnings: [], sectionOpen: false,
  };
}

/** Our tokens' meta: a loose bag of what the rules above attach (markdown-it types it as unknown). */
// eslint-disable-next-line @typescript-eslint/no-explicit-any
type Meta = Record<string, any>;
const metaOf = (t: Token | undefined): Meta => (t?.meta ?? {}) as Meta;

const at = (env: Env, line: number) => `${env.file}:${line}`;
const fail = (env: Env, line: number, message: string) => env.ctx.errors.push(`${at(env, line)}: ${message}`);

/** An id, registered once; a second use is an error naming both places. */
function claimId(env: Env, id: string, line: number): void {
  const prior = env.ctx.ids.get(id);
  if (prior) fail(env, line, `duplicate id "${id}" (first at ${prior.file}:${prior.line})`);
  else env.ctx.ids.set(id, { file: env.file, line });
}

export function slugify(text: string): string {
  return (
    text
      .normalize('NFKD')
      .replace(/[\u0300-\u036f]/g, '')
      .toLowerCase()
      .replace(/['’]/g, '')
      .replace(/[^a-z0-9]+/g, '-')
      .replace(/^-+|-+$/g, '') || 'section'
  );
}

function lineText(state: StateBlock, line: number): string {
  return state.src.slice(state.bMarks[line] + state.tShift[line], state.eMarks[line]);
}

// ---------------------------------------------------------------------------------------------------------------
// Display math: a line `$$`, the TeX, a line `$$` or `$$ {#eq-6.N}`. (A one-line `$$ TeX $$ {#eq-6.N}` also works.)

const CLOSE = /^(.*?)\$\$[ \t]*(\{[^}]*\})?[ \t]*$/;
const LABEL = /^\{#eq-(\d+)\.(\d+)\}$/;

function mathBlock(state: StateBlock, startLine: number, endLine: number, silent: boolean): boolean {
  if (state.sCount[startLine] - state.blkIndent >= 4) return false;
  const first = lineText(state, startLine);
  if (!first.startsWith('$$')) return false;
  const env = state.env as unknown as Env;
  const texLines: string[] = [];
  let closeLine = -1;
  let label: string | undefined;
  const rest = first.slice(2);
  const sameLine = CLOSE.exec(rest);
  if (sameLine) {
    texLines.push(sameLine[1]);
    closeLine = startLine;
    label = sameLine[2];
  } else {
    if (rest.trim() !== '') texLines.push(rest);
    for (let line = startLine + 1; line < endLine; line++) {
      if (state.sCount[line] < state.blkIndent && !state.isEmpty(line)) break;
      const text = lineText(state, line);
      const m = CLOSE.exec(text);
      if (m) {
        if (m[1].trim() !== '') texLines.push(m[1]);
        closeLine = line;
        label = m[2];
        break;
      }
      texLines.push(text);
    }
  }
  if (silent) return true;
  if (closeLine < 0) {
    // Report once and take the rest of the block as (broken) math, rather than a cascade of inline errors.
    fail(env, startLine + 1, 'display math opened with $$ is never closed');
    let end = startLine + 1;
    while (end < endLine && !(state.sCount[end] < state.blkIndent && !state.isEmpty(end))) end++;
    const token = state.push('math_broken', 'div', 0);
    token.content = state.getLines(startLine, end, state.blkIndent, false);
    token.map = [startLine, end];
    state.line = end;
    return true;
  }

  const token = state.push('math_block', 'div', 0);
  token.content = texLines.join('\n');
  token.map = [startLine, closeLine + 1];
  token.meta = { line: sameLine || rest.trim() !== '' ? startLine + 1 : startLine + 2 };
  if (label !== undefined) {
    const m = LABEL.exec(label.trim());
    if (!m) fail(env, closeLine + 1, `bad equation label ${label}: write {#eq-6.N}`);
    else {
      const number = `${Number(m[1])}.${Number(m[2])}`;
      const info: EquationInfo = { number, id: `eq-${number}`, file: env.file, line: closeLine + 1 };
      env.ctx.equations.push(info);
      metaOf(token).equation = info;
    }
  }
  if (token.content.trim() === '') fail(env, startLine + 1, 'empty display math');
  state.line = closeLine + 1;
  return true;
}

// ---------------------------------------------------------------------------------------------------------------
// Inline math `$…$` (pandoc's rule: no space after the opening $, none before the closing one, no digit after it).

function inlineLine(state: StateInline, pos: number): number {
  const env = state.env as unknown as Env;
  const nl = (state.src.slice(0, pos).match(/\n/g) ?? []).length;
  return (env.inlineLine ?? 0) + nl + 1;
}

function mathInline(state: StateInline, silent: boolean): boolean {
  const src = state.src;
  const start = state.pos;
  if (src.charCodeAt(start) !== 0x24 /* $ */) return false;
  const env = state.env as unknown as Env;
  if (src.charCodeAt(start + 1) === 0x24) {
    if (!silent) fail(env, inlineLine(state, start), 'display math ($$) must stand on lines of its own');
    return false;
  }
  const next = src.charAt(start + 1);
  let end = -1;
  if (next !== '' && !/\s/.test(next)) {
    for (let pos = start + 1; pos < state.posMax; pos++) {
      const c = src.charCodeAt(pos);
      if (c === 0x5c /* \ */) {
        pos++;
        continue;
      }
      if (c === 0x24 && !/\s/.test(src.charAt(pos - 1)) && !/[0-9]/.test(src.charAt(pos + 1))) {
        end = pos;
        break;
      }
    }
  }
  if (end < 0) {
    if (!silent) fail(env, inlineLine(state, start), 'unmatched $ (write \\$ for a dollar sign)');
    return false;
  }
  if (!silent) {
    const token = state.push('math_inline', 'span', 0);
    token.content = src.slice(start + 1, end);
    token.meta = { line: inlineLine(state, start) };
  }
  state.pos = end + 1;
  return true;
}

// ---------------------------------------------------------------------------------------------------------------
// References: @eq-6.52 → "(6.52)", @sec-6.5 → "Section 6.5", resolved at render time.

const XREF = /@(eq|sec)-(\d+)\.(\d+)(?![\d.]*\d)/y;

function xref(state: StateInline, silent: boolean): boolean {
  const src = state.src;
  const start = state.pos;
  if (src.charCodeAt(start) !== 0x40 /* @ */) return false;
  if (start > 0 && /[\p{L}\p{N}_.]/u.test(src.charAt(start - 1))) return false; // an e-mail address
  XREF.lastIndex = start;
  const m = XREF.exec(src);
  if (!m) {
    if (/^@(eq|sec)-/.test(src.slice(start)) && !silent) {
      fail(state.env as unknown as Env, inlineLine(state, start), `malformed reference "${src.slice(start).split(/[\s,;)]/)[0]}": write @eq-6.N or @sec-6.N`);
    }
    return false;
  }
  if (!silent) {
    const token = state.push('xref', 'a', 0);
    // "(@eq-6.40)" reads "(6.40)", not "((6.40))".
    const bare = m[1] === 'eq' && src.charAt(start - 1) === '(' && src.charAt(start + m[0].length) === ')';
    token.meta = { kind: m[1], number: `${Number(m[2])}.${Number(m[3])}`, line: inlineLine(state, start), inLink: state.linkLevel > 0, bare };
  }
  state.pos = start + m[0].length;
  return true;
}

// ---------------------------------------------------------------------------------------------------------------
// Directives: `::: figure NAME`, `::: erratum 6.N`, `::: howto NAME`, each closed by a line `:::`.

const OPEN = /^:::[ \t]*([a-z][\w-]*)[ \t]*(.*?)[ \t]*$/;
const SHUT = /^:::[ \t]*$/;
const KINDS = new Set(['figure', 'erratum', 'howto']);

function container(state: StateBlock, startLine: number, endLine: number, silent: boolean): boolean {
  if (state.sCount[startLine] - state.blkIndent >= 4) return false;
  const first = lineText(state, startLine);
  if (!first.startsWith(':::')) return false;
  const env = state.env as unknown as Env;
  const open = OPEN.exec(first);
  if (!open) {
    if (SHUT.test(first) && !silent) fail(env, startLine + 1, 'a closing ::: with no directive open');
    return false;
  }
  if (silent) return true;
  const [, kind, arg] = open;
  let depth = 1;
  let closeLine = -1;
  for (let line = startLine + 1; line < endLine; line++) {
    if (state.sCount[line] < state.blkIndent && !state.isEmpty(line)) break;
    const text = lineText(state, line);
    if (SHUT.test(text)) {
      if (--depth === 0) {
        closeLine = line;
        break;
      }
    } else if (OPEN.test(text)) depth++;
  }
  if (closeLine < 0) {
    fail(env, startLine + 1, `::: ${kind} is never closed (a line ::: must end it)`);
    closeLine = endLine;
  }
  if (!KINDS.has(kind)) fail(env, startLine + 1, `unknown directive "::: ${kind}" (known: figure, erratum, howto)`);

  const meta: Record<string, unknown> = { kind, arg, line: startLine + 1 };
  if (kind === 'figure') checkFigure(env, arg, startLine + 1, meta);
  if (kind === 'erratum') {
    const m = /^\(?(\d+)\.(\d+)\)?$/.exec(arg);
    if (!m) fail(env, startLine + 1, `::: erratum needs an equation number, like "::: erratum 6.35" (got "${arg}")`);
    else {
      meta.equation = `${Number(m[1])}.${Number(m[2])}`;
      env.ctx.errata.push({ equation: meta.equation as string, file: env.file, line: startLine + 1 });
    }
  }
  if (kind === 'howto' && !(FIGURE_NAMES as readonly string[]).includes(arg)) {
    fail(env, startLine + 1, `::: howto names an unknown figure "${arg}" (known: ${FIGURE_NAMES.join(', ')})`);
  }

  const openToken = state.push('container_open', 'div', 1);
  openToken.map = [startLine, closeLine + 1];
  openToken.meta = meta;
  openToken.block = true;
  const oldParent = state.parentType;
  const oldLineMax = state.lineMax;
  state.parentType = 'container' as typeof state.parentType;
  state.lineMax = closeLine;
  state.md.block.tokenize(state, startLine + 1, closeLine);
  state.parentType = oldParent;
  state.lineMax = oldLineMax;
  const closeToken = state.push('container_close', 'div', -1);
  closeToken.meta = meta;
  closeToken.block = true;
  state.line = Math.min(closeLine + 1, endLine);
  return true;
}

function checkFigure(env: Env, name: string, line: number, meta: Record<string, unknown>): void {
  if (!(FIGURE_NAMES as readonly string[]).includes(name)) {
    fail(env, line, `unknown figure "${name}" (known: ${FIGURE_NAMES.join(', ')})`);
    return;
  }
  const prior = env.ctx.figures.find((f) => f.name === name);
  if (prior) {
    fail(env, line, `figure "${name}" is placed twice (first at ${prior.file}:${prior.line})`);
    return;
  }
  const info: FigureInfo = { name, id: `fig-${name}`, file: env.file, line, caption: '' };
  env.ctx.figures.push(info);
  claimId(env, info.id, line);
  meta.figure = info;
}

// ---------------------------------------------------------------------------------------------------------------
// Core rules: headings (before inline parsing), then a walk over the parsed tokens.

/** The stock 'inline' core rule, plus the line number each inline rule needs for its messages. */
function coreInline(state: StateCore): void {
  const env = state.env as unknown as Env;
  for (const token of state.tokens) {
    if (token.type !== 'inline') continue;
    env.inlineLine = token.map?.[0] ?? env.inlineLine;
    state.md.inline.parse(token.content, state.md, state.env, token.children ?? (token.children = []));
  }
  env.inlineLine = undefined;
}

function plainOf(content: string): string {
  return content
    .replace(/\$([^$]+)\$/g, (_, tex: string) => texToPlain(tex))
    .replace(/@(eq|sec)-(\d+\.\d+)/g, (_, k: string, n: string) => (k === 'eq' ? `(${n})` : `Section ${n}`))
    .replace(/\[([^\]]*)\]\([^)]*\)/g, '$1')
    .replace(/[*_`]/g, '')
    .replace(/\\(.)/g, '$1')
    .trim();
}

function coreHeadings(state: StateCore): void {
  const env = state.env as unknown as Env;
  const { ctx } = env;
  const tokens = state.tokens;
  let depth = 0; // inside a directive
  for (let i = 0; i < tokens.length; i++) {
    const t = tokens[i];
    if (t.type === 'container_open') depth++;
    if (t.type === 'container_close') depth--;
    if (t.type !== 'heading_open') continue;
    const inline = tokens[i + 1];
    const line = (t.map?.[0] ?? 0) + 1;
    const level = Number(t.tag.slice(1));
    if (level === 1) {
      const m = /^Chapter\s+(\d+)\b/.exec(inline.content);
      if (ctx.title !== null) fail(env, line, 'a second # heading: the chapter has one title, in its first file');
      else if (!m) fail(env, line, 'the # heading must read "Chapter N: Title"');
      else {
        ctx.chapter = Number(m[1]);
        ctx.title = plainOf(inline.content);
      }
      t.meta = { id: 'chapter-title' };
      continue;
    }
    if (level === 2) {
      const m = /^(\d+)\.(\d+)\s+(.+)$/.exec(inline.content);
      if (!m) {
        fail(env, line, `a ## heading must read "## ${ctx.chapter ?? 6}.N Title" (use ### for a subsection): "${inline.content}"`);
        continue;
      }
      if (depth > 0) {
        fail(env, line, 'a ## section heading cannot stand inside a ::: directive');
        continue;
      }
      const number = `${Number(m[1])}.${Number(m[2])}`;
      inline.content = m[3];
      const info: SectionInfo = { id: `sec-${number}`, level, number, title: plainOf(m[3]), titleHtml: '', token: inline, file: env.file, line, subsections: [] };
      claimId(env, info.id, line);
      ctx.sections.push(info);
      ctx.headings.push(info);
      t.meta = { section: info };
      continue;
    }
    // ### and deeper: an id from the title, made unique.
    const title = plainOf(inline.content);
    let id = slugify(title);
    if (/^(eq|sec|fig)-/.test(id)) id = `h-${id}`;
    for (let k = 2; ctx.ids.has(id); k++) id = `${slugify(title)}-${k}`;
    claimId(env, id, line);
    const info: HeadingInfo = { id, level, title, titleHtml: '', token: inline, file: env.file, line };
    ctx.headings.push(info);
    if (level === 3 && depth === 0) ctx.sections.at(-1)?.subsections.push(info);
    t.meta = { heading: info };
  }
}

const WORD = /[\p{L}\p{N}]+(?:['’-][\p{L}\p{N}]+)*/gu;

function linkLine(inline: Token, href: string): number {
  const base = (inline.map?.[0] ?? 0) + 1;
  const idx = inline.content.indexOf(href);
  return idx < 0 ? base : base + (inline.content.slice(0, idx).match(/\n/g) ?? []).length;
}

/** After inline parsing: words, figure captions, step lists, try-links and in-page links. */
function coreWalk(state: StateCore): void {
  const env = state.env as unknown as Env;
  const { ctx } = env;
  const tokens = state.tokens;
  const open: Token[] = []; // open directives
  let captionWords: string[] | null = null;
  for (let i = 0; i < tokens.length; i++) {
    const t = tokens[i];
    if (t.type === 'container_open') {
      open.push(t);
      if (metaOf(t).kind === 'figure') captionWords = [];
      if (metaOf(t).kind === 'howto') markSteps(env, tokens, i);
      continue;
    }
    if (t.type === 'container_close') {
      const o = open.pop();
      if (metaOf(o).kind === 'figure' && o && captionWords) {
        const caption = captionWords.join('').replace(/\s+/g, ' ').replace(/\s+([.,;:!?)])/g, '$1').trim();
        if (caption === '') fail(env, metaOf(o).line, `figure "${metaOf(o).arg}" needs a caption`);
        if (metaOf(o).figure) (metaOf(o).figure as FigureInfo).caption = caption;
        captionWords = null;
      }
      continue;
    }
    if (t.type !== 'inline' || !t.children) continue;
    for (const c of t.children) {
      if (c.type === 'text') ctx.words += c.content.match(WORD)?.length ?? 0;
      if (captionWords) {
        if (c.type === 'text' || c.type === 'code_inline') captionWords.push(c.content);
        else if (c.type === 'math_inline') captionWords.push(texToPlain(c.content));
        else if (c.type === 'xref') captionWords.push(metaOf(c).kind === 'eq' ? `(${metaOf(c).number})` : `Section ${metaOf(c).number}`);
        else if (c.type === 'softbreak' || c.type === 'hardbreak') captionWords.push(' ');
      }
      if (c.type !== 'link_open') continue;
      const href = String(c.attrGet('href') ?? '');
      if (href.startsWith('#figure=')) {
        const params = new URLSearchParams(href.slice(1));
        const figure = params.get('figure') ?? '';
        params.delete('figure');
        c.attrJoin('class', 'try');
        c.attrSet('data-figure', figure);
        ctx.tryLinks.push({ figure, state: Object.fromEntries(params), file: env.file, line: linkLine(t, href) });
      } else if (href.startsWith('#') && href.length > 1) {
        ctx.pageLinks.push({ id: decodeURIComponent(href.slice(1)), file: env.file, line: linkLine(t, href) });
      }
    }
  }
}

/** The top-level ordered list of a how-to card: item k gets a step button (k = 1, 2, …). */
function markSteps(env: Env, tokens: Token[], openIndex: number): void {
  const card = tokens[openIndex];
  const level = card.level + 1;
  let list = -1;
  for (let j = openIndex + 1; j < tokens.length && tokens[j].type !== 'container_close'; j++) {
    if (tokens[j].type === 'ordered_list_open' && tokens[j].level === level) {
      list = j;
      break;
    }
  }
  if (list < 0) {
    fail(env, metaOf(card).line, '::: howto needs a numbered list of steps (1. … 2. …)');
    return;
  }
  tokens[list].attrJoin('class', 'steps');
  let k = 0;
  for (let j = list + 1; j < tokens.length; j++) {
    const t = tokens[j];
    if (t.type === 'ordered_list_close' && t.level === level) break;
    if (t.type === 'list_item_open' && t.level === level + 1) t.meta = { step: ++k, figure: metaOf(card).arg };
  }
  metaOf(card).steps = k;
  const headingIndex = tokens.slice(openIndex + 1, list).findIndex((t) => t.type === 'heading_open');
  if (headingIndex >= 0) metaOf(card).headingToken = tokens[openIndex + 1 + headingIndex];
  env.ctx.steps.push({ figure: metaOf(card).arg, count: k, file: env.file, line: metaOf(card).line });
}

// ---------------------------------------------------------------------------------------------------------------
// Rendering.

const STILL_W = 800;
const STILL_H = 600;

function renderMathBlock(tokens: Token[], idx: number, _o: unknown, envArg: unknown): string {
  const env = envArg as Env;
  const t = tokens[idx];
  const r = renderTex(t.content, true);
  if (r.error) fail(env, metaOf(t).line + r.error.lineOffset, r.error.message);
  for (const w of r.warnings) env.ctx.warnings.push(`${at(env, metaOf(t).line)}: ${w}`);
  const eq = metaOf(t).equation as EquationInfo | undefined;
  if (!eq) return `<div class="equation unnumbered"><div class="eq-body">${r.html}</div></div>\n`;
  return (
    `<div class="equation" id="${eq.id}"><div class="eq-body">${r.html}</div>` +
    `<span class="eq-number">(${eq.number})</span>` +
    `<a class="anchor" href="#${eq.id}" aria-label="Link to equation ${eq.number}"></a></div>\n`
  );
}

function renderMathInline(tokens: Token[], idx: number, _o: unknown, envArg: unknown): string {
  const env = envArg as Env;
  const t = tokens[idx];
  const r = renderTex(t.content, false);
  if (r.error) fail(env, metaOf(t).line + r.error.lineOffset, r.error.message);
  for (const w of r.warnings) env.ctx.warnings.push(`${at(env, metaOf(t).line)}: ${w}`);
  return r.html;
}

function renderXref(tokens: Token[], idx: number, _o: unknown, envArg: unknown): string {
  const env = envArg as Env;
  const { kind, number, line, inLink, bare } = metaOf(tokens[idx]) as { kind: 'eq' | 'sec'; number: string; line: number; inLink: boolean; bare: boolean };
  const id = `${kind}-${number}`;
  const text = kind === 'eq' ? (bare ? number : `(${number})`) : `Section ${number}`;
  const known = kind === 'eq' ? env.ctx.equations.some((e) => e.id === id) : env.ctx.sections.some((s) => s.id === id);
  if (!known) {
    fail(env, line, `@${id} refers to ${kind === 'eq' ? 'equation' : 'section'} ${number}, which the chapter does not have`);
    return escapeHtml(text);
  }
  return inLink ? text : `<a class="xref" href="#${id}">${text}</a>`;
}

function headingOpen(tokens: Token[], idx: number, options: Required<MarkdownItOptions>, envArg: unknown, self: Renderer): string {
  const env = envArg as Env;
  const t = tokens[idx];
  const section = metaOf(t).section as SectionInfo | undefined;
  if (section) {
    const close = env.ctx.sectionOpen ? '</section>\n' : '';
    env.ctx.sectionOpen = true;
    return `${close}<section id="${section.id}">\n<h2><span class="sec-number">${section.number}</span> `;
  }
  const heading = metaOf(t).heading as HeadingInfo | undefined;
  if (heading) t.attrSet('id', heading.id);
  if (metaOf(t).id) t.attrSet('id', metaOf(t).id);
  return self.renderToken(tokens, idx, options);
}

function headingClose(tokens: Token[], idx: number, options: Required<MarkdownItOptions>, _env: unknown, self: Renderer): string {
  const open = tokens[idx - 2];
  const section = metaOf(open).section as SectionInfo | undefined;
  const heading = metaOf(open).heading as HeadingInfo | undefined;
  if (section) return ` <a class="anchor" href="#${section.id}" aria-label="Link to section ${section.number}"></a></h2>\n`;
  if (heading) return ` <a class="anchor" href="#${heading.id}" aria-label="Link to “${escapeHtml(heading.title)}”"></a>${self.renderToken(tokens, idx, options)}`;
  return self.renderToken(tokens, idx, options);
}

function containerOpen(tokens: Token[], idx: number, _o: unknown, envArg: unknown): string {
  const env = envArg as Env;
  const meta = metaOf(tokens[idx]);
  if (meta.kind === 'figure') {
    const f = meta.figure as FigureInfo | undefined;
    const name = escapeHtml(meta.arg);
    const alt = escapeHtml(f?.caption ?? '');
    return (
      `<figure class="figure" id="fig-${name}"><tg-figure name="${name}">` +
      // The light still and the dark one; chapter.css shows the one of the page's theme (the light one in print).
      // The chapter's own set, drawn for a stage of the chapter's width (tests/browser/figures-stills.test.ts).
      `<img class="tg-still" src="stills/chapter/${name}.png" alt="${alt}" width="${STILL_W}" height="${STILL_H}" loading="lazy" decoding="async">` +
      `<img class="tg-still-dark" src="stills/chapter/${name}-dark.png" alt="${alt}" width="${STILL_W}" height="${STILL_H}" loading="lazy" decoding="async">` +
      `</tg-figure><figcaption>\n`
    );
  }
  if (meta.kind === 'erratum') {
    const n = escapeHtml(meta.equation ?? meta.arg);
    const known = env.ctx.equations.some((e) => e.number === meta.equation);
    const ref = known ? `<a href="#eq-${n}">(${n})</a>` : `(${n})`;
    return `<aside class="erratum" data-equation="${n}" aria-label="Erratum for equation ${n}">\n<p class="aside-label">Erratum to ${ref}</p>\n`;
  }
  if (meta.kind === 'howto') {
    const name = escapeHtml(meta.arg);
    const heading = metaOf(meta.headingToken as Token | undefined).heading as HeadingInfo | undefined;
    const label = heading ? ` aria-labelledby="${heading.id}"` : ' aria-label="How-to card"';
    return `<aside class="howto" data-figure="${name}"${label}>\n`;
  }
  return '<div>\n';
}

function containerClose(tokens: Token[], idx: number): string {
  const meta = metaOf(tokens[idx]);
  if (meta.kind === 'figure') return '</figcaption></figure>\n';
  if (meta.kind === 'howto') {
    const name = escapeHtml(meta.arg);
    return (
      `<p class="howto-foot"><button type="button" class="step-all" data-step="0">Show all steps</button> ` +
      `<a class="howto-figure-link" href="#fig-${name}">Go to the figure</a></p>\n</aside>\n`
    );
  }
  return meta.kind === 'erratum' ? '</aside>\n' : '</div>\n';
}

function listItemOpen(tokens: Token[], idx: number, options: Required<MarkdownItOptions>, _env: unknown, self: Renderer): string {
  const meta = metaOf(tokens[idx]) as { step?: number; figure?: string };
  if (!meta.step) return self.renderToken(tokens, idx, options);
  const id = `step-${escapeHtml(meta.figure ?? '')}-${meta.step}`;
  return (
    `<li class="step-item"><button type="button" class="step" data-step="${meta.step}" aria-pressed="false" aria-describedby="${id}" disabled>` +
    `<span class="visually-hidden">Step </span>${meta.step}</button><div class="step-body" id="${id}">`
  );
}

function listItemClose(tokens: Token[], idx: number, options: Required<MarkdownItOptions>, _env: unknown, self: Renderer): string {
  // Find the matching open item to know whether it was a step. (Step buttons start disabled: the page script enables them.)
  let depth = 0;
  for (let j = idx - 1; j >= 0; j--) {
    const t = tokens[j];
    if (t.type === 'list_item_close') depth++;
    if (t.type === 'list_item_open') {
      if (depth === 0) return metaOf(t).step ? '</div></li>\n' : self.renderToken(tokens, idx, options);
      depth--;
    }
  }
  return self.renderToken(tokens, idx, options);
}

export function createMarkdown(): MarkdownIt {
  const md = markdownIt('commonmark', { html: false, linkify: false, typographer: false });
  md.enable('table');
  const alt = { alt: ['paragraph', 'reference', 'blockquote', 'list'] };
  md.block.ruler.before('fence', 'math_block', mathBlock, alt);
  md.block.ruler.before('fence', 'container', container, alt);
  md.inline.ruler.before('escape', 'math_inline', mathInline);
  md.inline.ruler.before('escape', 'xref', xref);
  md.core.ruler.at('inline', coreInline);
  md.core.ruler.before('inline', 'tg_headings', coreHeadings);
  md.core.ruler.after('inline', 'tg_walk', coreWalk);
  md.core.ruler.push('tg_yields', coreYieldMarks);

  const r = md.renderer.rules;
  r.math_block = renderMathBlock;
  r.math_inline = renderMathInline;
  r.math_broken = (tokens, idx) => `<div class="katex-error">${escapeHtml(tokens[idx].content)}</div>\n`;
  r.xref = renderXref;
  r.heading_open = headingOpen;
  r.heading_close = headingClose;
  r.container_open = containerOpen;
  r.container_close = containerClose;
  r.list_item_open = listItemOpen;
  r.list_item_close = listItemClose;
  r.tg_yield = () => YIELD_MARK;
  return md;
}

/** Marks each boundary between two top-level blocks, except right after a heading (src/content/parser-yields.ts). */
function coreYieldMarks(state: StateCore): void {
  const out: Token[] = [];
  const tokens = state.tokens;
  for (let i = 0; i < tokens.length; i++) {
    const t = tokens[i];
    out.push(t);
    if (t.level === 0 && t.nesting !== 1 && t.type !== 'heading_close' && i < tokens.length - 1) out.push(new state.Token('tg_yield', '', 0));
  }
  state.tokens = out;
}
