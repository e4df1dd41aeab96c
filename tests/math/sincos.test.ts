// The internal sin/cos pair used by R(θ, v) (src/math/sincos.ts): within 1 ulp of Math.sin and Math.cos everywhere.
import { describe, expect, it } from 'vitest';
import './matchers.ts';
import { seededRandom } from './reference.ts';
import { SC, sinCos } from '../../src/math/sincos.ts';

/** The spacing of doubles at x (the subnormal spacing for tiny x). */
function ulp(x: number): number {
  const a = Math.abs(x);
  if (a < 2 ** -1021) return 2 ** -1074;
  return 2 ** (Math.floor(Math.log2(a)) - 52);
}

function worstUlps(angles: Iterable<number>): { sin: number; cos: number; at: number } {
  let ws = 0, wc = 0, at = NaN;
  for (const t of angles) {
    sinCos(t);
    const es = Math.abs(SC.sin - Math.sin(t)) / ulp(Math.sin(t));
    const ec = Math.abs(SC.cos - Math.cos(t)) / ulp(Math.cos(t));
    if (es > ws || ec > wc) at = t;
    ws = Math.max(ws, es);
    wc = Math.max(wc, ec);
  }
  return { sin: ws, cos: wc, at };
}

describe('(6.64) sin θ and cos θ for R(θ, v), from one argument reduction', () => {
  it('(6.64) within 1 ulp of Math.sin / Math.cos for 200,000 random angles from |θ| ≤ 1 to |θ| ≤ 1e7', () => {
    const rand = seededRandom(99);
    const scales = [1, 4, 100, 1e4, 1.6e6, 1e7];
    const w = worstUlps(Array.from({ length: 200_000 }, (_, i) => (2 * rand() - 1) * (scales[i % scales.length] as number)));
    expect(w.sin, `at θ = ${w.at}`).toBeLessThanOrEqual(1);
    expect(w.cos, `at θ = ${w.at}`).toBeLessThanOrEqual(1);
  });

  it('(6.64) within 1 ulp next to every multiple of π/2 up to ±2000·π/2, where the reduction cancels', () => {
    const angles: number[] = [];
    for (let k = -2000; k <= 2000; k++) for (const d of [0, 1e-16, -1e-16, 1e-12, -3e-9]) angles.push((k * Math.PI) / 2 + d);
    const w = worstUlps(angles);
    expect(w.sin, `at θ = ${w.at}`).toBeLessThanOrEqual(1);
    expect(w.cos, `at θ = ${w.at}`).toBeLessThanOrEqual(1);
  });

  it('(6.64) exact at the edges: ±0, subnormal, π/4, the reduction limit and the Math fallback beyond it', () => {
    sinCos(0);
    expect([SC.sin, SC.cos]).toEqual([0, 1]);
    sinCos(-0);
    expect(Object.is(SC.sin, -0)).toBe(true);
    for (const t of [5e-324, 1e-300, 1e-8, Math.PI / 4, -Math.PI / 4, 2 ** 20 * 1.5707963267341256 * 0.999999, 2 ** 21, 1e300, -1e300]) {
      const w = worstUlps([t]);
      expect(w.sin, `at θ = ${t}`).toBeLessThanOrEqual(1);
      expect(w.cos, `at θ = ${t}`).toBeLessThanOrEqual(1);
    }
  });
});
