// A view's frame as one Float32Array, sent to the draw thread by transfer (no copy) instead of as objects: the
// structured clone of a frame's ~30 items, each with its material and arrays, cost the page 0.4 ms a frame
// (measured in a drag of the flagship), more than everything else the page does for a frame put together. The draw
// thread unpacks it into a ViewFrame. The labels go as numbers beside it (label-styles.ts); the rings stay objects.
//
// Layout: [0, 16) view matrix, [16, 32) projection, [32, 41) ambient, light direction, light colour, then per item
// ITEM floats: geometry, mode, start, count, lit, colour (3), emissive (3), opacity, transparent, depthTest,
// depthWrite, side, and its model matrix (16).
import type { DrawItem, DrawMode, Side, ViewFrame } from './protocol.ts';

const HEAD = 41;
const ITEM = 32;

/** The floats a frame of `n` items takes. */
export const packedLength = (n: number) => HEAD + ITEM * n;

/** Writes the frame's camera, lights and items into one array (ViewFrame.matrices holds the camera and the items'
 *  model matrices, as DrawItem.matrix offsets into it). */
export function packFrame(f: Pick<ViewFrame, 'matrices' | 'ambient' | 'lightDirection' | 'lightColor' | 'items'>): Float32Array {
  const out = new Float32Array(packedLength(f.items.length));
  out.set(f.matrices.subarray(0, 32), 0);
  out.set(f.ambient, 32);
  out.set(f.lightDirection, 35);
  out.set(f.lightColor, 38);
  let o = HEAD;
  for (const it of f.items) {
    const m = it.material;
    out[o] = it.geometry;
    out[o + 1] = it.mode;
    out[o + 2] = it.start;
    out[o + 3] = it.count;
    out[o + 4] = m.lit;
    out.set(m.color, o + 5);
    out.set(m.emissive, o + 8);
    out[o + 11] = m.opacity;
    out[o + 12] = m.transparent ? 1 : 0;
    out[o + 13] = m.depthTest ? 1 : 0;
    out[o + 14] = m.depthWrite ? 1 : 0;
    out[o + 15] = m.side;
    out.set(f.matrices.subarray(it.matrix, it.matrix + 16), o + 16);
    o += ITEM;
  }
  return out;
}

/** The frame back as a ViewFrame (on the draw thread); null when the array is not a whole frame. */
export function unpackFrame(data: Float32Array, rest: Omit<ViewFrame, 'matrices' | 'ambient' | 'lightDirection' | 'lightColor' | 'items'>): ViewFrame | null {
  if (!(data instanceof Float32Array) || data.length < HEAD || (data.length - HEAD) % ITEM !== 0) return null;
  const n = (data.length - HEAD) / ITEM;
  const matrices = new Float32Array(32 + 16 * n);
  matrices.set(data.subarray(0, 32), 0);
  const items: DrawItem[] = [];
  for (let i = 0, o = HEAD; i < n; i++, o += ITEM) {
    matrices.set(data.subarray(o + 16, o + 32), 32 + 16 * i);
    items.push({
      geometry: data[o]!,
      mode: data[o + 1]! as DrawMode,
      start: data[o + 2]!,
      count: data[o + 3]!,
      matrix: 32 + 16 * i,
      material: {
        lit: data[o + 4] ? 1 : 0,
        color: [data[o + 5]!, data[o + 6]!, data[o + 7]!],
        emissive: [data[o + 8]!, data[o + 9]!, data[o + 10]!],
        opacity: data[o + 11]!,
        transparent: data[o + 12] === 1,
        depthTest: data[o + 13] === 1,
        depthWrite: data[o + 14] === 1,
        side: data[o + 15]! as Side,
      },
    });
  }
  return {
    ...rest,
    matrices,
    ambient: [data[32]!, data[33]!, data[34]!],
    lightDirection: [data[35]!, data[36]!, data[37]!],
    lightColor: [data[38]!, data[39]!, data[40]!],
    items,
  };
}
