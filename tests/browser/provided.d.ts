// What the page-test global setup provides to the tests (read with `inject('siteUrl')`).
import 'vitest';

declare module 'vitest' {
  export interface ProvidedContext {
    /** The folder the global setup built and serves (dist/, or $TG_OUT_DIR). */
    distDir: string;
    /** The built site at the root of its origin, e.g. http://127.0.0.1:PORT/ */
    siteUrl: string;
    /** The same site served under a sub-path: http://127.0.0.1:PORT/course/book/ */
    subPathUrl: string;
    /** Another origin (another port) serving tests/browser/fixtures/, for host pages that embed the site. */
    hostUrl: string;
  }
}
