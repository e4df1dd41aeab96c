// Where a test or bench build may go. Vite empties its outDir before building (emptyOutDir: true), so an outDir that
// resolves to the project itself, one of its ancestors or a folder holding sources would be wiped: refuse those.
import { existsSync } from 'node:fs';
import { relative, resolve, sep } from 'node:path';

const ROOT = resolve(import.meta.dirname, '../..');
const KEEP = ['src', 'tests', 'chapters', 'public', '.git', 'node_modules'];

/**
 * The build folder named by `value` (an environment variable, maybe unset or blank), resolved against the project
 * root; `fallback` when blank. Throws when the folder is the project, contains it, or lies inside a source folder.
 */
export function buildOutDir(value: string | undefined, fallback = 'dist'): string {
  const dir = resolve(ROOT, value?.trim() || fallback);
  const containsRoot = dir === ROOT || ROOT.startsWith(dir.endsWith(sep) ? dir : dir + sep);
  const inside = relative(ROOT, dir).split(sep)[0] ?? '';
  if (containsRoot || KEEP.includes(inside) || existsSync(resolve(dir, 'package.json'))) {
    throw new Error(`refusing to build into ${dir}: vite empties its output folder, and that one holds the project's own files`);
  }
  return dir;
}
