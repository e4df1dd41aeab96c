import * as M from '../../src/math/index.ts';
import { exactOrthogonalityError as eo, exactDeterminantError as ed, seededRandom, randomAxis, DEGENERATE_AXES, threeRotationAxis, upperLeft, floatOrthogonalityError as fo } from '../math/reference.ts';
import { mat4 } from 'gl-matrix';
const rand = seededRandom(42);
const worst: Record<string, [number, number, number]> = {};
const rec = (k: string, Q: readonly number[]) => { const w = worst[k] ?? [0,0,0]; worst[k] = [Math.max(w[0], eo(Q)), Math.max(w[1], ed(Q)), Math.max(w[2], fo(Q))]; };
for (let i = 0; i < 30000; i++) {
  const v = i < DEGENERATE_AXES.length ? DEGENERATE_AXES[i]![1] : randomAxis(rand, i % 2 === 0);
  const th = (rand() * 4 - 2) * Math.PI;
  rec('rodrigues', upperLeft(M.rotationAboutAxis(th, v as any)));
  rec('frames', upperLeft(M.rotationAboutAxisByFrames(th, v as any)));
  rec('geometric', upperLeft(M.rotationAboutAxisGeometric(th, v as any)));
  if (i < 0) rec('cayley', M.cayley(v as any));
  const n = Math.hypot(...v);
  if (i < 20000 && n > 1e-6 && n < 1e150) {
    rec('three', upperLeft(threeRotationAxis(th, v)));
    const o = new Float64Array(16); mat4.fromRotation(o as any, th, v as any); rec('gl-matrix', [o[0],o[4],o[8],o[1],o[5],o[9],o[2],o[6],o[10]]);
  }
}
console.table(worst);
