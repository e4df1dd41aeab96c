// The draw thread's pace (src/scenes/draw/pace.ts): on a software rasterizer a moving view is drawn with at most
// MOVING_PIXELS pixels and drawn sharp again once it stops; on a graphics card, and at rest, at the page's own ratio.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  drawPixelRatio, isSoftwareRenderer, MOVING_FRAMES, MOVING_PIXELS, MOVING_WINDOW_MS, Pace,
} from '../../src/scenes/draw/pace.ts';

describe('isSoftwareRenderer', () => {
  it('names the software rasterizers browsers fall back to', () => {
    for (const s of [
      'ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)',
      'Google SwiftShader',
      'llvmpipe (LLVM 15.0.6, 256 bits)',
      'softpipe',
      'ANGLE (Microsoft, Microsoft Basic Render Driver Direct3D11 vs_5_0 ps_5_0, D3D11)',
      'Software Rasterizer',
    ]) expect(isSoftwareRenderer(s), s).toBe(true);
  });

  it('does not name graphics cards, nor the masked "WebKit WebGL"', () => {
    for (const s of [
      'ANGLE (Intel, Mesa Intel(R) UHD Graphics 620 (KBL GT2), OpenGL 4.6)',
      'ANGLE (NVIDIA, NVIDIA GeForce GTX 1050 Direct3D11 vs_5_0 ps_5_0, D3D11)',
      'Apple M1', 'Adreno (TM) 640', 'Mali-G78 MC14', 'PowerVR Rogue GE8320', 'WebKit WebGL', '',
    ]) expect(isSoftwareRenderer(s), s).toBe(false);
  });
});

describe('drawPixelRatio', () => {
  const size = fc.double({ min: 1, max: 4000, noNaN: true });
  const ratio = fc.double({ min: 0.5, max: 2, noNaN: true });

  it('is the page’s ratio on a graphics card, and at rest', () => {
    fc.assert(fc.property(size, size, ratio, fc.boolean(), (w, h, pr, moving) => {
      expect(drawPixelRatio(w, h, pr, false, moving)).toBe(pr);
      expect(drawPixelRatio(w, h, pr, true, false)).toBe(pr);
    }));
  });

  it('moving on a software rasterizer: never above the page’s ratio, and at most MOVING_PIXELS pixels, exactly when it lowers', () => {
    fc.assert(fc.property(size, size, ratio, (w, h, pr) => {
      const r = drawPixelRatio(w, h, pr, true, true);
      expect(r).toBeLessThanOrEqual(pr);
      const pixels = w * r * h * r;
      if (w * h * pr * pr <= MOVING_PIXELS) expect(r).toBe(pr);
      else expect(pixels).toBeCloseTo(MOVING_PIXELS, 3);
    }));
  });

  it('by hand: the embed page’s 1278 × 959 view at ratio 1 is drawn 653 × 490; the chapter’s 468 × 351 as it is', () => {
    // 320 000 / (1278 · 959) = 0.261096…, its square root 0.510976…
    const r = drawPixelRatio(1278, 959, 1, true, true);
    expect(Math.round(1278 * r)).toBe(653);
    expect(Math.round(959 * r)).toBe(490);
    expect(drawPixelRatio(468, 351, 1, true, true)).toBe(1);
  });

  it('an empty or unmeasured view keeps the page’s ratio (nothing to lower)', () => {
    for (const [w, h] of [[0, 100], [100, 0], [NaN, 100], [-1, 5]]) expect(drawPixelRatio(w, h, 2, true, true)).toBe(2);
  });
});

describe('Pace', () => {
  it(`a view is moving once ${MOVING_FRAMES} of its frames came within ${MOVING_WINDOW_MS} ms`, () => {
    const p = new Pace();
    expect(p.frame(1, 0)).toBe(false);
    expect(p.frame(1, 16)).toBe(false);
    expect(p.frame(1, 33)).toBe(true);
    expect(p.frame(1, 50)).toBe(true);
    // another view keeps its own count
    expect(p.frame(2, 51)).toBe(false);
  });

  it('frames further apart (a setState now and then, a theme change) are not a stream', () => {
    const p = new Pace();
    for (let t = 0; t < 3000; t += MOVING_WINDOW_MS / 2 + 1) expect(p.frame(7, t)).toBe(false);
  });

  it('forget starts the count again (the view was drawn sharp, or is gone)', () => {
    const p = new Pace();
    p.frame(1, 0);
    p.frame(1, 10);
    expect(p.frame(1, 20)).toBe(true);
    p.forget(1);
    expect(p.frame(1, 30)).toBe(false);
    expect(p.frame(1, 40)).toBe(false);
    expect(p.frame(1, 50)).toBe(true);
  });
});
