import { unitAxis } from '../../src/math/vec3.ts';
import { rotationEntries4, unitDefect } from '../../src/math/rodrigues.ts';
import { rotationAboutAxis } from '../../src/math/index.ts';
import { mat4, glMatrix } from 'gl-matrix';
glMatrix.setMatrixArrayType(Float64Array as any);
let seed = 1; const rand = () => ((seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 2 ** 32);
const P = 1024, N = 100000;
const axes = Array.from({ length: P }, () => [4 * rand() - 2, 4 * rand() - 2, 4 * rand() - 2] as [number, number, number]);
const ang = Array.from({ length: P }, () => 6 * rand());
let sink = 0;
const out = mat4.create();
function plain(theta: number, v: readonly number[]) {
  const x0 = v[0]!, y0 = v[1]!, z0 = v[2]!; const n = Math.sqrt(x0*x0+y0*y0+z0*z0); const x = x0/n, y = y0/n, z = z0/n;
  const c = Math.cos(theta), s = Math.sin(theta), k = 1 - c;
  return [c + k*x*x, k*x*y - s*z, k*x*z + s*y, 0, k*x*y + s*z, c + k*y*y, k*y*z - s*x, 0, k*x*z - s*y, k*y*z + s*x, c + k*z*z, 0, 0, 0, 0, 1];
}
function plainInv(theta: number, v: readonly number[]) {
  const x0 = v[0]!, y0 = v[1]!, z0 = v[2]!; const n = 1 / Math.sqrt(x0*x0+y0*y0+z0*z0); const x = x0*n, y = y0*n, z = z0*n;
  const c = Math.cos(theta), s = Math.sin(theta), k = 1 - c;
  return [c + k*x*x, k*x*y - s*z, k*x*z + s*y, 0, k*x*y + s*z, c + k*y*y, k*y*z - s*x, 0, k*x*z - s*y, k*y*z + s*x, c + k*z*z, 0, 0, 0, 0, 1];
}
function intoCore(out: number[] | Float64Array, theta: number, v: readonly number[]) {
  const x0 = v[0]!, y0 = v[1]!, z0 = v[2]!; const n = 1 / Math.sqrt(x0*x0+y0*y0+z0*z0); const x = x0*n, y = y0*n, z = z0*n;
  const c = Math.cos(theta), s = Math.sin(theta), k = 1 - c;
  out[0] = c + k*x*x; out[1] = k*x*y - s*z; out[2] = k*x*z + s*y; out[3] = 0; out[4] = k*x*y + s*z; out[5] = c + k*y*y; out[6] = k*y*z - s*x; out[7] = 0;
  out[8] = k*x*z - s*y; out[9] = k*y*z + s*x; out[10] = c + k*z*z; out[11] = 0; out[12] = 0; out[13] = 0; out[14] = 0; out[15] = 1;
  return out;
}
const preOut = new Float64Array(16);
function compOnly(theta: number, v: readonly number[]) {
  let x = v[0]!, y = v[1]!, z = v[2]!;
  const ax = Math.abs(x), ay = Math.abs(y), az = Math.abs(z);
  const m = ax > ay ? (ax > az ? ax : az) : ay > az ? ay : az;
  const r = 1 / Math.sqrt(x * x + y * y + z * z);
  x *= r; y *= r; z *= r;
  let d: number;
  if (m === ax) { const L = Math.abs(x); d = (L - 1) * (L + 1) + (y * y + z * z); }
  else if (m === ay) { const L = Math.abs(y); d = (L - 1) * (L + 1) + (x * x + z * z); }
  else { const L = Math.abs(z); d = (L - 1) * (L + 1) + (x * x + y * y); }
  const c = Math.cos(theta); let s = Math.sin(theta); let k = 1 - c; const kErr = 1 - k - c; k = k - k * d + kErr; s = s - (s * d) / 2;
  const kx = k * x, ky = k * y, kz = k * z, sx = s * x, sy = s * y, sz = s * z, kxy = kx * y, kxz = kx * z, kyz = ky * z;
  return [c + kx * x, kxy - sz, kxz + sy, 0, kxy + sz, c + ky * y, kyz - sx, 0, kxz - sy, kyz + sx, c + kz * z, 0, 0, 0, 0, 1];
}
export function compTS(theta: number, v: readonly number[]) {
  let x = v[0]!, y = v[1]!, z = v[2]!;
  const r = 1 / Math.sqrt(x * x + y * y + z * z);
  x *= r; y *= r; z *= r;
  const x2 = x * x, y2 = y * y, z2 = z * z;
  const s1 = x2 + y2, b1 = s1 - x2, e1 = x2 - (s1 - b1) + (y2 - b1);
  const s2 = s1 + z2, b2 = s2 - s1, e2 = s1 - (s2 - b2) + (z2 - b2);
  const d = s2 - 1 + (e1 + e2);
  const c = Math.cos(theta); let s = Math.sin(theta); let k = 1 - c; const kErr = 1 - k - c; k = k - k * d + kErr; s = s - (s * d) / 2;
  const kx = k * x, ky = k * y, kz = k * z, sx = s * x, sy = s * y, sz = s * z, kxy = kx * y, kxz = kx * z, kyz = ky * z;
  return [c + kx * x, kxy - sz, kxz + sy, 0, kxy + sz, c + ky * y, kyz - sx, 0, kxz - sy, kyz + sx, c + kz * z, 0, 0, 0, 0, 1];
}
export function compBL(theta: number, v: readonly number[]) {
  let x = v[0]!, y = v[1]!, z = v[2]!;
  const r = 1 / Math.sqrt(x * x + y * y + z * z);
  x *= r; y *= r; z *= r;
  const ax = Math.abs(x), ay = Math.abs(y), az = Math.abs(z);
  const x2 = x * x, y2 = y * y, z2 = z * z;
  const bx = +(ax >= ay) & +(ax >= az);
  const by = (1 - bx) & +(ay >= az);
  const bz = 1 - bx - by;
  const d = bx * ((ax - 1) * (ax + 1) + (y2 + z2)) + by * ((ay - 1) * (ay + 1) + (x2 + z2)) + bz * ((az - 1) * (az + 1) + (x2 + y2));
  const c = Math.cos(theta); let s = Math.sin(theta); let k = 1 - c; const kErr = 1 - k - c; k = k - k * d + kErr; s = s - (s * d) / 2;
  const kx = k * x, ky = k * y, kz = k * z, sx = s * x, sy = s * y, sz = s * z, kxy = kx * y, kxz = kx * z, kyz = ky * z;
  return [c + kx * x, kxy - sz, kxz + sy, 0, kxy + sz, c + ky * y, kyz - sx, 0, kxz - sy, kyz + sx, c + kz * z, 0, 0, 0, 0, 1];
}
function viaUnit(theta: number, v: any) { const w = unitAxis('r', 'v', v); return rotationEntries4(Math.cos(theta), Math.sin(theta), w[0], w[1], w[2]); }
const T: Record<string, () => void> = {
  gl: () => { for (let i = 0; i < N; i++) { mat4.fromRotation(out, ang[i & 1023]!, axes[i & 1023] as any); sink += out[1]!; } },
  plain: () => { for (let i = 0; i < N; i++) sink += plain(ang[i & 1023]!, axes[i & 1023]!)[1]!; },
  viaUnit: () => { for (let i = 0; i < N; i++) sink += viaUnit(ang[i & 1023]!, axes[i & 1023]!)[1]!; },
  full: () => { for (let i = 0; i < N; i++) sink += rotationAboutAxis(ang[i & 1023]!, axes[i & 1023]!)[1]; },
  plainInv: () => { for (let i = 0; i < N; i++) sink += plainInv(ang[i & 1023]!, axes[i & 1023]!)[1]!; },
  compOnly: () => { for (let i = 0; i < N; i++) sink += compOnly(ang[i & 1023]!, axes[i & 1023]!)[1]!; },
  compTS: () => { for (let i = 0; i < N; i++) sink += compTS(ang[i & 1023]!, axes[i & 1023]!)[1]!; },
  compBL: () => { for (let i = 0; i < N; i++) sink += compBL(ang[i & 1023]!, axes[i & 1023]!)[1]!; },
  intoLiteral: () => { for (let i = 0; i < N; i++) sink += intoCore([0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0], ang[i & 1023]!, axes[i & 1023]!)[1]!; },
  defect: () => { for (let i = 0; i < N; i++) { const a = axes[i & 1023]!; sink += unitDefect(a[0], a[1], a[2]); } },
};
const res: Record<string, number[]> = {};
if (process.argv[2] !== 'noperf') for (let r = 0; r < 21; r++) for (const [k, f] of Object.entries(T)) { const t0 = process.cpuUsage(); f(); const d = process.cpuUsage(t0); (res[k] ??= []).push((d.user + d.system) * 1e3 / N); }
for (const [k, v] of Object.entries(res)) { v.sort((a, b) => a - b); console.log(k.padEnd(10), v[10]!.toFixed(1), 'ns'); }
console.log(sink > 0);
