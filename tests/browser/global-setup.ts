// Vitest global setup for the page tests: build the site once, serve it (root and a sub-path) and a second-origin host.
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import type { TestProject } from 'vitest/node';
import { chromiumPath } from './chromium.ts';
import { buildOutDir } from './out-dir.ts';
import { startStaticServer, type RunningServer } from './server.ts';

const root = resolve(import.meta.dirname, '../..');

export default async function setup(project: TestProject) {
  chromiumPath(); // fail early, with the install hint, when Chromium is missing
  // TG_OUT_DIR lets several people (or helpers) build and test at once without sharing dist/.
  const dist = buildOutDir(process.env.TG_OUT_DIR); // never the project itself: vite empties the folder first
  if (process.env.TG_SKIP_BUILD !== '1' || !existsSync(resolve(dist, 'index.html'))) {
    const started = Date.now();
    const run = spawnSync(process.execPath, [resolve(root, 'node_modules/vite/bin/vite.js'), 'build', '--logLevel', 'warn', '--outDir', dist], {
      cwd: root,
      stdio: 'inherit',
      // Vitest sets NODE_ENV=test; passed on, Vite would build with import.meta.env.DEV === true (not what ships).
      env: { ...process.env, NODE_ENV: 'production' },
    });
    if (run.status !== 0) throw new Error(`vite build failed (exit ${run.status}); the page tests need the built site`);
    console.log(`[page tests] built dist/ in ${((Date.now() - started) / 1000).toFixed(1)} s`);
  }
  const servers: RunningServer[] = [];
  const site = await startStaticServer({ dir: dist, mounts: ['/', '/course/book/'] });
  servers.push(site);
  const host = await startStaticServer({ dir: resolve(import.meta.dirname, 'fixtures'), csp: false });
  servers.push(host);
  project.provide('distDir', dist);
  project.provide('siteUrl', site.url);
  project.provide('subPathUrl', `${site.url}course/book/`);
  project.provide('hostUrl', host.url);
  return async () => {
    await Promise.all(servers.map((s) => s.close()));
  };
}
