// The chapter's KaTeX faces (src/content/katex-faces.ts, asked for by src/app/fonts-boot.js): the list is what the
// laid-out chapter loads, no more and no less, and the faces beyond the first screen's two are asked for right after
// the first paint, while the slices have shown only the first blocks (not when the slices reach the first text that
// needs each, seconds in, when each arrival restyled and re-laid out everything shown so far).
import { beforeAll, describe, expect, inject, it } from 'vitest';
import { CHAPTER_FACES, faceDescriptors, FIRST_SCREEN_FACES } from '../../src/content/katex-faces.ts';
import { chapterLaidOut } from './harness.ts';
import { useBrowser } from './use-browser.ts';

const browser = useBrowser();
let url: string;

beforeAll(() => {
  url = inject('siteUrl');
});

const key = (family: string, weight: string, style: string) => `${family.replace(/^["']|["']$/g, '')} ${weight} ${style}`;
const expected = CHAPTER_FACES.map((f) => key(...faceDescriptors(f))).sort();
const later = CHAPTER_FACES.filter((f) => !(FIRST_SCREEN_FACES as readonly string[]).includes(f));

interface Asked { face: string; blocksIn: number; blocks: number; afterFcp: boolean }

/** Before any page script: who asks for which face, and how far the slices are at that moment. */
const RECORD_LOADS = () => {
  const asked: Asked[] = [];
  (window as unknown as { __asked: Asked[] }).__asked = asked;
  const load = FontFace.prototype.load;
  FontFace.prototype.load = function (this: FontFace) {
    asked.push({
      face: `${this.family.replace(/^["']|["']$/g, '')} ${this.weight} ${this.style}`,
      blocksIn: document.querySelectorAll('.chapter > section > .tg-in').length,
      blocks: document.querySelectorAll('.chapter > section > :not(script)').length,
      afterFcp: performance.getEntriesByName('first-contentful-paint').length > 0,
    });
    return load.call(this);
  };
};

/** Before any page script: FontFace.load asks for nothing (so fonts-boot.js's requests stay out), and only what
 *  laid-out text needs is loaded. */
const NO_SCRIPTED_LOADS = () => {
  FontFace.prototype.load = function (this: FontFace) {
    return this.loaded;
  };
};

const loadedFaces = (page: import('playwright-core').Page) =>
  page.evaluate(async () => {
    await document.fonts.ready;
    return [...document.fonts].filter((f) => f.status === 'loaded').map((f) => `${f.family.replace(/^["']|["']$/g, '')} ${f.weight} ${f.style}`);
  });

describe('the chapter’s KaTeX faces', () => {
  for (const width of [320, 1440]) {
    it(`at ${width} px the whole chapter, laid out, needs exactly the listed faces`, async () => {
      const context = await browser().newContext({ viewport: { width, height: width < 600 ? 720 : 900 } });
      try {
        await context.addInitScript(NO_SCRIPTED_LOADS);
        const page = await context.newPage();
        await page.goto(`${url}#sec-6.1`); // a fragment: the whole chapter is laid out at once
        await chapterLaidOut(page);
        await page.waitForTimeout(500);
        expect((await loadedFaces(page)).sort(), 'the faces the chapter needs: bring CHAPTER_FACES in src/content/katex-faces.ts up to date').toEqual(expected);
      } finally {
        await context.close();
      }
    });
  }

  it('the faces past the first screen are asked for after the first paint, while the slices have shown few blocks', async () => {
    const context = await browser().newContext({ viewport: { width: 412, height: 823 } });
    try {
      await context.addInitScript(RECORD_LOADS);
      const page = await context.newPage();
      await page.goto(url);
      await chapterLaidOut(page);
      await page.waitForTimeout(500);
      const asked = await page.evaluate(() => (window as unknown as { __asked: Asked[] }).__asked);
      for (const face of later) {
        const k = key(...faceDescriptors(face));
        const first = asked.find((a) => a.face === k);
        expect(first, `${face} was never asked for by the page (asked: ${asked.map((a) => a.face).join(', ')})`).toBeDefined();
        expect(first!.afterFcp, `${face} asked for before the first paint`).toBe(true);
        expect(first!.blocksIn, `${face} asked for when ${first!.blocksIn} of ${first!.blocks} blocks were in`).toBeLessThan(first!.blocks / 4);
      }
      // Nothing beyond the list is fetched, and everything on it has arrived.
      const fetched = await page.evaluate(() =>
        performance
          .getEntriesByType('resource')
          .map((e) => /\/(KaTeX_[\w-]+?)-[\w-]{8}\.woff2$/.exec(e.name)?.[1])
          .filter((f): f is string => !!f),
      );
      expect([...new Set(fetched)].sort()).toEqual([...CHAPTER_FACES].sort());
      expect((await loadedFaces(page)).sort()).toEqual(expected);
    } finally {
      await context.close();
    }
  });
});
