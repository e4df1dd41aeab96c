// States at the ends of, and inside, every field's range of a figure's schema: k = 0–3 put every field at one end
// or the other (vectors at their largest, in four sign patterns), k ≥ 4 pick values inside at random (seeded, so a
// run is repeatable). `playing` (boolean) is left alone: a state to look at, not one that moves.
import type { Field } from '../../src/embed/schema.ts';

export type Rand = () => number;

/** A seeded generator of numbers in [−1, 1). */
export function seededRand(seed: number): Rand {
  let s = seed;
  return () => ((s = (s * 1103515245 + 12345) % 2147483648) / 2147483648) * 2 - 1;
}

function value(f: Field, k: number, rand: Rand): unknown {
  const pick = (lo: number, hi: number) => (k < 4 ? (k % 2 ? hi : lo) : lo + ((rand() + 1) / 2) * (hi - lo));
  switch (f.kind) {
    case 'vec3': {
      const m = f.nonZero && f.maxAbs === undefined ? 1 : (f.maxAbs ?? 1e6);
      const signs = [[-1, -1, -1], [1, 1, 1], [-1, 1, -1], [1, -1, 1]][k];
      return signs ? signs.map((x) => x * m) : [rand() * m, rand() * m, rand() * m];
    }
    case 'angle': return pick(f.min ?? -2 * Math.PI, f.max ?? 2 * Math.PI);
    case 'number': return pick(f.min, f.max);
    case 'int': return Math.round(pick(f.min, f.max));
    case 'enum': return f.values[k % f.values.length];
    case 'boolean': return k % 2 === 1;
  }
}

/** The k-th extreme state (a partial state for setState) of a schema's fields. */
export function extremeState(fields: Record<string, Field>, k: number, rand: Rand): Record<string, unknown> {
  return Object.fromEntries(Object.entries(fields).filter(([, f]) => f.kind !== 'boolean').map(([key, f]) => [key, value(f, k, rand)]));
}
