// Nothing a figure shows is cut off by its camera's near or far plane: in every figure, in states at the ends of and
// inside every field's range (and the cross product at its longest), the centre of every object drawn on screen lies
// between the two planes. The zooming figures scale their camera rig (src/scenes/dot-signs/vector-stage.ts), and three.js
// leaves that scale out of the view matrix, so with fixed planes the cross-product figure lost its vectors, the
// x-axis and the origin once a × b was about 100 long (reachable by dragging a and b to their ends).
import { beforeAll, describe, expect, inject, it } from 'vitest';
import { FIGURE_NAMES } from '../../src/embed/figure-names.ts';
import { SCHEMAS } from '../../src/scenes/schemas.ts';
import { extremeState, seededRand } from './extreme-states.ts';
import { openFigure, setFigureState } from './harness.ts';
import { useBrowser } from './use-browser.ts';

const browser = useBrowser();
let url: string;

beforeAll(() => {
  url = inject('siteUrl');
});

/** States picked by hand: the longest a × b the cross figure shows (|a × b| = 101.8). */
const BY_HAND: Partial<Record<string, Record<string, unknown>[]>> = {
  cross: [{ a: [-6, 6, -6], b: [6, -6, -6] }, { a: [6, 6, -6], b: [-6, 6, 6] }],
};

/** Per object drawn in the page's one figure: its centre's depth in front of the camera, and the camera's planes. */
const DEPTHS = () => {
  type M = { elements: number[] };
  type Obj = { visible: boolean; parent: Obj | null; children: Obj[]; name: string; type: string; matrixWorld: M; isMesh?: boolean; isLine?: boolean; isPoints?: boolean;
    geometry?: { attributes: { position?: { array: ArrayLike<number>; itemSize: number; count: number } }; drawRange: { start: number; count: number } } };
  const r = (globalThis as unknown as { __tgRenderer?: { views: Map<{ scene: Obj; camera: Obj & { near: number; far: number; matrixWorldInverse: M; projectionMatrix: M } }, unknown> } }).__tgRenderer;
  if (!r) return null;
  const out: Array<{ what: string; depth: number; near: number; far: number }> = [];
  for (const view of r.views.keys()) {
    const cam = view.camera;
    const shown = (o: Obj | null): boolean => !o || (o.visible && shown(o.parent));
    const walk = (o: Obj) => {
      const pos = o.geometry?.attributes.position;
      if ((o.isMesh || o.isLine || o.isPoints) && pos && shown(o)) {
        const from = Math.max(0, o.geometry!.drawRange.start), to = Math.min(pos.count, from + o.geometry!.drawRange.count);
        if (to > from) {
          const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
          for (let i = from; i < to; i++) for (let j = 0; j < 3; j++) {
            const v = pos.array[i * pos.itemSize + j]!;
            lo[j] = Math.min(lo[j]!, v);
            hi[j] = Math.max(hi[j]!, v);
          }
          const c = [0, 1, 2].map((j) => (lo[j]! + hi[j]!) / 2);
          const w = o.matrixWorld.elements, v = cam.matrixWorldInverse.elements;
          const world = [0, 1, 2].map((i) => w[i]! * c[0]! + w[4 + i]! * c[1]! + w[8 + i]! * c[2]! + w[12 + i]!);
          const view3 = [0, 1, 2].map((i) => v[i]! * world[0]! + v[4 + i]! * world[1]! + v[8 + i]! * world[2]! + v[12 + i]!);
          // On screen (inside the frustum's sides, in front of the camera): only there can a plane cut it off.
          const p = cam.projectionMatrix.elements;
          const clip = [0, 1, 3].map((i) => p[i]! * view3[0]! + p[4 + i]! * view3[1]! + p[8 + i]! * view3[2]! + p[12 + i]!);
          const onScreen = clip[2]! > 0 && Math.abs(clip[0]! / clip[2]!) <= 1 && Math.abs(clip[1]! / clip[2]!) <= 1;
          if (onScreen) out.push({ what: `${o.type}${o.name ? ` ${o.name}` : ''} at (${world.map((x) => x.toFixed(1)).join(', ')})`, depth: -view3[2]!, near: cam.near, far: cam.far });
        }
      }
      for (const ch of o.children) walk(ch);
    };
    walk(view.scene);
  }
  return out;
};

describe('the cameras’ near and far planes', () => {
  it('cut off nothing a figure draws, in states at the ends of every range', async () => {
    const rand = seededRand(11);
    const context = await browser().newContext({ viewport: { width: 760, height: 1000 } });
    try {
      const page = await context.newPage();
      const cut: string[] = [];
      let checked = 0;
      for (const name of FIGURE_NAMES) {
        await openFigure(page, url, name);
        const states = [...Array.from({ length: 7 }, (_, k) => extremeState(SCHEMAS[name].fields, k, rand)), ...(BY_HAND[name] ?? [])];
        for (const state of states) {
          expect(await setFigureState(page, state), `${name}: setState(${JSON.stringify(state)})`).toBe(true);
          await page.waitForTimeout(150); // drawn on the next frame; a view that eases to a new zoom is placed at once here (first fit) or within this
          await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
          const depths = await page.evaluate(DEPTHS);
          expect(depths, `${name}: no renderer on the page`).not.toBeNull();
          checked += depths!.length;
          for (const d of depths!) if (!(d.depth > d.near && d.depth < d.far)) cut.push(`${name} ${JSON.stringify(state)}: ${d.what} is ${d.depth.toFixed(1)} in front of the camera, its planes at ${d.near.toFixed(2)} and ${d.far.toFixed(1)}`);
        }
      }
      expect(checked).toBeGreaterThan(1000);
      expect(cut.slice(0, 8)).toEqual([]);
    } finally {
      await context.close();
    }
  }, 400_000);
});
