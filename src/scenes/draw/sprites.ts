// The labels and the drag ring, drawn in WebGL over the scene as textured rectangles. Each label is painted once in
// 2-D (label-paint.ts, at the device pixel ratio) into a texture, kept while it is used, and placed each frame on the
// device-pixel grid. So a frame's picture can be handed to the figure's canvas whole (transferToImageBitmap), with no
// copy through a 2-D canvas: that copy (a read back from the GPU and an upload again, each frame) cost the page's main
// thread 0.5–0.7 ms a move of the flagship's drag on this 2-core machine (the GPU process shares its cores).
import { compile } from './gl.ts';
import { measureLabel, paintLabel, paintRing } from './label-paint.ts';
import type { LabelDraw, RingDraw } from './protocol.ts';

type AnyCanvas = OffscreenCanvas | HTMLCanvasElement;
type Ctx2D = CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;

const VERTEX = `#version 300 es
layout(location = 0) in vec2 corner;
uniform vec4 rect; // left, top, width, height in device px
uniform vec2 size; // the viewport in device px
out vec2 uv;
void main() {
  vec2 p = rect.xy + corner * rect.zw;
  gl_Position = vec4(p.x / size.x * 2.0 - 1.0, 1.0 - p.y / size.y * 2.0, 0.0, 1.0);
  uv = corner;
}`;

const FRAGMENT = `#version 300 es
precision mediump float;
uniform sampler2D image;
in vec2 uv;
out vec4 color;
void main() { color = texture(image, uv); }`;

interface Sprite {
  texture: WebGLTexture | null;
  /** Its bitmap in device px; the label's centre is at its centre. */
  width: number;
  height: number;
  /** The frame it was last drawn in (unused ones are freed). */
  used: number;
}

/** Room round a label's box in its bitmap, CSS px: its lit outline is drawn 2 px outside the box. */
const MARGIN = 3;
/** Textures kept; past it, those not drawn in the last frame are freed. */
const KEEP = 96;

export class SpriteLayer {
  private readonly sprites = new Map<string, Sprite>();
  private program: WebGLProgram | null = null;
  private vao: WebGLVertexArrayObject | null = null;
  private rect: WebGLUniformLocation | null = null;
  private size: WebGLUniformLocation | null = null;
  private readonly paper: AnyCanvas;
  private readonly ctx: Ctx2D;
  private frame = 0;

  constructor(private readonly gl: WebGL2RenderingContext, makeCanvas: () => AnyCanvas) {
    this.paper = makeCanvas();
    // Read back after each painting (getImageData): a canvas kept in memory for that (no GPU readback, no warning).
    this.ctx = (this.paper as HTMLCanvasElement).getContext('2d', { willReadFrequently: true }) as Ctx2D;
    this.init();
  }

  /** Builds the program; at the start and after a restore (the textures are made again as they are drawn). */
  init(): void {
    const gl = this.gl;
    const vs = compile(gl, gl.VERTEX_SHADER, VERTEX), fs = compile(gl, gl.FRAGMENT_SHADER, FRAGMENT);
    const p = gl.createProgram()!;
    gl.attachShader(p, vs);
    gl.attachShader(p, fs);
    gl.linkProgram(p);
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    this.program = p;
    this.rect = gl.getUniformLocation(p, 'rect');
    this.size = gl.getUniformLocation(p, 'size');
    this.vao = gl.createVertexArray();
    gl.bindVertexArray(this.vao);
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([0, 0, 1, 0, 0, 1, 1, 1]), gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
    gl.bindVertexArray(null);
    this.sprites.clear(); // the old context's textures went with it
  }

  /** Draws the labels, then the rings, over what is in the bottom-left `width` × `height` of the buffer. Leaves the
   *  blending, depth and culling state changed (the scene renderer sets its own again: GLRenderer.forget). */
  draw(labels: readonly LabelDraw[], rings: readonly RingDraw[], pr: number, width: number, height: number): void {
    if (!labels.length && !rings.length) return;
    const gl = this.gl;
    this.frame++;
    gl.useProgram(this.program);
    gl.bindVertexArray(this.vao);
    gl.uniform2f(this.size, width, height);
    gl.disable(gl.DEPTH_TEST);
    gl.disable(gl.CULL_FACE);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA); // the textures are premultiplied
    gl.activeTexture(gl.TEXTURE0);
    for (const l of labels) this.place(this.sprite(`L${pr}|${l.key}`, pr, (ctx, cx, cy) => paintLabel(ctx, { ...l, x: cx, y: cy }), () => {
      const s = measureLabel(this.ctx, l.runs, l.font, l);
      return [s.width + 2 * MARGIN, s.height + 2 * MARGIN];
    }), l.x, l.y, pr);
    for (const r of rings) this.place(this.sprite(`R${pr}|${r.radius}|${r.width}|${r.color}`, pr, (ctx, cx, cy) => paintRing(ctx, { ...r, x: cx, y: cy }), () => [2 * r.radius + 2, 2 * r.radius + 2]), r.x, r.y, pr);
    gl.bindVertexArray(null);
    gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    if (this.sprites.size > KEEP) this.sweep();
  }

  private place(s: Sprite, x: number, y: number, pr: number): void {
    if (!s.texture) return;
    const gl = this.gl;
    gl.bindTexture(gl.TEXTURE_2D, s.texture);
    gl.uniform4f(this.rect, Math.round(x * pr - s.width / 2), Math.round(y * pr - s.height / 2), s.width, s.height);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  }

  /** The sprite for `key`, painted now if it is new: `paint` draws it centred at (cx, cy) CSS px in a bitmap of `box()` CSS px. */
  private sprite(key: string, pr: number, paint: (ctx: Ctx2D, cx: number, cy: number) => void, box: () => [number, number]): Sprite {
    let s = this.sprites.get(key);
    if (!s) {
      const [w, h] = box();
      const width = Math.max(1, Math.ceil(w * pr)), height = Math.max(1, Math.ceil(h * pr));
      const paper = this.paper, ctx = this.ctx;
      if (paper.width < width) paper.width = width;
      if (paper.height < height) paper.height = height;
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, paper.width, paper.height);
      ctx.setTransform(pr, 0, 0, pr, 0, 0);
      paint(ctx, width / 2 / pr, height / 2 / pr);
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      const pixels = ctx.getImageData(0, 0, width, height);
      const gl = this.gl;
      const texture = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, true);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, pixels.data);
      gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
      // One texel per device pixel, placed on the pixel grid: nearest keeps the text as crisp as the 2-D canvas drew it.
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
      s = { texture, width, height, used: this.frame };
      this.sprites.set(key, s);
    }
    s.used = this.frame;
    return s;
  }

  /** Frees the textures not drawn in this frame. */
  private sweep(): void {
    for (const [key, s] of this.sprites) {
      if (s.used === this.frame) continue;
      this.gl.deleteTexture(s.texture);
      this.sprites.delete(key);
    }
  }
}
