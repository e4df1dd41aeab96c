// The draw thread's WebGL2 renderer: it draws a flattened view (src/scenes/draw/protocol.ts) so that it looks like what
// three.js r18x draws for the same scene, because the page's stills and its tests were made by three. So it copies
// three's maths where the picture depends on it: MeshLambertMaterial's per-fragment physically based Lambert
// (three's BRDF_Lambert: diffuse / π), the sRGB output transfer, NormalBlending's blend functions, the front-face flip
// for mirrored objects and the two passes of a transparent double-sided mesh. Nothing else of three is needed here.
import { type DrawItem, type GeometryData, type MaterialState, type ViewFrame } from './protocol.ts';

/** Attribute locations, the same in both programs, so one VAO per geometry serves either. */
const POSITION = 0;
const NORMAL = 1;

const VERTEX = `#version 300 es
layout(location = ${POSITION}) in vec3 position;
layout(location = ${NORMAL}) in vec3 normal;
uniform mat4 modelView;
uniform mat4 projection;
uniform mat3 normalMatrix;
out vec3 vNormal;
void main() {
  // Like three: model-view is multiplied on the CPU, so the depths (edges drawn on faces, LEQUAL) come out the same.
  gl_Position = projection * (modelView * vec4(position, 1.0));
#ifdef LIT
  vNormal = normalize(normalMatrix * normal);
#else
  vNormal = vec3(0.0);
#endif
}`;

const FRAGMENT = `#version 300 es
precision highp float;
uniform vec3 diffuse;
uniform float opacity;
#ifdef LIT
uniform vec3 emissive;
uniform vec3 ambient;
uniform vec3 lightDirection;
uniform vec3 lightColor;
/** 0 front, 1 back (normal negated, three's FLIP_SIDED), 2 double (normal follows the face seen). */
uniform int side;
#endif
in vec3 vNormal;
out vec4 fragColor;
const float RECIPROCAL_PI = 0.3183098861837907;
vec3 sRGBTransferOETF(vec3 c) {
  return mix(pow(c, vec3(0.41666)) * 1.055 - vec3(0.055), c * 12.92, vec3(lessThanEqual(c, vec3(0.0031308))));
}
void main() {
#ifdef LIT
  vec3 n = normalize(vNormal);
  if (side == 1) n = -n;
  else if (side == 2) n *= gl_FrontFacing ? 1.0 : -1.0;
  float dotNL = clamp(dot(n, lightDirection), 0.0, 1.0);
  vec3 outgoing = (ambient + dotNL * lightColor) * (diffuse * RECIPROCAL_PI) + emissive;
#else
  vec3 outgoing = diffuse;
#endif
  fragColor = vec4(sRGBTransferOETF(clamp(outgoing, 0.0, 1.0)), opacity);
}`;

interface Program {
  program: WebGLProgram;
  lit: boolean;
  modelView: WebGLUniformLocation | null;
  projection: WebGLUniformLocation | null;
  normalMatrix: WebGLUniformLocation | null;
  diffuse: WebGLUniformLocation | null;
  opacity: WebGLUniformLocation | null;
  emissive: WebGLUniformLocation | null;
  ambient: WebGLUniformLocation | null;
  lightDirection: WebGLUniformLocation | null;
  lightColor: WebGLUniformLocation | null;
  side: WebGLUniformLocation | null;
}

interface Geometry {
  /** The CPU arrays, kept: a restored context gets everything uploaded again from them. */
  data: GeometryData;
  vao: WebGLVertexArrayObject | null;
  position: WebGLBuffer | null;
  normal: WebGLBuffer | null;
  index: WebGLBuffer | null;
  /** Sent more than once: its arrays change (an animated shape), so hint DYNAMIC_DRAW from then on. */
  changing: boolean;
}

/** Cull modes as the draw call needs them: none, or which faces to cull. */
const CULL_NONE = 0;

export class GLRenderer {
  private readonly geometries = new Map<number, Geometry>();
  private unlit: Program | null = null;
  private lit: Program | null = null;
  // The GL state last set, so that a frame of many items makes only the calls that change something. Reset with the
  // context (init).
  private current: Program | null = null;
  private blend: boolean | null = null;
  private depthTest: boolean | null = null;
  private depthMask: boolean | null = null;
  private cull: number | null = null;
  private frontCW: boolean | null = null;
  private readonly modelView = new Float32Array(16);
  private readonly normalMatrix = new Float32Array(9);

  constructor(private readonly gl: WebGL2RenderingContext) {
    this.init();
  }

  /** Builds the programs and uploads every kept geometry: at the start and after the context is restored. */
  init(): void {
    const gl = this.gl;
    this.unlit = this.makeProgram(false);
    this.lit = this.makeProgram(true);
    this.current = null;
    this.blend = this.depthTest = this.depthMask = this.frontCW = null;
    this.cull = null;
    gl.clearDepth(1);
    gl.depthFunc(gl.LEQUAL);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    gl.enable(gl.SCISSOR_TEST);
    // A lit geometry sent without normals reads this constant instead of an unset attribute.
    gl.vertexAttrib3f(NORMAL, 0, 0, 1);
    for (const g of this.geometries.values()) {
      g.vao = g.position = g.normal = g.index = null; // the old context's objects are gone with it
      this.upload(g);
    }
  }

  /** Forgets the GL state it last set (another drawer changed it: the labels, src/scenes/draw/sprites.ts). */
  forget(): void {
    this.current = null;
    this.blend = this.depthTest = this.depthMask = this.frontCW = null;
    this.cull = null;
  }

  /** New or changed vertices for `data.id`. */
  setGeometry(data: GeometryData): void {
    const old = this.geometries.get(data.id);
    if (old) {
      old.data = data;
      old.changing = true;
      this.upload(old);
    } else {
      const g: Geometry = { data, vao: null, position: null, normal: null, index: null, changing: false };
      this.geometries.set(data.id, g);
      this.upload(g);
    }
  }

  dropGeometry(id: number): void {
    const g = this.geometries.get(id);
    if (!g) return;
    const gl = this.gl;
    gl.deleteVertexArray(g.vao);
    gl.deleteBuffer(g.position);
    gl.deleteBuffer(g.normal);
    gl.deleteBuffer(g.index);
    this.geometries.delete(id);
  }

  /** Draws `frame` into the bottom-left `width` × `height` device pixels of the drawing buffer (cleared first, to
   *  the frame's opaque background). */
  render(frame: ViewFrame, width: number, height: number): void {
    const gl = this.gl;
    gl.viewport(0, 0, width, height);
    gl.scissor(0, 0, width, height);
    const [r, g, b] = frame.background;
    gl.clearColor(r, g, b, 1);
    this.setDepthMask(true); // a clear writes depth only through the mask
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    const m = frame.matrices;
    for (const p of [this.unlit!, this.lit!]) {
      this.use(p);
      gl.uniformMatrix4fv(p.projection, false, m, 16, 16);
      if (p.lit) {
        gl.uniform3fv(p.ambient, frame.ambient);
        gl.uniform3fv(p.lightDirection, frame.lightDirection);
        gl.uniform3fv(p.lightColor, frame.lightColor);
      }
    }
    for (const item of frame.items) {
      const g = this.geometries.get(item.geometry);
      if (!g || !g.vao || item.matrix + 16 > m.length) continue;
      const mat = item.material;
      // three draws a transparent double-sided mesh twice, its back faces first, so they are blended behind its front.
      if (mat.transparent && mat.side === 2) {
        this.drawItem(item, g, m, 1);
        this.drawItem(item, g, m, 0);
      } else {
        this.drawItem(item, g, m, mat.side);
      }
    }
    gl.bindVertexArray(null);
  }

  private drawItem(item: DrawItem, g: Geometry, m: Float32Array, side: 0 | 1 | 2): void {
    const gl = this.gl, mat = item.material;
    const p = mat.lit ? this.lit! : this.unlit!;
    this.use(p);
    this.setState(mat, side, modelDeterminant(m, item.matrix) < 0);
    multiply(this.modelView, m, 0, m, item.matrix);
    gl.uniformMatrix4fv(p.modelView, false, this.modelView);
    gl.uniform3fv(p.diffuse, mat.color);
    // three's OPAQUE define: an opaque material writes alpha 1 whatever its opacity.
    gl.uniform1f(p.opacity, mat.transparent ? mat.opacity : 1);
    if (p.lit) {
      normalMatrix(this.normalMatrix, m, item.matrix);
      gl.uniformMatrix3fv(p.normalMatrix, false, this.normalMatrix);
      gl.uniform3fv(p.emissive, mat.emissive);
      gl.uniform1i(p.side, side);
    }
    gl.bindVertexArray(g.vao);
    const d = g.data, start = Math.max(0, item.start | 0);
    // Clamp to what was uploaded: an out-of-range draw is a GL error (and a console warning) rather than nothing.
    if (d.index) {
      const count = Math.min(item.count, d.index.length - start);
      if (count > 0) {
        const type = d.index instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT;
        gl.drawElements(item.mode, count, type, start * d.index.BYTES_PER_ELEMENT);
      }
    } else {
      const count = Math.min(item.count, Math.floor(d.position.length / 3) - start);
      if (count > 0) gl.drawArrays(item.mode, start, count);
    }
  }

  /** Depth, blending and culling for one draw, as three's WebGLState.setMaterial would leave them. */
  private setState(mat: MaterialState, side: 0 | 1 | 2, mirrored: boolean): void {
    const gl = this.gl;
    if (this.depthTest !== mat.depthTest) {
      this.depthTest = mat.depthTest;
      if (mat.depthTest) gl.enable(gl.DEPTH_TEST);
      else gl.disable(gl.DEPTH_TEST);
    }
    this.setDepthMask(mat.depthWrite);
    if (this.blend !== mat.transparent) {
      this.blend = mat.transparent;
      if (mat.transparent) gl.enable(gl.BLEND);
      else gl.disable(gl.BLEND);
    }
    const cull = side === 0 ? gl.BACK : side === 1 ? gl.FRONT : CULL_NONE;
    if (this.cull !== cull) {
      if (cull === CULL_NONE) gl.disable(gl.CULL_FACE);
      else {
        if (this.cull === CULL_NONE || this.cull === null) gl.enable(gl.CULL_FACE);
        gl.cullFace(cull);
      }
      this.cull = cull;
    }
    // A mirrored model matrix turns its triangles' winding over: three counts them clockwise then.
    if (this.frontCW !== mirrored) {
      this.frontCW = mirrored;
      gl.frontFace(mirrored ? gl.CW : gl.CCW);
    }
  }

  private setDepthMask(on: boolean): void {
    if (this.depthMask !== on) {
      this.depthMask = on;
      this.gl.depthMask(on);
    }
  }

  private use(p: Program): void {
    if (this.current !== p) {
      this.current = p;
      this.gl.useProgram(p.program);
    }
  }

  private upload(g: Geometry): void {
    const gl = this.gl, d = g.data;
    const usage = g.changing ? gl.DYNAMIC_DRAW : gl.STATIC_DRAW;
    g.vao ??= gl.createVertexArray();
    gl.bindVertexArray(g.vao);
    g.position ??= gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, g.position);
    gl.bufferData(gl.ARRAY_BUFFER, d.position, usage);
    gl.enableVertexAttribArray(POSITION);
    gl.vertexAttribPointer(POSITION, 3, gl.FLOAT, false, 0, 0);
    if (d.normal) {
      g.normal ??= gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, g.normal);
      gl.bufferData(gl.ARRAY_BUFFER, d.normal, usage);
      gl.enableVertexAttribArray(NORMAL);
      gl.vertexAttribPointer(NORMAL, 3, gl.FLOAT, false, 0, 0);
    } else {
      gl.disableVertexAttribArray(NORMAL);
      gl.deleteBuffer(g.normal);
      g.normal = null;
    }
    if (d.index) {
      g.index ??= gl.createBuffer();
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, g.index); // recorded in the VAO
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, d.index, usage);
    } else if (g.index) {
      gl.deleteBuffer(g.index); // unbinds it from the bound VAO too
      g.index = null;
    }
    gl.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
  }

  private makeProgram(lit: boolean): Program {
    const gl = this.gl;
    const defines = lit ? '#define LIT\n' : '';
    const withDefines = (src: string) => src.replace('\n', `\n${defines}`); // after #version, which must come first
    const program = gl.createProgram();
    const vs = compile(gl, gl.VERTEX_SHADER, withDefines(VERTEX));
    const fs = compile(gl, gl.FRAGMENT_SHADER, withDefines(FRAGMENT));
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    gl.linkProgram(program);
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    // Checked only when the context is alive: a lost context fails every link, and restore builds them again.
    if (!gl.getProgramParameter(program, gl.LINK_STATUS) && !gl.isContextLost()) {
      throw new Error(`draw: program did not link: ${gl.getProgramInfoLog(program) ?? ''}`);
    }
    const u = (name: string) => gl.getUniformLocation(program, name);
    return {
      program, lit,
      modelView: u('modelView'), projection: u('projection'), normalMatrix: u('normalMatrix'),
      diffuse: u('diffuse'), opacity: u('opacity'), emissive: u('emissive'),
      ambient: u('ambient'), lightDirection: u('lightDirection'), lightColor: u('lightColor'), side: u('side'),
    };
  }
}

/** A compiled shader; throws with the driver's log when it does not compile (the sprites' shaders use it too). */
export function compile(gl: WebGL2RenderingContext, type: number, src: string): WebGLShader {
  const s = gl.createShader(type);
  if (!s) throw new Error('draw: no shader');
  gl.shaderSource(s, src);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS) && !gl.isContextLost()) {
    throw new Error(`draw: shader did not compile: ${gl.getShaderInfoLog(s) ?? ''}`);
  }
  return s;
}

/** out = a × b (column-major 4×4, from offsets), multiplied in doubles as three does on the CPU. */
function multiply(out: Float32Array, a: Float32Array, ao: number, b: Float32Array, bo: number): void {
  for (let c = 0; c < 4; c++) {
    const b0 = b[bo + c * 4]!, b1 = b[bo + c * 4 + 1]!, b2 = b[bo + c * 4 + 2]!, b3 = b[bo + c * 4 + 3]!;
    for (let r = 0; r < 4; r++) {
      out[c * 4 + r] = a[ao + r]! * b0 + a[ao + 4 + r]! * b1 + a[ao + 8 + r]! * b2 + a[ao + 12 + r]! * b3;
    }
  }
}

/** The determinant of the upper 3×3 of the column-major 4×4 at `o`. */
function modelDeterminant(m: Float32Array, o: number): number {
  const a = m[o]!, b = m[o + 1]!, c = m[o + 2]!;
  const d = m[o + 4]!, e = m[o + 5]!, f = m[o + 6]!;
  const g = m[o + 8]!, h = m[o + 9]!, i = m[o + 10]!;
  return a * (e * i - f * h) - d * (b * i - c * h) + g * (b * f - c * e);
}

/** out = the inverse-transpose of the upper 3×3 of the 4×4 at `o` (three's Matrix3.getNormalMatrix), column-major.
 *  A singular matrix (a shape scaled flat) gets its cofactor matrix: the same directions, where three's would be 0. */
function normalMatrix(out: Float32Array, m: Float32Array, o: number): void {
  const a = m[o]!, b = m[o + 1]!, c = m[o + 2]!; // column 0
  const d = m[o + 4]!, e = m[o + 5]!, f = m[o + 6]!; // column 1
  const g = m[o + 8]!, h = m[o + 9]!, i = m[o + 10]!; // column 2
  // The inverse-transpose is the cofactor matrix over the determinant; Crc is the cofactor of row r, column c.
  const c00 = e * i - h * f, c01 = -(b * i - h * c), c02 = b * f - e * c;
  const c10 = -(d * i - g * f), c11 = a * i - g * c, c12 = -(a * f - d * c);
  const c20 = d * h - g * e, c21 = -(a * h - g * b), c22 = a * e - d * b;
  const det = a * c00 + d * c01 + g * c02;
  const s = det !== 0 ? 1 / det : 1;
  out[0] = c00 * s; out[1] = c10 * s; out[2] = c20 * s;
  out[3] = c01 * s; out[4] = c11 * s; out[5] = c21 * s;
  out[6] = c02 * s; out[7] = c12 * s; out[8] = c22 * s;
}
