// The KaTeX font faces the chapter uses, by KaTeX's file names (KaTeX_<family>-<style>.woff2).
//
// A face is fetched only when laid-out text needs it, so while the chapter is laid out in slices
// (src/app/reveal-boot.js) each face used further down arrived seconds into the load, and each arrival restyled and
// re-laid out everything shown so far: five such tasks of 10–100 ms in a Lighthouse mobile trace, 4× that in its
// simulation. The boot script asks for these faces right after the first paint instead (src/app/fonts-boot.js).
// tests/browser/katex-faces.test.ts holds this list to what the whole chapter, laid out, loads.

/** Every face the laid-out chapter loads. */
export const CHAPTER_FACES = [
  'KaTeX_AMS-Regular',
  'KaTeX_Main-Bold',
  'KaTeX_Main-Regular',
  'KaTeX_Math-Italic',
  'KaTeX_Size1-Regular',
  'KaTeX_Size3-Regular',
  'KaTeX_Size4-Regular',
] as const;

/** The faces the first screen needs (body math is Main-Regular + Math-Italic): preloaded, as the page's head says. */
export const FIRST_SCREEN_FACES = ['KaTeX_Main-Regular', 'KaTeX_Math-Italic'] as const;

/** A face's CSS descriptors: 'KaTeX_Main-BoldItalic' → ['KaTeX_Main', '700', 'italic']. */
export function faceDescriptors(face: string): [family: string, weight: string, style: string] {
  const m = /^(KaTeX_\w+)-(Regular|Bold|Italic|BoldItalic)$/.exec(face);
  if (!m) throw new Error(`not a KaTeX face name: ${JSON.stringify(face)}`);
  return [m[1]!, m[2]!.startsWith('Bold') ? '700' : '400', m[2]!.endsWith('Italic') ? 'italic' : 'normal'];
}
