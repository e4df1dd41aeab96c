// Scale S(s), stretch-and-squash S(h, v, d), translation T(a, b, c) and the z-mirror S(1, 1, −1): (6.2)–(6.5).
import { checkNumber } from './errors.ts';
import type { Mat4 } from './types.ts';

/**
 * S(s) = diag(s, s, s, 1), the uniform scale of (6.2); S(h, v, d) = diag(h, v, d, 1), the stretch and squash of (6.3).
 * @equation 6.2
 * @equation 6.3
 */
export function scale(s: number): Mat4;
export function scale(h: number, v: number, d: number): Mat4;
export function scale(h: number, v?: number, d?: number): Mat4 {
  const n = arguments.length;
  if (n === 1) {
    checkNumber('scale', 's', h);
    return [h, 0, 0, 0, 0, h, 0, 0, 0, 0, h, 0, 0, 0, 0, 1];
  }
  if (n !== 3) throw new RangeError(`scale: takes 1 argument S(s) or 3 arguments S(h, v, d), got ${n} arguments`);
  checkNumber('scale', 'h', h);
  checkNumber('scale', 'v', v);
  checkNumber('scale', 'd', d);
  return [h, 0, 0, 0, 0, v as number, 0, 0, 0, 0, d as number, 0, 0, 0, 0, 1];
}

/**
 * T(a, b, c): identity with the offset (a, b, c) in COLUMN 4, so T [x y z 1]ᵀ = [x+a y+b z+c 1]ᵀ (6.4).
 * Corrects the source, whose printed (6.4) puts a and b in column 3 (a shear, not a translation).
 * @equation 6.4
 */
export function translation(a: number, b: number, c: number): Mat4 {
  checkNumber('translation', 'a', a);
  checkNumber('translation', 'b', b);
  checkNumber('translation', 'c', c);
  return [1, 0, 0, a, 0, 1, 0, b, 0, 0, 1, c, 0, 0, 0, 1];
}

/**
 * S(1, 1, −1) = diag(1, 1, −1, 1): converts between left- and right-handed coordinates by negating z (6.5).
 * @equation 6.5
 */
export function mirrorZ(): Mat4 {
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1];
}
