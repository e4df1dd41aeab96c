// Fuzz of the figure-state parsers (fast-check, ≥ 1,000 runs each): the hash (`#figure=…&axis=…`), the attributes
// (`axis="1 1 0"`, one field at a time), and the message / setState objects (`{ type: 'tg:set-state', state }` reaches
// `applyPartial` exactly as `el.setState` does). None may throw, and whatever they accept must be a finite, in-range
// state. Hostile text (markup, 10 kB junk, broken percent-escapes, lone surrogates, prototype keys) included.
import fc from 'fast-check';
import { readdirSync, existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { FIGURE_NAMES, type FigureName } from '../../src/embed/figure-names.ts';
import { formatHash, parseHash } from '../../src/embed/hash.ts';
import { applyPartial, parseField, quote, type AnyState, type Field, type Schema } from '../../src/embed/schema.ts';
import { ALL_FIELD_NAMES, SCHEMAS } from '../../src/scenes/schemas.ts';
import type { FigureDefinition } from '../../src/scenes/contract.ts';

const RUNS = 1000;
vi.setConfig({ testTimeout: 60_000 }); // thousands of runs per test, on a busy 2-core machine
const TAU = 2 * Math.PI;

// ── what "a valid value / state" means, per field kind (schema.ts's header) ──────────────────────────────────────

function fieldProblem(f: Field, v: unknown): string | null {
  switch (f.kind) {
    case 'vec3': {
      if (!Array.isArray(v) || v.length !== 3) return 'vec3 is not an array of 3';
      if (!Object.isFrozen(v)) return 'vec3 is not frozen';
      if (!v.every((x) => typeof x === 'number' && Number.isFinite(x))) return 'vec3 has a non-finite component';
      const m = f.maxAbs ?? 1e6;
      if (v.some((x) => Math.abs(x) > m)) return `vec3 component beyond ±${m}`;
      if (v.some((x) => Object.is(x, -0))) return 'vec3 has a −0';
      if (f.nonZero && v.every((x) => x === 0)) return 'nonZero vec3 is zero';
      return null;
    }
    case 'angle': {
      if (typeof v !== 'number' || !Number.isFinite(v)) return 'angle not finite';
      if (v < (f.min ?? -TAU) || v > (f.max ?? TAU)) return 'angle out of range';
      return null;
    }
    case 'number':
    case 'int':
      if (typeof v !== 'number' || !Number.isFinite(v)) return `${f.kind} not finite`;
      if (v < f.min || v > f.max) return `${f.kind} out of range`;
      if (f.kind === 'int' && !Number.isInteger(v)) return 'int not an integer';
      return null;
    case 'enum':
      return typeof v === 'string' && f.values.includes(v) ? null : 'enum value not listed';
    case 'boolean':
      return typeof v === 'boolean' ? null : 'boolean not a boolean';
  }
}

function stateProblem(schema: Schema, s: AnyState): string | null {
  if (!Object.isFrozen(s)) return 'state not frozen';
  const keys = Object.keys(s).sort();
  const want = Object.keys(schema.fields).sort();
  if (keys.join() !== want.join()) return `state keys ${keys.join()} ≠ ${want.join()}`;
  for (const [k, f] of Object.entries(schema.fields)) {
    const p = fieldProblem(f, s[k]);
    if (p) return `${k}: ${p} (${JSON.stringify(s[k])})`;
  }
  return null;
}

// ── arbitraries ─────────────────────────────────────────────────────────────────────────────────────────────

const HOSTILE = [
  '<img src=x onerror=alert(1)>',
  '"><script>alert(1)</script>',
  "javascript:alert('x')",
  '${alert(1)}',
  '{{constructor.constructor("alert(1)")()}}',
  '__proto__',
  'constructor',
  'prototype',
  'toString',
  'hasOwnProperty',
  '\u0000',
  '\u0000\u0001\u001f\u007f',
  '\uD800',
  '\uDFFF\uD800',
  '\u202Eevil',
  '%',
  '%%',
  '%E0%A4%A',
  '%ZZ',
  '%00',
  '%C0%AF',
  '%F0%9F%92%A9',
  '&&&&',
  '====',
  '#',
  '##figure=arbitrary-axis',
  'NaN',
  'Infinity',
  '-Infinity',
  '1e309',
  '-1e309',
  '1e-400',
  '0x10',
  '0b11',
  '1_000',
  '１',
  '٣',
  '−1', // U+2212: the display minus is not input syntax
  'NaN,NaN,NaN',
  '0,0,0',
  '-0,-0,-0',
  '0 0 0',
  '[0, 0, 0]',
  '1e308,1e308,1e308',
  '-1e308 1e-308 5',
  '1,,1',
  '1,1,1,1',
  ' 1 , 1 , 0 ',
  '[1 1 0',
  '30deg',
  '30°',
  '0.5rad',
  '1e3rad',
  'deg',
  '30grad',
  '30 turn',
  'true',
  'on',
  'yes',
  '',
  ' ',
  '\t\n',
  'A'.repeat(10_240),
  `1,1,${'0'.repeat(10_000)}`,
  '9'.repeat(400),
];
const hostile = fc.constantFrom(...HOSTILE);
const numberText = fc.oneof(
  fc.double().map(String),
  fc.double({ min: -10, max: 10, noNaN: true }).map((x) => x.toPrecision(6)),
  fc.integer({ min: -1e9, max: 1e9 }).map(String),
  fc.constantFrom('NaN', 'Infinity', '1e309', '-0', '+.5', '5.', '.5e-3', '0x1f', '1e', 'e5', '--1', '+-1', '', ' '),
);
const sep = fc.constantFrom(',', ' ', ', ', ' ,', '\t', ';', '  ', ',,', '/');
const vecText = fc
  .tuple(numberText, sep, numberText, sep, numberText, fc.boolean())
  .map(([a, s1, b, s2, c, br]) => (br ? `[${a}${s1}${b}${s2}${c}]` : `${a}${s1}${b}${s2}${c}`));
const angleText = fc
  .tuple(numberText, fc.constantFrom('', 'deg', '°', 'rad', 'DEG', ' rad', 'Rad', 'grad', 'turn', 'degdeg', ' '))
  .map(([n, u]) => `${n}${u}`);
const junk = fc.oneof(
  fc.string({ maxLength: 60 }),
  fc.string({ unit: 'binary', maxLength: 60 }),
  fc.string({ unit: 'grapheme', maxLength: 30 }),
  // ~10 kB of junk, built by repetition (generating 10,000 characters one by one is needlessly slow)
  fc.tuple(fc.string({ unit: 'binary', minLength: 1, maxLength: 16 }), fc.integer({ min: 10_000, max: 10_300 })).map(([s, n]) => s.repeat(Math.ceil(n / s.length)).slice(0, n)),
);
const fieldText = fc.oneof({ weight: 3, arbitrary: vecText }, { weight: 3, arbitrary: angleText }, { weight: 2, arbitrary: hostile }, { weight: 2, arbitrary: junk }, { weight: 1, arbitrary: numberText });
/** Typed values, as setState and postMessage can carry anything structured-clonable (and more). */
const typedValue = fc.oneof(
  fc.anything({ withBigInt: true, withDate: true, withMap: true, withSet: true, withTypedArray: true, withNullPrototype: true, withSparseArray: true, withBoxedValues: true }),
  fc.tuple(fc.double(), fc.double(), fc.double()),
  fc.array(fc.double(), { maxLength: 5 }),
  fc.float64Array({ minLength: 2, maxLength: 4 }),
  fc.double(),
  fc.constantFrom(NaN, Infinity, -Infinity, -0, 1e308, Number.MAX_VALUE, Number.MIN_VALUE, 2 ** 53 + 1),
  fieldText,
);
const fieldName = fc.oneof({ weight: 4, arbitrary: fc.constantFrom(...ALL_FIELD_NAMES) }, { weight: 1, arbitrary: fc.constantFrom('figure', 'theme', '__proto__', 'constructor', 'toString', 'x', 'AXIS', 'axis ') }, { weight: 1, arbitrary: fc.string({ maxLength: 12 }) });
const figureName = fc.oneof({ weight: 5, arbitrary: fc.constantFrom(...FIGURE_NAMES) }, { weight: 1, arbitrary: fc.constantFrom('Arbitrary-Axis', 'arbitrary-axis ', '', '<img src=x onerror=alert(1)>', '__proto__') }, { weight: 1, arbitrary: fc.string({ maxLength: 20 }) });
const encodeMaybe = (s: string, how: number) => {
  if (how === 0) return s;
  try {
    return how === 1 ? encodeURIComponent(s) : encodeURIComponent(s).replace(/%20/g, '+');
  } catch {
    return s; // lone surrogates cannot be encoded: send them raw
  }
};
const hashText = fc.oneof(
  {
    weight: 6,
    arbitrary: fc
      .tuple(
        fc.boolean(),
        figureName,
        fc.array(fc.tuple(fieldName, fieldText, fc.integer({ min: 0, max: 2 }), fc.integer({ min: 0, max: 2 })), { maxLength: 6 }),
        fc.integer({ min: 0, max: 3 }),
      )
      .map(([hashMark, fig, pairs, figPos]) => {
        const parts = pairs.map(([k, v, ek, ev]) => `${encodeMaybe(k, ek)}=${encodeMaybe(v, ev)}`);
        parts.splice(Math.min(figPos, parts.length), 0, `figure=${encodeURIComponent(fig)}`);
        return `${hashMark ? '#' : ''}${parts.join('&')}`;
      }),
  },
  { weight: 2, arbitrary: junk },
  { weight: 1, arbitrary: hostile.map((h) => `#figure=arbitrary-axis&axis=${h}&angle=${h}`) },
  { weight: 1, arbitrary: fc.string({ unit: fc.constantFrom('&', '=', '%', '#', '+', 'a', 'x', 'i', 's', '1', ','), maxLength: 80 }) },
);

// ── the properties ──────────────────────────────────────────────────────────────────────────────────────────

const noThrow = <T>(f: () => T): T => {
  try {
    return f();
  } catch (error) {
    throw new Error(`threw ${String(error)}`);
  }
};

describe('hash parser (embed.html#figure=…)', () => {
  it(`never throws; what it accepts applies (field by field, as the iframe page does) to a finite, in-range state (${RUNS}+ runs)`, () => {
    let accepted = 0;
    fc.assert(
      fc.property(hashText, (hash) => {
        const r = noThrow(() => parseHash(hash));
        expect(typeof r.ok).toBe('boolean');
        for (const v of Object.values(r.partial)) expect(typeof v).toBe('string');
        if (!r.ok) {
          expect(r.message.length).toBeGreaterThan(0);
          expect(r.message).not.toMatch(/<img|<script/i); // messages never echo markup back
        } else expect(FIGURE_NAMES).toContain(r.figure);
        const name: FigureName = r.figure ?? 'arbitrary-axis';
        const schema = SCHEMAS[name];
        let state: AnyState = schema.defaults;
        // all at once (setState) …
        const all = noThrow(() => applyPartial(schema, state, r.partial));
        if (all.ok) expect(stateProblem(schema, all.value)).toBeNull();
        // … and one field at a time (the iframe page), each refused value leaving the last good state
        for (const [k, v] of Object.entries(r.partial)) {
          const one = noThrow(() => applyPartial(schema, state, { [k]: v }));
          if (one.ok) {
            state = one.value;
            accepted++;
          } else expect(typeof one.message).toBe('string');
          expect(stateProblem(schema, state)).toBeNull();
        }
      }),
      { numRuns: RUNS * 2 },
    );
    expect(accepted).toBeGreaterThan(20); // the generator reaches the accepting paths, not only refusals
  });

  it('hostile hashes: markup is data, 10 kB is refused cheaply, broken escapes are reported, not thrown', () => {
    const xss = parseHash('#figure=arbitrary-axis&axis=<img src=x onerror=alert(1)>');
    expect(xss.ok).toBe(true);
    const r = applyPartial(SCHEMAS['arbitrary-axis'], SCHEMAS['arbitrary-axis'].defaults, xss.ok ? xss.partial : {});
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toContain('“<img src=x onerror=alert(1)>”'); // quoted as text (the element sets textContent)
    const big = `#figure=arbitrary-axis&axis=${'A'.repeat(10_240)}`;
    const t0 = performance.now();
    const b = parseHash(big);
    expect(performance.now() - t0).toBeLessThan(50);
    expect(b.ok).toBe(false);
    expect(b.partial).toEqual({});
    for (const h of ['#figure=arbitrary-axis&axis=%E0%A4%A', '#figure=arbitrary-axis&%ZZ=1', '#figure=%']) {
      const p = parseHash(h);
      expect(p.ok, h).toBe(false);
    }
    const proto = parseHash('#figure=arbitrary-axis&__proto__=1&constructor=2');
    expect(Object.getPrototypeOf({})).toBe(Object.prototype);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    if (proto.ok) expect(applyPartial(SCHEMAS['arbitrary-axis'], SCHEMAS['arbitrary-axis'].defaults, proto.partial).ok).toBe(false);
  });

  it(`formatHash → parseHash → applyPartial gives the state back (share links), ${RUNS} runs`, () => {
    // Components are kept at |x| ≥ 1e-3 or 0: the hash writes 4 decimals (see the report on tiny components).
    const comp = fc.oneof(fc.constant(0), fc.double({ min: 1e-3, max: 50, noNaN: true }), fc.double({ min: -50, max: -1e-3, noNaN: true }));
    fc.assert(
      fc.property(fc.constantFrom(...FIGURE_NAMES), fc.array(fc.tuple(comp, comp, comp, fc.double({ min: -1, max: 1, noNaN: true })), { minLength: 1, maxLength: 1 }), (name, [[x, y, z, a]]) => {
        const schema = SCHEMAS[name];
        const partial: Record<string, unknown> = {};
        for (const [k, f] of Object.entries(schema.fields)) {
          if (f.kind === 'vec3') partial[k] = [x, y, z];
          else if (f.kind === 'angle') partial[k] = a * Math.PI;
          else if (f.kind === 'int' || f.kind === 'number') partial[k] = f.min + Math.abs(a) * (f.max - f.min);
          else if (f.kind === 'enum') partial[k] = f.values[Math.floor(Math.abs(a) * (f.values.length - 1))];
          else partial[k] = a > 0;
        }
        const s = applyPartial(schema, schema.defaults, partial);
        fc.pre(s.ok);
        if (!s.ok) return;
        const back = parseHash(`#${formatHash(schema, s.value)}`);
        expect(back.ok).toBe(true);
        if (!back.ok) return;
        const t = applyPartial(schema, schema.defaults, back.partial);
        expect(t.ok, JSON.stringify(back.partial)).toBe(true);
        if (!t.ok) return;
        for (const [k, f] of Object.entries(schema.fields)) {
          if (f.kind === 'vec3') (t.value[k] as readonly number[]).forEach((c, i) => expect(Math.abs(c - (s.value[k] as readonly number[])[i]!)).toBeLessThanOrEqual(5.1e-5));
          else if (f.kind === 'angle') expect(Math.abs((t.value[k] as number) - (s.value[k] as number))).toBeLessThanOrEqual((0.0051 * Math.PI) / 180);
          else if (f.kind === 'number') expect(Math.abs((t.value[k] as number) - (s.value[k] as number))).toBeLessThanOrEqual(5.1e-5);
          else expect(t.value[k]).toEqual(s.value[k]);
        }
      }),
      { numRuns: RUNS },
    );
  });
});

describe('attribute parser (one field from its text)', () => {
  const fields = Object.values(SCHEMAS).flatMap((s) => Object.entries(s.fields).map(([k, f]) => [s.name, k, f] as const));

  it(`every field of every figure: any text either parses to a finite, in-range value or is refused with text (${RUNS} runs × ${fields.length} fields)`, () => {
    let ok = 0;
    fc.assert(
      fc.property(fieldText, (text) => {
        for (const [, key, f] of fields) {
          const r = noThrow(() => parseField(key, f, text));
          if (r.ok) {
            ok++;
            expect(fieldProblem(f, r.value), `${key}=${JSON.stringify(text.slice(0, 80))}`).toBeNull();
          } else {
            expect(typeof r.message).toBe('string');
            expect(r.message.length).toBeLessThan(400); // 10 kB in, a short message out
          }
        }
      }),
      { numRuns: RUNS },
    );
    expect(ok).toBeGreaterThan(100);
  });

  it('the forms the docs promise parse, and the tricky ones are refused', () => {
    const axis = SCHEMAS['arbitrary-axis'].fields.axis!;
    const angle = SCHEMAS['arbitrary-axis'].fields.angle!;
    for (const t of ['1 1 0', '1,1,0', '[1, 1, 0]', ' 1 , 1 , 0 ']) expect(parseField('axis', axis, t)).toEqual({ ok: true, value: [1, 1, 0] });
    for (const t of ['0 0 0', '-0,-0,-0', 'NaN 1 0', '1e309 0 0', '1,,1', '1 1', '1 1 0 0', '0x1 0 0', '<img src=x onerror=alert(1)>']) expect(parseField('axis', axis, t).ok, t).toBe(false);
    expect(parseField('angle', angle, '30deg')).toEqual({ ok: true, value: Math.PI / 6 });
    expect(parseField('angle', angle, '30')).toEqual({ ok: true, value: Math.PI / 6 });
    expect(parseField('angle', angle, '0.5rad')).toEqual({ ok: true, value: 0.5 });
    for (const t of ['NaN', 'Infinity', '1e309deg', 'deg', '30grad', '−30']) expect(parseField('angle', angle, t).ok, t).toBe(false);
    expect(parseField('angle', angle, '100000')).toEqual({ ok: true, value: Math.PI }); // clamped to the field's range
  });

  it(`quote() (what refusal messages show) is short, single-line text for any input (${RUNS} runs)`, () => {
    fc.assert(
      fc.property(typedValue, (v) => {
        const q = noThrow(() => quote(v));
        expect(q.length).toBeLessThanOrEqual(43);
        expect(q).not.toMatch(/[\u0000-\u001f\u007f]/);
      }),
      { numRuns: RUNS },
    );
  });
});

describe('message / setState objects (tg:set-state → el.setState → applyPartial)', () => {
  const partialArb = fc.oneof(
    { weight: 4, arbitrary: fc.dictionary(fieldName, typedValue, { maxKeys: 5 }) },
    { weight: 1, arbitrary: typedValue },
    { weight: 1, arbitrary: fc.constantFrom(null, undefined, [], [1, 2, 3], 'axis=1,1,0', 42, () => 1, Symbol('s'), new Date(0), /x/) },
    { weight: 1, arbitrary: fc.constantFrom('{"__proto__":{"axis":[0,0,0]}}', '{"constructor":{"prototype":{"x":1}}}', '{"axis":[1,0,0],"__proto__":1}', '{"axis":"1 1 0","angle":"30deg"}').map((j) => JSON.parse(j) as unknown) },
  );
  const message = fc.oneof(
    { weight: 3, arbitrary: fc.record({ type: fc.constant('tg:set-state'), state: partialArb }) },
    { weight: 1, arbitrary: fc.record({ type: fc.oneof(fc.constant('tg:set-state'), fc.string({ maxLength: 12 })), state: partialArb }, { requiredKeys: [] }) },
    { weight: 1, arbitrary: typedValue },
  );

  it(`never throws; an accepted partial gives a finite, in-range state; a refused one leaves the state as it was (${RUNS} runs × 13 figures)`, () => {
    let accepted = 0;
    fc.assert(
      fc.property(message, fc.constantFrom(...FIGURE_NAMES), (data, name) => {
        // the iframe page's filter: only { type: 'tg:set-state', state } goes on to setState
        if (!data || typeof data !== 'object' || (data as { type?: unknown }).type !== 'tg:set-state') return;
        const state = (data as { state?: unknown }).state;
        const schema = SCHEMAS[name];
        const before = schema.defaults;
        const snapshot = JSON.stringify(before);
        const r = noThrow(() => applyPartial(schema, before, state));
        expect(JSON.stringify(before)).toBe(snapshot);
        if (r.ok) {
          accepted++;
          expect(stateProblem(schema, r.value)).toBeNull();
        } else expect(r.message.length).toBeGreaterThan(0);
      }),
      { numRuns: RUNS * 2 },
    );
    expect(accepted).toBeGreaterThan(20);
    expect(({} as Record<string, unknown>).x).toBeUndefined(); // no prototype pollution
  });

  it('an accepted vector is a frozen copy: mutating what the caller passed does not change the state', () => {
    const schema = SCHEMAS['arbitrary-axis'];
    const axis = [1, 2, 3];
    const r = applyPartial(schema, schema.defaults, { axis });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    axis[0] = NaN;
    expect(r.value.axis).toEqual([1, 2, 3]);
    expect(() => ((r.value.axis as unknown as number[])[0] = 5)).toThrow(TypeError);
  });
});

// The figures' derive() is what turns an accepted state into numbers: it must give finite numbers or refuse with a
// RangeError (the element then keeps the last good state). Runs for every figure module that exists.
const SCENES = resolve(import.meta.dirname, '../../src/scenes');
const built = readdirSync(SCENES).filter((d) => existsSync(resolve(SCENES, d, 'figure.ts')) && (FIGURE_NAMES as readonly string[]).includes(d)) as FigureName[];

function nonFinitePath(x: unknown, path = 'derived', seen = new Set<unknown>()): string | null {
  if (typeof x === 'number') return Number.isFinite(x) ? null : `${path} = ${x}`;
  if (!x || typeof x !== 'object' || seen.has(x)) return null;
  seen.add(x);
  if (ArrayBuffer.isView(x)) {
    const a = x as unknown as ArrayLike<number>;
    for (let i = 0; i < a.length; i++) if (typeof a[i] === 'number' && !Number.isFinite(a[i])) return `${path}[${i}] = ${a[i]}`;
    return null;
  }
  for (const [k, v] of Object.entries(x)) {
    const p = nonFinitePath(v, `${path}.${k}`, seen);
    if (p) return p;
  }
  return null;
}

describe.each(built)('derive() of %s under fuzzed accepted states', (name) => {
  it(`gives finite numbers and a finite description, or refuses with a RangeError (${RUNS} runs)`, async () => {
    const def = ((await import(`../../src/scenes/${name}/figure.ts`)) as { default: FigureDefinition }).default;
    const schema = SCHEMAS[name];
    const vecComp = fc.oneof(fc.double({ min: -2, max: 2, noNaN: true }), fc.constantFrom(0, 1e-300, -1e-300, 1e6, -1e6, 5e-324, 1e-8), fc.double({ noNaN: true, noDefaultInfinity: true }));
    const valueFor = (f: Field): fc.Arbitrary<unknown> => {
      switch (f.kind) {
        case 'vec3': return fc.oneof(fc.tuple(vecComp, vecComp, vecComp), fc.constantFrom([0, 1, 0], [0, -1, 0], [0, 1e-12, 0], [1e-300, 1, 0], [0, 1, 1e-17]), vecText);
        case 'angle': return fc.oneof(fc.double({ noNaN: true, noDefaultInfinity: true }), fc.constantFrom(0, Math.PI, -Math.PI, 1e-300), angleText);
        case 'number':
        case 'int': return fc.oneof(fc.double({ noNaN: true, noDefaultInfinity: true }), fc.integer({ min: f.min - 2, max: f.max + 2 }));
        case 'enum': return fc.constantFrom(...f.values);
        case 'boolean': return fc.boolean();
      }
    };
    const partial = fc.record(Object.fromEntries(Object.entries(schema.fields).map(([k, f]) => [k, valueFor(f)])), { requiredKeys: [] });
    let derived = 0;
    fc.assert(
      fc.property(partial, (p) => {
        const r = applyPartial(schema, schema.defaults, p);
        if (!r.ok) return;
        let d: unknown;
        try {
          d = def.derive(r.value);
        } catch (error) {
          expect(error, `derive threw for ${JSON.stringify(r.value)}`).toBeInstanceOf(RangeError);
          return;
        }
        derived++;
        expect(nonFinitePath(d), JSON.stringify(r.value)).toBeNull();
        const text = def.describe(r.value, d);
        expect(typeof text).toBe('string');
        expect(text, JSON.stringify(r.value)).not.toMatch(/NaN|Infinity|undefined/);
      }),
      { numRuns: RUNS },
    );
    expect(derived).toBeGreaterThan(RUNS / 4);
  });
});
