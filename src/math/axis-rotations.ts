// Rotations about the coordinate axes, counter-clockwise seen from the positive axis: R(θ, x), R(θ, y), R(θ, z) (6.36)–(6.39).
import { checkNumber } from './errors.ts';
import type { Mat4 } from './types.ts';

/**
 * R(θ, x) = [[1, 0, 0, 0], [0, cos θ, −sin θ, 0], [0, sin θ, cos θ, 0], [0, 0, 0, 1]]; R(90°, x) takes y to z.
 * @equation 6.38
 */
export function rotationX(theta: number): Mat4 {
  checkNumber('rotationX', 'angle θ', theta);
  const c = Math.cos(theta), s = Math.sin(theta);
  return [1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1];
}

/**
 * R(θ, y) = [[cos θ, 0, sin θ, 0], [0, 1, 0, 0], [−sin θ, 0, cos θ, 0], [0, 0, 0, 1]]; R(90°, y) takes z to x.
 * @equation 6.39
 */
export function rotationY(theta: number): Mat4 {
  checkNumber('rotationY', 'angle θ', theta);
  const c = Math.cos(theta), s = Math.sin(theta);
  return [c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1];
}

/**
 * R(θ, z) = [[cos θ, −sin θ, 0, 0], [sin θ, cos θ, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]] (−sin in row 1, column 2:
 * counter-clockwise); R(90°, z) [1 0 0 1]ᵀ = [0 1 0 1]ᵀ (6.37).
 * @equation 6.36
 * @equation 6.37
 */
export function rotationZ(theta: number): Mat4 {
  checkNumber('rotationZ', 'angle θ', theta);
  const c = Math.cos(theta), s = Math.sin(theta);
  return [c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}
