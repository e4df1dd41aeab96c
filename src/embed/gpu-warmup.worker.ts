// The worker of gpu-warmup.ts: makes a 1×1 WebGL2 context like the page's (so the GPU process starts the same
// driver), waits for it with one read-back, releases it, answers whether it worked, and ends.
let ok = false;
try {
  const gl = new OffscreenCanvas(1, 1).getContext('webgl2', { antialias: true, alpha: true, powerPreference: 'low-power' });
  if (gl) {
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    ok = true;
  }
} catch {
  // no WebGL here: the page finds out for itself
}
postMessage(ok);
close();
