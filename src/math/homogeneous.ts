// Homogeneous points and vectors (6.6), (6.7): the same x, y, z with w = 1 for a point and w = 0 for a vector.
import { checkNumber } from './errors.ts';
import type { Vec4 } from './types.ts';

/**
 * The point at (x, y, z) as a homogeneous column [x y z 1]ᵀ (section 6.3: "w will always equal one for points").
 * @equation 6.6
 */
export function point(x: number, y: number, z: number): Vec4 {
  checkNumber('point', 'x', x);
  checkNumber('point', 'y', y);
  checkNumber('point', 'z', z);
  return [x, y, z, 1];
}

/**
 * The vector v = (x, y, z) of (6.6) in its homogeneous representation V = [x y z 0]ᵀ (6.7).
 * @equation 6.6
 * @equation 6.7
 */
export function vector(x: number, y: number, z: number): Vec4 {
  checkNumber('vector', 'x', x);
  checkNumber('vector', 'y', y);
  checkNumber('vector', 'z', z);
  return [x, y, z, 0];
}
