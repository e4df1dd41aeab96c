// One Chromium for a page-test file or describe block: launched before its tests, closed after them (Vitest hooks).
import type { Browser, LaunchOptions } from 'playwright-core';
import { afterAll, beforeAll } from 'vitest';
import { launchChromium } from './chromium.ts';

/**
 * Registers a beforeAll that launches Chromium and an afterAll that closes it, in the calling scope (the file or the
 * describe block), and returns a getter for that browser. Register hooks that need the browser after this call:
 * Vitest runs beforeAll hooks in the order they were registered and afterAll hooks in the reverse order (its default
 * `sequence.hooks: 'stack'`), so such a beforeAll finds the browser launched and such an afterAll runs before it closes.
 */
export function useBrowser(options?: LaunchOptions): () => Browser {
  let browser: Browser | undefined;
  beforeAll(async () => {
    browser = await launchChromium(options);
  });
  afterAll(async () => {
    try {
      await browser?.close();
    } finally {
      browser = undefined;
    }
  });
  return () => {
    if (!browser) {
      throw new Error(
        'useBrowser(): there is no browser here. Call the getter inside a test or hook of the scope that called ' +
          'useBrowser(), in a hook registered after that call (not while the tests are being collected, nor after its afterAll).',
      );
    }
    return browser;
  };
}
