// The panels' number formats (src/embed/dom.ts fmt, fmtSmall) and the cell widths they are given
// (src/embed/matrix-view.ts cellChars). Expected texts are written out by hand.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fmt, fmtSmall } from '../../src/embed/dom.ts';
import { cellChars } from '../../src/embed/matrix-view.ts';

const SUP = '⁰¹²³⁴⁵⁶⁷⁸⁹';
/** "2.2 × 10⁻¹⁶" → 2.2e-16, by reading the text (not by calling the formatter again). */
function readSmall(text: string): { mantissa: number; value: number } {
  const m = /^(−?)(\d\.\d) × 10⁻([⁰¹²³⁴⁵⁶⁷⁸⁹]+)$/.exec(text);
  if (!m) throw new Error(`not a small number: "${text}"`);
  const power = Number([...m[3]!].map((c) => SUP.indexOf(c)).join(''));
  const mantissa = Number(m[2]);
  return { mantissa, value: (m[1] ? -1 : 1) * Number(`${m[2]}e-${power}`) };
}

describe('fmt: two decimals, a true minus sign, no "−0.00"', () => {
  it('by hand', () => {
    expect(fmt(0.625)).toBe('0.63'); // toFixed's rounding of the double nearest 0.625 (exactly 0.625): up
    expect(fmt(-0.5)).toBe('−0.50');
    expect(fmt(-0.001)).toBe('0.00');
    expect(fmt(-0)).toBe('0.00');
    expect(fmt(-12.345, 1)).toBe('−12.3');
    expect(fmt(3, 0)).toBe('3');
  });
});

describe('fmtSmall: "0", two decimals, or a mantissa from 1.0 to 9.9 times a power of ten', () => {
  it('by hand', () => {
    expect(fmtSmall(0)).toBe('0');
    expect(fmtSmall(0.25)).toBe('0.25');
    expect(fmtSmall(0.005)).toBe('0.01');
    expect(fmtSmall(0.00499)).toBe('5.0 × 10⁻³');
    expect(fmtSmall(2.220446049250313e-16)).toBe('2.2 × 10⁻¹⁶');
    expect(fmtSmall(5.551115123125783e-17)).toBe('5.6 × 10⁻¹⁷');
    // 9.96e-11 rounds up to the next power: it once printed "10.0 × 10⁻¹¹"
    expect(fmtSmall(9.96e-11)).toBe('1.0 × 10⁻¹⁰');
    expect(fmtSmall(9.99e-3 / 10)).toBe('1.0 × 10⁻³');
    // The smallest double: the power of ten was 0 here, and x / 0 was Infinity
    expect(fmtSmall(5e-324)).toBe('4.9 × 10⁻³²⁴');
    expect(fmtSmall(-3e-9)).toBe('−3.0 × 10⁻⁹');
    expect(fmtSmall(Number.NaN)).toBe('NaN');
  });

  it('property: below 0.005 it reads back within half its last digit, with a mantissa of 1.0 to 9.9', () => {
    fc.assert(fc.property(fc.double({ min: Number.MIN_VALUE, max: 0.004999, noNaN: true }), (x) => {
      const { mantissa, value } = readSmall(fmtSmall(x));
      expect(mantissa).toBeGreaterThanOrEqual(1);
      expect(mantissa).toBeLessThan(10);
      // half a unit in the mantissa's last place (0.05 × the power of ten), with room for the doubles' own rounding
      expect(Math.abs(value - x)).toBeLessThanOrEqual(0.05 * (value / mantissa) * (1 + 1e-9));
    }), { numRuns: 2000 });
  });
});

describe('cellChars: how wide a number is in widths of "0", erring wide', () => {
  it('by hand: a digit is 1, "−" 1.35 (DejaVu Sans: 0.838 em against 0.636 for "0"), "." 0.5', () => {
    expect(cellChars('−0.00')).toBe(4.85);
    expect(cellChars('−100.00')).toBe(6.85);
    expect(cellChars('12')).toBe(2);
    expect(cellChars('−1')).toBe(2.35);
  });
});
