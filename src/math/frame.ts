// Gram–Schmidt with the cross product (6.32)–(6.35): an orthonormal right-handed frame ⟨t, u, v⟩ around an axis v.
import type { Frame, Vec3 } from './types.ts';
import { unitDefect } from './rodrigues.ts';
import { unitAxis } from './vec3.ts';

/** (x, y, z)/√(x² + y² + z²) to first order, for a vector already unit to rounding: removes most of the rounding in its length. */
function pullToUnit(x: number, y: number, z: number): Vec3 {
  const d = unitDefect(x, y, z) / 2;
  return [x - x * d, y - y * d, z - z * d];
}

/**
 * ⟨t, u, v⟩ with v = v/‖v‖, t = (y × v)/‖y × v‖ (6.32) and u = v × t (6.33); y × v = (v_z, 0, −v_x).
 *
 * When v = ±y, y × v = 0 and a fixed frame is used. Corrects the source: its (6.35) ⟨−z, −x, −y⟩ is
 * LEFT-handed ((−z) × (−x) = +y ≠ −y). Follows the "How to make an orthogonal coordinate system" card instead:
 * v = +y → ⟨x, −z, y⟩ and v = −y → ⟨x, z, −y⟩, both right-handed and both the limit of (6.32)–(6.33) as v
 * approaches ±y from the +z side (t = x in both). (The source's (6.34) ⟨z, x, y⟩ for v = +y is right-handed too,
 * but is the limit from the −x side; the card's choice keeps t = x for both poles.)
 *
 * t is computed from v's own x and z components (not from the rounded unit vector), so axes 1e-12 from ±y,
 * subnormal components and |v| from 1e-300 to 1e300 give a frame orthonormal to rounding.
 * The same frame serves (6.59), whose own special case "⟨±x, ±y, z⟩" is wrong (it puts v on z, not on ±y).
 * Throws a RangeError for a zero, NaN or infinite v.
 * @equation 6.32
 * @equation 6.33
 * @equation 6.34
 * @equation 6.35
 * @equation 6.59
 */
export function orthonormalFrame(v: Vec3): Frame {
  const w = unitAxis('orthonormalFrame', 'v', v);
  let ax = v[0], az = v[2];
  const m2 = Math.max(Math.abs(ax), Math.abs(az));
  if (m2 === 0) {
    return w[1] > 0 ? { t: [1, 0, 0], u: [0, 0, -1], v: [0, 1, 0] } : { t: [1, 0, 0], u: [0, 0, 1], v: [0, -1, 0] };
  }
  // t from v's own x and z, scaled by their own max so the squares cannot underflow (v 1e-300 from ±y).
  ax /= m2;
  az /= m2;
  const h = Math.sqrt(ax * ax + az * az);
  const t: Vec3 = pullToUnit(az / h, 0, -ax / h);
  // u = v × t = (v_y t_z, v_z t_x − v_x t_z, −v_y t_x); the middle term is ‖(v_x, v_z)‖/‖v‖ = (m2/M)·h/‖v/M‖,
  // one quotient instead of a rounded sum of two products.
  const M = Math.max(m2, Math.abs(v[1]));
  const r = m2 / M, y = v[1] / M;
  const uy = (r * h) / Math.sqrt(r * r * h * h + y * y);
  const vv = pullToUnit(w[0], w[1], w[2]);
  const u: Vec3 = pullToUnit(vv[1] * t[2], uy, -vv[1] * t[0]);
  return { t, u, v: vv };
}
