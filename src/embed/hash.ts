// The figure-state hash: `#figure=arbitrary-axis&axis=1,1,0&angle=30` ↔ { figure, partial } (strings, validated later).
import { isFigureName, type FigureName } from './figure-names.ts';
import { formatField, type AnyState, type Schema } from './schema.ts';

export type HashParse =
  | { ok: true; figure: FigureName; partial: Record<string, string> }
  | { ok: false; figure: FigureName | null; partial: Record<string, string>; message: string };

const MAX_HASH = 2000;

/**
 * Splits a hash (with or without the leading '#') into the figure name and the raw field strings.
 * Values stay strings: the figure's schema parses them (a bare angle number is degrees there).
 * Never throws; a bad figure name or malformed text is reported as a message.
 */
export function parseHash(hash: string): HashParse {
  const text = hash.startsWith('#') ? hash.slice(1) : hash;
  if (text.length > MAX_HASH) return { ok: false, figure: null, partial: {}, message: `The link's state is too long (${text.length} characters) and was ignored.` };
  const partial: Record<string, string> = Object.create(null);
  let figure: string | null = null;
  for (const pair of text.split('&')) {
    if (pair === '') continue;
    const eq = pair.indexOf('=');
    const rawKey = eq < 0 ? pair : pair.slice(0, eq);
    const rawValue = eq < 0 ? '' : pair.slice(eq + 1);
    let key: string, value: string;
    try {
      key = decodeURIComponent(rawKey.replace(/\+/g, ' '));
      value = decodeURIComponent(rawValue.replace(/\+/g, ' '));
    } catch {
      return { ok: false, figure: isFigureName(figure) ? figure : null, partial: {}, message: 'The link’s state is not valid URL text and was ignored.' };
    }
    if (key === 'figure') figure = value;
    else if (/^[a-z][a-z0-9-]{0,30}$/i.test(key)) partial[key] = value;
    else return { ok: false, figure: isFigureName(figure) ? figure : null, partial: {}, message: 'The link’s state has a malformed field name and was ignored.' };
  }
  if (!isFigureName(figure)) {
    const shown = figure === null ? 'no figure name' : `an unknown figure name`;
    return { ok: false, figure: null, partial, message: `The link has ${shown}.` };
  }
  return { ok: true, figure, partial: { ...partial } };
}

/** `figure=NAME&field=value…` for a state: vectors as `1,1,0`, angles as bare degrees (`angle=30`). */
export function formatHash(schema: Schema, state: AnyState, onlyChanged = false): string {
  const parts = [`figure=${encodeURIComponent(schema.name)}`];
  for (const [key, f] of Object.entries(schema.fields)) {
    const value = state[key];
    if (onlyChanged && sameValue(value, schema.defaults[key])) continue;
    let text = formatField(f, value, ',');
    if (f.kind === 'angle') text = text.replace(/deg$/, '');
    parts.push(`${key}=${encodeURIComponent(text).replace(/%2C/g, ',')}`);
  }
  return parts.join('&');
}

function sameValue(a: unknown, b: unknown): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => x === b[i]);
  return a === b;
}
