// `npm run bench`: src/math against gl-matrix and three.js on the same work in the same run, in interleaved rounds.
// Prints the median ns/op of each, the ratio to gl-matrix, and how it was run. A plain script (tsx), not vitest bench.
//
// Work (a) builds R(θ, v) for non-unit axes v (peers that need a unit axis normalize it inside the timed loop);
// (b) multiplies two 4×4 matrices; (c) transforms 100,000 points stored as x, y, z triples in a Float64Array.
// Each library is used the way its documentation shows: gl-matrix and three.js write into preallocated outputs,
// src/math returns new arrays (except transformPoints, its one hot path with an output argument).
import { cpus } from 'node:os';
import { glMatrix, mat4, vec3 } from 'gl-matrix';
import * as THREE from 'three';
import { multiply, rotationAboutAxis, rotationAboutAxisByFrames, rotationAboutAxisGeometric, transform, transformPoints } from '../../src/math/index.ts';
import type { Mat4 } from '../../src/math/index.ts';

glMatrix.setMatrixArrayType(Float64Array as unknown as ArrayConstructor); // double precision, like src/math and three.js

const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 21);
const POOL = 1024;

// ---- deterministic inputs ----
let seed = 12345;
const rand = () => ((seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 2 ** 32);
const axes: [number, number, number][] = Array.from({ length: POOL }, () => [4 * rand() - 2, 4 * rand() - 2, 4 * rand() - 2 + 1e-3]);
const angles = Array.from({ length: POOL }, () => (4 * rand() - 2) * Math.PI);
const mats: Mat4[] = Array.from({ length: POOL }, (_, i) => multiply(rotationAboutAxis(angles[i] as number, axes[i] as [number, number, number]), [1, 0, 0, rand(), 0, 1, 0, rand(), 0, 0, 1, rand(), 0, 0, 0, 1]));
const glMats = mats.map((m) => mat4.transpose(mat4.create(), m as unknown as mat4)); // gl-matrix is column-major
const threeMats = mats.map((m) => new THREE.Matrix4().set(...m));
const NPOINTS = 100_000;
const src = new Float64Array(3 * NPOINTS).map(() => 200 * rand() - 100);
const out = new Float64Array(3 * NPOINTS);
const srcViews = Array.from({ length: NPOINTS }, (_, i) => src.subarray(3 * i, 3 * i + 3));
const outViews = Array.from({ length: NPOINTS }, (_, i) => out.subarray(3 * i, 3 * i + 3));

let sink = 0; // results feed this so nothing is optimized away

interface Contender { readonly name: string; readonly opsPerCall: number; readonly run: () => void }
interface Work { readonly title: string; readonly unit: string; readonly contenders: readonly Contender[]; readonly gate?: number }

const ITER = 50_000;
const glOut = mat4.create();
const tOut = new THREE.Matrix4();
const tAxis = new THREE.Vector3();
const tV = new THREE.Vector3();

const works: Work[] = [
  {
    title: '(a) build R(θ, v), non-unit v',
    unit: 'ns/op',
    gate: 1.5,
    contenders: [
      { name: 'src/math rotationAboutAxis', opsPerCall: ITER, run: () => { for (let i = 0; i < ITER; i++) { const k = i & (POOL - 1); sink += rotationAboutAxis(angles[k] as number, axes[k] as [number, number, number])[1]; } } },
      { name: 'gl-matrix mat4.fromRotation', opsPerCall: ITER, run: () => { for (let i = 0; i < ITER; i++) { const k = i & (POOL - 1); mat4.fromRotation(glOut, angles[k] as number, axes[k] as unknown as vec3); sink += glOut[1] as number; } } },
      { name: 'three normalize+makeRotationAxis', opsPerCall: ITER, run: () => { for (let i = 0; i < ITER; i++) { const k = i & (POOL - 1); const a = axes[k] as number[]; tOut.makeRotationAxis(tAxis.set(a[0] as number, a[1] as number, a[2] as number).normalize(), angles[k] as number); sink += tOut.elements[1] as number; } } },
      { name: 'src/math rotationAboutAxisByFrames (R R(θ,z) Rᵀ)', opsPerCall: ITER, run: () => { for (let i = 0; i < ITER; i++) { const k = i & (POOL - 1); sink += rotationAboutAxisByFrames(angles[k] as number, axes[k] as [number, number, number])[1]; } } },
      { name: 'src/math rotationAboutAxisGeometric (5 steps)', opsPerCall: ITER, run: () => { for (let i = 0; i < ITER; i++) { const k = i & (POOL - 1); sink += rotationAboutAxisGeometric(angles[k] as number, axes[k] as [number, number, number])[1]; } } },
    ],
  },
  {
    title: '(b) multiply two Mat4',
    unit: 'ns/op',
    contenders: [
      { name: 'src/math multiply', opsPerCall: ITER, run: () => { for (let i = 0; i < ITER; i++) { const k = i & (POOL - 1); sink += multiply(mats[k] as Mat4, mats[(k + 1) & (POOL - 1)] as Mat4)[1]; } } },
      { name: 'gl-matrix mat4.multiply', opsPerCall: ITER, run: () => { for (let i = 0; i < ITER; i++) { const k = i & (POOL - 1); mat4.multiply(glOut, glMats[k] as mat4, glMats[(k + 1) & (POOL - 1)] as mat4); sink += glOut[1] as number; } } },
      { name: 'three multiplyMatrices', opsPerCall: ITER, run: () => { for (let i = 0; i < ITER; i++) { const k = i & (POOL - 1); tOut.multiplyMatrices(threeMats[k] as THREE.Matrix4, threeMats[(k + 1) & (POOL - 1)] as THREE.Matrix4); sink += tOut.elements[1] as number; } } },
    ],
  },
  {
    title: '(c) transform 100,000 points (Float64Array)',
    unit: 'ns/point',
    gate: 1.5,
    contenders: [
      { name: 'src/math transformPoints', opsPerCall: NPOINTS, run: () => { transformPoints(mats[7] as Mat4, src, out); sink += out[4] as number; } },
      { name: 'gl-matrix vec3.transformMat4 loop', opsPerCall: NPOINTS, run: () => { const m = glMats[7] as mat4; for (let i = 0; i < NPOINTS; i++) vec3.transformMat4(outViews[i] as vec3, srcViews[i] as vec3, m); sink += out[4] as number; } },
      { name: 'three Vector3.applyMatrix4 loop', opsPerCall: NPOINTS, run: () => { const m = threeMats[7] as THREE.Matrix4; for (let i = 0; i < 3 * NPOINTS; i += 3) tV.fromArray(src, i).applyMatrix4(m).toArray(out, i); sink += out[4] as number; } },
      { name: 'src/math transform per point (allocating)', opsPerCall: NPOINTS, run: () => { const M = mats[7] as Mat4; for (let i = 0; i < 3 * NPOINTS; i += 3) { const p = transform(M, [src[i] as number, src[i + 1] as number, src[i + 2] as number, 1]); out[i] = p[0]; out[i + 1] = p[1]; out[i + 2] = p[2]; } sink += out[4] as number; } },
    ],
  },
];

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? (s[m] as number) : ((s[m - 1] as number) + (s[m] as number)) / 2;
}

// CPU time of this process (user + system), not wall time: on a shared machine wall time also counts the time this
// process spent waiting for a core. Each sample is one call of run() (several milliseconds of work).
const CLOCK = process.env.BENCH_CLOCK === 'wall' ? 'wall' : 'cpu';
function time(c: Contender): number {
  if (CLOCK === 'wall') {
    const t0 = process.hrtime.bigint();
    c.run();
    return Number(process.hrtime.bigint() - t0) / c.opsPerCall;
  }
  const t0 = process.cpuUsage();
  c.run();
  const d = process.cpuUsage(t0);
  return ((d.user + d.system) * 1000) / c.opsPerCall;
}

const results: { work: Work; medians: number[] }[] = [];
for (const work of works) {
  for (const c of work.contenders) for (let w = 0; w < 5; w++) c.run(); // warm up (JIT)
  const samples: number[][] = work.contenders.map(() => []);
  for (let r = 0; r < ROUNDS; r++) {
    // interleave, rotating the starting contender each round so no one always runs first
    for (let j = 0; j < work.contenders.length; j++) {
      const idx = (j + r) % work.contenders.length;
      (samples[idx] as number[]).push(time(work.contenders[idx] as Contender));
    }
  }
  results.push({ work, medians: samples.map(median) });
}

const cpu = cpus()[0]?.model ?? 'unknown CPU';
console.log(`src/math vs gl-matrix ${'3.4'} vs three.js r${THREE.REVISION} — Node ${process.version}, ${cpu} (${cpus().length} logical CPUs), ${process.platform}/${process.arch}`);
console.log(`${ROUNDS} interleaved rounds per work (medians shown), timed by ${CLOCK === 'cpu' ? 'process CPU time (BENCH_CLOCK=wall for wall time)' : 'wall time'}; (a), (b): ${ITER} ops per round over ${POOL} inputs; (c): ${NPOINTS} points per round.\n`);
let failed = false;
for (const { work, medians } of results) {
  const gl = medians[work.contenders.findIndex((c) => c.name.startsWith('gl-matrix'))] as number;
  console.log(work.title);
  work.contenders.forEach((c, i) => {
    const m = medians[i] as number;
    const ratio = m / gl;
    const mark = i === 0 && work.gate !== undefined ? (ratio <= work.gate ? `  ✓ ≤ ${work.gate}` : `  ✗ > ${work.gate}`) : '';
    if (i === 0 && work.gate !== undefined && ratio > work.gate) failed = true;
    console.log(`  ${c.name.padEnd(50)} ${m.toFixed(m < 10 ? 2 : 1).padStart(9)} ${work.unit.padEnd(8)}  ×${ratio.toFixed(2)} gl-matrix${mark}`);
  });
  console.log('');
}
console.log(`(sink ${sink.toExponential(2)})`);
if (failed) {
  console.log('a gated ratio is above its target');
  process.exitCode = 1;
}
