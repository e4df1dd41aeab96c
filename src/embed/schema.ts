// Figure state schemas: field kinds, parsing of typed or string values, clamping and formatting. No DOM, no three.
//
// A state is a flat object of fields. Each field has a kind:
//   vec3     readonly [x, y, z]   strings "1 1 0", "1,1,0", "[1, 1, 0]"; `nonZero` refuses the zero vector
//   angle    radians              strings "30deg", "30°", "0.5rad", bare "30" = DEGREES; a typed number = RADIANS
//   number   finite, clamped to [min, max]
//   int      integer, clamped to [min, max]
//   enum     one of `values`
//   boolean  true/false; strings "true" "false" "1" "0" "yes" "no" "on" "off" and "" (a bare attribute) = true
// Parsing never throws: it returns { ok: true, value } or { ok: false, message } (the message is plain text).

export type Vec3Value = readonly [number, number, number];

interface FieldBase<T> {
  readonly kind: string;
  readonly default: T;
  /** Words for a screen reader and for error messages ("the rotation axis v"). */
  readonly label?: string;
}
export interface Vec3Field extends FieldBase<Vec3Value> {
  readonly kind: 'vec3';
  readonly nonZero?: boolean;
  /** Each component is clamped to [-maxAbs, maxAbs] (default 1e6). */
  readonly maxAbs?: number;
}
export interface AngleField extends FieldBase<number> {
  readonly kind: 'angle';
  /** Radians; default −2π … 2π. Out-of-range values are clamped. */
  readonly min?: number;
  readonly max?: number;
}
export interface NumberField extends FieldBase<number> {
  readonly kind: 'number';
  readonly min: number;
  readonly max: number;
}
export interface IntField extends FieldBase<number> {
  readonly kind: 'int';
  readonly min: number;
  readonly max: number;
}
export interface EnumField<V extends string = string> extends FieldBase<V> {
  readonly kind: 'enum';
  readonly values: readonly V[];
}
export interface BooleanField extends FieldBase<boolean> {
  readonly kind: 'boolean';
}
export type Field = Vec3Field | AngleField | NumberField | IntField | EnumField | BooleanField;

type ValueOf<F> = F extends FieldBase<infer T> ? T : never;
export type Fields = Readonly<Record<string, Field>>;
export type StateOf<F extends Fields> = { readonly [K in keyof F]: ValueOf<F[K]> };

export interface FigureLayout {
  /** CSS aspect-ratio of the 3-D view box, e.g. '4 / 3'. */
  readonly aspect: string;
  /**
   * CSS min-height reserved for the controls + numbers panel together (em of the figure's 15 px font), so nothing
   * below the figure moves when they fill in. `reserve` is for a figure at least 560 px wide, `reserveNarrow` for
   * narrower ones (the chapter's side column, phones), where matrices wrap two to a row.
   */
  readonly reserve: string;
  readonly reserveNarrow: string;
}

export interface Schema<F extends Fields = Fields> {
  readonly name: string;
  /** A short title for labels ("Rotation about an arbitrary axis"). */
  readonly title: string;
  readonly fields: F;
  readonly layout: FigureLayout;
  readonly defaults: StateOf<F>;
}

export type AnyState = Readonly<Record<string, unknown>>;

export function defineSchema<F extends Fields>(name: string, title: string, fields: F, layout: FigureLayout): Schema<F> {
  const defaults: Record<string, unknown> = {};
  for (const key of Object.keys(fields)) defaults[key] = freezeValue(fields[key].default);
  return Object.freeze({ name, title, fields, layout, defaults: Object.freeze(defaults) as StateOf<F> });
}

// Field constructors: small helpers so schemas read like the SYNTAX.md table.
export const vec3 = (d: Vec3Value, opts: Partial<Omit<Vec3Field, 'kind' | 'default'>> = {}): Vec3Field => ({ kind: 'vec3', default: d, ...opts });
export const angle = (radians: number, opts: Partial<Omit<AngleField, 'kind' | 'default'>> = {}): AngleField => ({ kind: 'angle', default: radians, ...opts });
export const number = (d: number, min: number, max: number, label?: string): NumberField => ({ kind: 'number', default: d, min, max, label });
export const int = (d: number, min: number, max: number, label?: string): IntField => ({ kind: 'int', default: d, min, max, label });
export const oneOf = <V extends string>(d: NoInfer<V>, values: readonly V[], label?: string): EnumField<V> => ({ kind: 'enum', default: d, values, label });
export const boolean = (d: boolean, label?: string): BooleanField => ({ kind: 'boolean', default: d, label });
export const deg = (degrees: number): number => (degrees * Math.PI) / 180;

export type Parsed<T> = { ok: true; value: T } | { ok: false; message: string };

const MAX_TEXT = 200; // longer strings are refused before any parsing (10 kB of junk in a hash is just refused)

/** Shows a refused value inside a message: quoted, control characters removed, cut to 40 characters. */
export function quote(value: unknown): string {
  let s: string;
  if (typeof value === 'string') s = value;
  else if (typeof value === 'number') s = String(value);
  else if (Array.isArray(value)) s = `[${value.slice(0, 4).map((x) => (typeof x === 'number' ? String(x) : typeof x)).join(', ')}${value.length > 4 ? ', …' : ''}]`;
  else if (value === null) s = 'null';
  else s = typeof value;
  s = s.replace(/[\u0000-\u001f\u007f]/g, ' ');
  return `“${s.length > 40 ? `${s.slice(0, 40)}…` : s}”`;
}

const clamp = (x: number, lo: number, hi: number) => (x < lo ? lo : x > hi ? hi : x);

function parseNumberText(text: string): number | null {
  const t = text.trim();
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(t)) return null;
  const x = Number(t);
  return Number.isFinite(x) ? x : null;
}

function parseVec3(name: string, f: Vec3Field, raw: unknown): Parsed<Vec3Value> {
  let xs: unknown[];
  if (typeof raw === 'string') {
    if (raw.length > MAX_TEXT) return { ok: false, message: `${name}: the value is too long (${raw.length} characters)` };
    const body = raw.trim().replace(/^\[|\]$/g, '').trim();
    const parts = body.split(/\s*[,\s]\s*/).filter((p) => p !== '');
    if (parts.length !== 3) return { ok: false, message: `${name} must be three numbers like “1 1 0” or “1,1,0”, got ${quote(raw)}` };
    const nums = parts.map(parseNumberText);
    if (nums.some((n) => n === null)) return { ok: false, message: `${name} must be three finite numbers, got ${quote(raw)}` };
    xs = nums;
  } else if (Array.isArray(raw) || ArrayBuffer.isView(raw)) {
    xs = Array.from(raw as ArrayLike<unknown>);
  } else {
    return { ok: false, message: `${name} must be a vector of three numbers, got ${quote(raw)}` };
  }
  if (xs.length !== 3) return { ok: false, message: `${name} must have three components, got ${xs.length}` };
  if (!xs.every((x) => typeof x === 'number' && Number.isFinite(x))) return { ok: false, message: `${name} must be three finite numbers, got ${quote(xs)}` };
  const m = f.maxAbs ?? 1e6;
  const v = [clamp(xs[0] as number, -m, m), clamp(xs[1] as number, -m, m), clamp(xs[2] as number, -m, m)] as const;
  if (f.nonZero && v[0] === 0 && v[1] === 0 && v[2] === 0) return { ok: false, message: `${name} must not be the zero vector (it has no direction)` };
  return { ok: true, value: Object.freeze(v.map((x) => (Object.is(x, -0) ? 0 : x))) as unknown as Vec3Value };
}

function parseAngle(name: string, f: AngleField, raw: unknown): Parsed<number> {
  let rad: number;
  if (typeof raw === 'number') {
    if (!Number.isFinite(raw)) return { ok: false, message: `${name} must be a finite angle, got ${quote(raw)}` };
    rad = raw;
  } else if (typeof raw === 'string') {
    if (raw.length > MAX_TEXT) return { ok: false, message: `${name}: the value is too long (${raw.length} characters)` };
    const m = /^\s*([^a-z°\s]+)\s*(deg|°|rad)?\s*$/i.exec(raw);
    const x = m ? parseNumberText(m[1]) : null;
    if (!m || x === null) return { ok: false, message: `${name} must be an angle like “30deg”, “0.5rad” or “30” (degrees), got ${quote(raw)}` };
    rad = m[2]?.toLowerCase() === 'rad' ? x : (x * Math.PI) / 180;
  } else {
    return { ok: false, message: `${name} must be an angle, got ${quote(raw)}` };
  }
  return { ok: true, value: clamp(rad, f.min ?? -2 * Math.PI, f.max ?? 2 * Math.PI) };
}

function parseScalar(name: string, f: NumberField | IntField, raw: unknown): Parsed<number> {
  let x: number | null;
  if (typeof raw === 'number') x = Number.isFinite(raw) ? raw : null;
  else if (typeof raw === 'string') x = raw.length > MAX_TEXT ? null : parseNumberText(raw);
  else x = null;
  if (x === null) return { ok: false, message: `${name} must be a finite number, got ${quote(raw)}` };
  if (f.kind === 'int') x = Math.round(x);
  return { ok: true, value: clamp(x, f.min, f.max) };
}

function parseEnum(name: string, f: EnumField, raw: unknown): Parsed<string> {
  if (typeof raw === 'string' && f.values.includes(raw.trim())) return { ok: true, value: raw.trim() };
  return { ok: false, message: `${name} must be one of ${f.values.join(', ')}; got ${quote(raw)}` };
}

function parseBoolean(name: string, raw: unknown): Parsed<boolean> {
  if (typeof raw === 'boolean') return { ok: true, value: raw };
  if (typeof raw === 'string') {
    const t = raw.trim().toLowerCase();
    if (['', 'true', '1', 'yes', 'on'].includes(t)) return { ok: true, value: true };
    if (['false', '0', 'no', 'off'].includes(t)) return { ok: true, value: false };
  }
  return { ok: false, message: `${name} must be true or false, got ${quote(raw)}` };
}

/** Parses one field's value (typed or string). */
export function parseField(name: string, f: Field, raw: unknown): Parsed<unknown> {
  switch (f.kind) {
    case 'vec3': return parseVec3(name, f, raw);
    case 'angle': return parseAngle(name, f, raw);
    case 'number':
    case 'int': return parseScalar(name, f, raw);
    case 'enum': return parseEnum(name, f, raw);
    case 'boolean': return parseBoolean(name, raw);
  }
}

/**
 * Applies a partial update to a state: every key must be a field and every value must parse, or nothing changes.
 * Returns the new frozen state, or the first problem as plain text.
 */
export function applyPartial<S extends AnyState>(schema: Schema, state: S, partial: unknown): Parsed<S> {
  if (partial === null || typeof partial !== 'object' || Array.isArray(partial)) return { ok: false, message: `setState needs an object of fields, got ${quote(partial)}` };
  const next: Record<string, unknown> = { ...state };
  for (const key of Object.keys(partial)) {
    const f = Object.prototype.hasOwnProperty.call(schema.fields, key) ? schema.fields[key] : undefined;
    if (!f) {
      const known = Object.keys(schema.fields).join(', ');
      return { ok: false, message: `${schema.name} has no field ${quote(key)} (its fields: ${known})` };
    }
    const r = parseField(key, f, (partial as Record<string, unknown>)[key]);
    if (!r.ok) return r;
    next[key] = r.value;
  }
  return { ok: true, value: Object.freeze(next) as S };
}

const trim = (x: number, digits: number) => {
  const s = x.toFixed(digits).replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
};

/** A field's value as attribute text (`vec3` joined by `sep`: ' ' in attributes, ',' in hashes). */
export function formatField(f: Field, value: unknown, sep = ' '): string {
  switch (f.kind) {
    case 'vec3': return (value as Vec3Value).map((x) => trim(x, 4)).join(sep);
    case 'angle': return `${trim(((value as number) * 180) / Math.PI, 2)}deg`;
    case 'number': return trim(value as number, 4);
    case 'int': return String(value);
    case 'enum': return String(value);
    case 'boolean': return value ? 'true' : 'false';
  }
}

function freezeValue<T>(v: T): T {
  return Array.isArray(v) ? (Object.freeze([...v]) as T) : v;
}
