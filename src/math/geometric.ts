// The geometric way (6.52)–(6.58): rotate v about x into the xz-plane, then about y onto z; five steps build R(θ, v).
import { checkNumber, fail } from './errors.ts';
import type { Mat4, Vec3 } from './types.ts';
import { rotationZ } from './axis-rotations.ts';
import { multiply, transpose4 } from './mat4.ts';
import { unitDefect } from './rodrigues.ts';

const SAFE_MAX = 2 ** 500;
const SAFE_MIN = 2 ** -500;

/** v's components scaled (by its max |component| only when outside [2^-500, 2^500]) so squares stay finite; checks v. */
function scaledAxis(fn: string, v: unknown): Vec3 {
  if (!(Array.isArray(v) || ArrayBuffer.isView(v)) || (v as ArrayLike<number>).length !== 3) {
    fail(fn, 'axis v', 'must be a finite non-zero vector (a Vec3)', v);
  }
  const w = v as ArrayLike<number>;
  const x = w[0] as number, y = w[1] as number, z = w[2] as number;
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (!(m > 0 && m < Infinity)) fail(fn, 'axis v', 'must be a finite non-zero vector', v);
  return m > SAFE_MAX || m < SAFE_MIN ? [x / m, y / m, z / m] : [x, y, z];
}

/**
 * cos φx, sin φx (6.53), (6.54) and cos φy, sin φy (6.56), (6.57), from the scaled components (internal).
 * v need not be unit: each pair is normalized by its own length, which is what the chapter's z/d, y/d and
 * d, x are for a unit v.
 */
function cosSines(x: number, y: number, z: number): { cx: number; sx: number; cy: number; sy: number } {
  const my = Math.max(Math.abs(y), Math.abs(z));
  let cx = 1, sx = 0;
  let d = 0; // ‖(y, z)‖ in the scaled units
  if (my > 0) {
    // scale (y, z) by its own max so d cannot underflow even when v is 1e-300 from ±x
    const yy = y / my, zz = z / my;
    const h = Math.sqrt(yy * yy + zz * zz);
    cx = zz / h;
    sx = yy / h;
    d = my * h;
  }
  // v_xz = (x, 0, d) up to the length of v; normalize the pair, which absorbs v's length and rounding.
  const mx = Math.max(Math.abs(x), d);
  const xs = x / mx, ds = d / mx;
  const r = Math.sqrt(xs * xs + ds * ds);
  let cy = ds / r, sy = xs / r;
  // Both pairs come from a division by a rounded square root: pull them onto cos² + sin² = 1 (to first order).
  const ex = unitDefect(cx, sx, 0), ey = unitDefect(cy, sy, 0);
  cx -= (cx * ex) / 2;
  sx -= (sx * ex) / 2;
  cy -= (cy * ey) / 2;
  sy -= (sy * ey) / 2;
  return { cx, sx, cy, sy };
}

/**
 * d = √(y² + z²), φx and φy of the geometric way for the unit axis v̂ = v/‖v‖ = (x, y, z):
 * cos φx = z/d (6.53), sin φx = y/d (6.54), cos φy = d (6.56), sin φy = x (6.57).
 * When v = ±x (d = 0), the source divides by zero; here φx = 0 (no x-rotation is needed: v is already in the xz-plane).
 * @equation 6.53
 * @equation 6.54
 * @equation 6.56
 * @equation 6.57
 */
export function geometricAngles(v: Vec3): { readonly d: number; readonly phiX: number; readonly phiY: number } {
  const [x, y, z] = scaledAxis('geometricAngles', v);
  const { cx, sx, cy, sy } = cosSines(x, y, z);
  return { d: cy, phiX: Math.atan2(sx, cx), phiY: Math.atan2(sy, cy) };
}

/**
 * Step 1, R(φx, x) = [[1, 0, 0, 0], [0, z/d, −y/d, 0], [0, y/d, z/d, 0], [0, 0, 0, 1]] (6.55): rotates v about x
 * into the xz-plane, v_xz = (x, 0, d), and v's yz-projection (0, y, z) onto the z-axis (Fig. 6.7).
 * v need not be unit (only y/d and z/d are used). When v = ±x (d = 0), returns I (the source is silent there).
 * @equation 6.55
 */
export function toXZPlane(v: Vec3): Mat4 {
  const [x, y, z] = scaledAxis('toXZPlane', v);
  const { cx, sx } = cosSines(x, y, z);
  return [1, 0, 0, 0, 0, cx, -sx, 0, 0, sx, cx, 0, 0, 0, 0, 1];
}

/**
 * Step 2, the rotation about y that takes v_xz = (x, 0, d) onto z: R(−φy, y) = [[d, 0, −x, 0], [0, 1, 0, 0],
 * [x, 0, d, 0], [0, 0, 0, 1]] for the unit axis v̂ = (x, y, z), d = √(y² + z²).
 * Corrects the source's (6.58), which prints R(φy, y) with +x in row 1 column 3 and −x in row 3 column 1: that
 * matrix takes v_xz to (2xd, 0, d² − x²), away from z. Takes the ORIGINAL axis v (not v_xz); v need not be unit.
 * @equation 6.58
 */
export function xzToZ(v: Vec3): Mat4 {
  const [x, y, z] = scaledAxis('xzToZ', v);
  const { cy, sy } = cosSines(x, y, z);
  return [cy, 0, -sy, 0, 0, 1, 0, 0, sy, 0, cy, 0, 0, 0, 0, 1];
}

/**
 * R(φ) of the geometric way, the rotation that takes v̂ to z: R(φ) = R(−φy, y) R(φx, x), corrected (6.58) times (6.55).
 * @equation 6.52
 * @equation 6.55
 * @equation 6.58
 */
export function alignToZGeometric(v: Vec3): Mat4 {
  const [x, y, z] = scaledAxis('alignToZGeometric', v);
  const { cx, sx, cy, sy } = cosSines(x, y, z);
  // [[cy, 0, −sy], [0, 1, 0], [sy, 0, cy]] · [[1, 0, 0], [0, cx, −sx], [0, sx, cx]]
  return [cy, -sy * sx, -sy * cx, 0, 0, cx, -sx, 0, sy, cy * sx, cy * cx, 0, 0, 0, 0, 1];
}

/** One of the five steps of the geometric card, for a figure that scrubs through them. */
export interface GeometricStep {
  /** 1 … 5, the order in which the steps act on a column vector (step 1 acts first: rightmost in the product). */
  readonly step: 1 | 2 | 3 | 4 | 5;
  readonly label: string;
  /** The chapter equation the step's matrix comes from. */
  readonly equation: string;
  readonly matrix: Mat4;
}

/**
 * The five steps of "How to rotate about an arbitrary axis, the geometric way" for angle θ and axis v, in order:
 * S1 = R(φx, x) (6.55), S2 = R(−φy, y) (corrected 6.58), S3 = R(θ, z) (6.36), S4 = S2ᵀ = R(φy, y), S5 = S1ᵀ = R(−φx, x).
 * Their product, applied to a column vector, is S5 S4 S3 S2 S1 = R(θ, v) (6.52) — step 1 is the RIGHTMOST factor.
 * @equation 6.52
 */
export function geometricSteps(theta: number, v: Vec3): readonly GeometricStep[] {
  checkNumber('geometricSteps', 'angle θ', theta);
  scaledAxis('geometricSteps', v);
  const s1 = toXZPlane(v);
  const s2 = xzToZ(v);
  return [
    { step: 1, label: 'Rotate v about x into the xz-plane: R(φx, x)', equation: '6.55', matrix: s1 },
    { step: 2, label: 'Rotate v_xz about y onto the z-axis: R(−φy, y)', equation: '6.58', matrix: s2 },
    { step: 3, label: 'Rotate by θ about the z-axis: R(θ, z)', equation: '6.36', matrix: rotationZ(theta) },
    { step: 4, label: 'Rotate about y by the opposite of step 2: R(φy, y)', equation: '6.58', matrix: transpose4(s2) },
    { step: 5, label: 'Rotate about x by the opposite of step 1: R(−φx, x)', equation: '6.55', matrix: transpose4(s1) },
  ];
}

/**
 * R(θ, v) = R⁻¹(φ) R(θ, z) R(φ) (6.52) with the geometric R(φ) = R(−φy, y) R(φx, x): the product S5 S4 S3 S2 S1
 * of the five steps. Any finite non-zero v (unitized implicitly); v = ±x skips the x-rotation.
 * @equation 6.52
 */
export function rotationAboutAxisGeometric(theta: number, v: Vec3): Mat4 {
  checkNumber('rotationAboutAxisGeometric', 'angle θ', theta);
  scaledAxis('rotationAboutAxisGeometric', v);
  const A = alignToZGeometric(v);
  return multiply(transpose4(A), multiply(rotationZ(theta), A));
}
