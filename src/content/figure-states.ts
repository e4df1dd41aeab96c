// Build-time checks of figure states written in the chapter (try-links, step cards), against the figures' own schemas.
import { SCHEMAS } from '../scenes/schemas.ts';
import { applyPartial } from '../embed/schema.ts';
import { isFigureName } from '../embed/figure-names.ts';

/** null when `state` (field → string, as in a #figure= hash) is one the figure accepts; otherwise its refusal. */
export function checkFigureState(figure: string, state: Record<string, string>): string | null {
  if (!isFigureName(figure)) return `unknown figure "${figure}"`;
  const schema = SCHEMAS[figure];
  const r = applyPartial(schema, schema.defaults, state);
  return r.ok ? null : r.message;
}

/** The largest step of a figure with a `step` field (its step cards go 1…max), or null when it has none. */
export function stepRange(figure: string): number | null {
  if (!isFigureName(figure)) return null;
  const f = SCHEMAS[figure].fields.step as { kind: string; max?: number } | undefined;
  return f && typeof f.max === 'number' ? f.max : null;
}
