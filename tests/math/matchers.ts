// The one shared matcher: arrays of numbers (Vec3, Vec4, Mat3, Mat4) equal within an absolute tolerance, reporting the max abs diff.
import { expect, vi } from 'vitest';

// Shared by every math test file (they all import this one): property tests with 1,000+ cases and the 10,000-case
// sweeps may take longer than vitest's 5 s default on a busy machine.
vi.setConfig({ testTimeout: 120_000 });

/** max_i |a_i − b_i| (NaN when any entry is NaN or the lengths differ). Independent of src/math on purpose. */
export function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) return NaN;
  let m = 0;
  for (let i = 0; i < a.length; i++) {
    const d = Math.abs((a[i] as number) - (b[i] as number));
    if (Number.isNaN(d)) return NaN;
    if (d > m) m = d;
  }
  return m;
}

function show(a: ArrayLike<number>): string {
  const n = a.length;
  const w = n === 16 ? 4 : n === 9 ? 3 : n;
  const rows: string[] = [];
  for (let r = 0; r < n / w; r++) rows.push(Array.from({ length: w }, (_, c) => String(a[w * r + c])).join(', '));
  return rows.length > 1 ? `\n    [${rows.join(']\n    [')}]` : `[${rows[0]}]`;
}

interface CloseMatchers<R = unknown> {
  /** Every entry within `tol` (absolute) of `expected`; the failure message gives the max abs diff and where. */
  toBeCloseArray(expected: ArrayLike<number>, tol?: number): R;
}

declare module 'vitest' {
  // eslint-disable-next-line @typescript-eslint/no-empty-object-type
  interface Matchers<T = any> extends CloseMatchers<T> {}
}

expect.extend({
  toBeCloseArray(received: ArrayLike<number>, expected: ArrayLike<number>, tol = 1e-15) {
    const okShape = received != null && expected != null && received.length === expected.length;
    const d = okShape ? maxDiff(received, expected) : NaN;
    let where = -1;
    if (okShape) for (let i = 0; i < received.length; i++) if (!(Math.abs((received[i] as number) - (expected[i] as number)) <= tol)) { where = i; break; }
    const pass = okShape && d <= tol;
    const w = received?.length === 16 ? 4 : received?.length === 9 ? 3 : 0;
    const at = where < 0 ? '' : w ? ` (first at row ${Math.floor(where / w) + 1}, column ${(where % w) + 1})` : ` (first at index ${where})`;
    return {
      pass,
      message: () =>
        okShape
          ? `expected arrays ${pass ? 'not ' : ''}to agree within ${tol}; max abs diff ${d}${at}\n  received ${show(received)}\n  expected ${show(expected)}`
          : `expected arrays of the same length, got ${received?.length} and ${expected?.length}`,
    };
  },
});

export {};
