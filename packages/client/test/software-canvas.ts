import { deflateSync } from 'node:zlib';
import type { Surface, SurfaceContext } from '../src/export/job';

/**
 * A small software 2D context for the export tests (the tests' DOM has no
 * canvas): enough of CanvasRenderingContext2D for drawScene and the export
 * job. Paths are polygons (arcTo cuts the corner to its control point),
 * filled by scanlines at pixel centres with the nonzero rule, no
 * antialiasing, source-over with globalAlpha; strokes and text draw
 * nothing. Its pixels are RGBA like getImageData's, so the encoders get
 * real rendered frames: the sky, the ground, the bodies where the clip puts
 * them.
 */

type Matrix = [number, number, number, number, number, number];
type Point = [number, number];

interface State {
  matrix: Matrix;
  fillStyle: string;
  globalAlpha: number;
}

const IDENTITY: Matrix = [1, 0, 0, 1, 0, 0];

function parseColour(style: string): [number, number, number, number] {
  const hex = /^#([0-9a-f]{6})$/i.exec(style);
  if (hex) {
    const n = parseInt(hex[1]!, 16);
    return [(n >> 16) & 255, (n >> 8) & 255, n & 255, 255];
  }
  throw new Error(`software canvas: colour ${style} (only #rrggbb)`);
}

export class SoftwareSurface implements Surface {
  readonly data: Uint8ClampedArray;
  readonly ctx: SurfaceContext;
  readonly image: CanvasImageSource;
  /** How many fill() calls drew, by fill colour (tests read what was drawn). */
  readonly fills = new Map<string, number>();

  constructor(
    readonly width: number,
    readonly height: number,
  ) {
    this.data = new Uint8ClampedArray(width * height * 4);
    this.image = this as unknown as CanvasImageSource;
    this.ctx = softwareContext(this) as unknown as SurfaceContext;
  }

  async png(): Promise<Blob> {
    return new Blob([encodePng(this.width, this.height, this.data) as Uint8Array<ArrayBuffer>], { type: 'image/png' });
  }

  pixel(x: number, y: number): [number, number, number, number] {
    const o = (y * this.width + x) * 4;
    return [this.data[o]!, this.data[o + 1]!, this.data[o + 2]!, this.data[o + 3]!];
  }

  blend(x: number, y: number, r: number, g: number, b: number, a: number): void {
    if (x < 0 || y < 0 || x >= this.width || y >= this.height || a <= 0) return;
    const o = (y * this.width + x) * 4;
    const d = this.data;
    const da = d[o + 3]! / 255;
    const oa = a + da * (1 - a);
    if (oa <= 0) return;
    d[o] = (r * a + d[o]! * da * (1 - a)) / oa;
    d[o + 1] = (g * a + d[o + 1]! * da * (1 - a)) / oa;
    d[o + 2] = (b * a + d[o + 2]! * da * (1 - a)) / oa;
    d[o + 3] = oa * 255;
  }
}

function softwareContext(surface: SoftwareSurface) {
  let state: State = { matrix: [...IDENTITY], fillStyle: '#000000', globalAlpha: 1 };
  const stack: State[] = [];
  let paths: Point[][] = [];
  let current: Point[] | null = null;
  const apply = (x: number, y: number): Point => {
    const [a, b, c, d, e, f] = state.matrix;
    return [a * x + c * y + e, b * x + d * y + f];
  };
  const multiply = (m: Matrix) => {
    const [a, b, c, d, e, f] = state.matrix;
    const [A, B, C, D, E, F] = m;
    state.matrix = [a * A + c * B, b * A + d * B, a * C + c * D, b * C + d * D, a * E + c * F + e, b * E + d * F + f];
  };
  const moveTo = (x: number, y: number) => {
    current = [apply(x, y)];
    paths.push(current);
  };
  const lineTo = (x: number, y: number) => {
    if (!current) moveTo(x, y);
    else current.push(apply(x, y));
  };
  const fillPolygons = (polygons: Point[][], colour: [number, number, number, number], alpha: number) => {
    const edges: [number, number, number, number][] = [];
    for (const poly of polygons) {
      for (let i = 0; i < poly.length; i++) {
        const p = poly[i]!;
        const q = poly[(i + 1) % poly.length]!;
        if (p[1] !== q[1]) edges.push([p[0], p[1], q[0], q[1]]);
      }
    }
    for (let y = 0; y < surface.height; y++) {
      const cy = y + 0.5;
      const crossings: [number, number][] = [];
      for (const [x0, y0, x1, y1] of edges) {
        if ((cy >= y0 && cy < y1) || (cy >= y1 && cy < y0)) crossings.push([x0 + ((cy - y0) / (y1 - y0)) * (x1 - x0), y1 > y0 ? 1 : -1]);
      }
      if (crossings.length < 2) continue;
      crossings.sort((a, b) => a[0] - b[0]);
      let winding = 0;
      for (let i = 0; i < crossings.length - 1; i++) {
        winding += crossings[i]![1];
        if (winding === 0) continue;
        const from = Math.max(0, Math.ceil(crossings[i]![0] - 0.5));
        const to = Math.min(surface.width - 1, Math.ceil(crossings[i + 1]![0] - 0.5) - 1);
        for (let x = from; x <= to; x++) surface.blend(x, y, colour[0], colour[1], colour[2], (colour[3] / 255) * alpha);
      }
    }
  };
  const rectPolygon = (x: number, y: number, w: number, h: number): Point[] => [apply(x, y), apply(x + w, y), apply(x + w, y + h), apply(x, y + h)];

  return {
    get fillStyle() {
      return state.fillStyle;
    },
    set fillStyle(v: string) {
      state.fillStyle = v;
    },
    get globalAlpha() {
      return state.globalAlpha;
    },
    set globalAlpha(v: number) {
      state.globalAlpha = v;
    },
    // Read and ignored: strokes and text draw nothing here.
    strokeStyle: '#000000',
    lineWidth: 1,
    lineCap: 'butt',
    font: '10px sans-serif',
    textAlign: 'start',
    textBaseline: 'alphabetic',
    save() {
      stack.push({ ...state, matrix: [...state.matrix] });
    },
    restore() {
      state = stack.pop() ?? state;
    },
    setTransform(a: number, b: number, c: number, d: number, e: number, f: number) {
      state.matrix = [a, b, c, d, e, f];
    },
    translate(x: number, y: number) {
      multiply([1, 0, 0, 1, x, y]);
    },
    rotate(angle: number) {
      const c = Math.cos(angle);
      const s = Math.sin(angle);
      multiply([c, s, -s, c, 0, 0]);
    },
    beginPath() {
      paths = [];
      current = null;
    },
    moveTo,
    lineTo,
    arcTo(x1: number, y1: number) {
      lineTo(x1, y1);
    },
    rect(x: number, y: number, w: number, h: number) {
      paths.push(rectPolygon(x, y, w, h));
      current = null;
    },
    closePath() {
      current = null;
    },
    fill() {
      surface.fills.set(state.fillStyle, (surface.fills.get(state.fillStyle) ?? 0) + 1);
      fillPolygons(paths, parseColour(state.fillStyle), state.globalAlpha);
    },
    stroke() {},
    fillText() {},
    measureText: () => ({ width: 10 }),
    fillRect(x: number, y: number, w: number, h: number) {
      fillPolygons([rectPolygon(x, y, w, h)], parseColour(state.fillStyle), state.globalAlpha);
    },
    clearRect(x: number, y: number, w: number, h: number) {
      // The job clears the whole surface at the identity transform.
      for (let py = Math.max(0, Math.floor(y)); py < Math.min(surface.height, y + h); py++) {
        surface.data.fill(0, (py * surface.width + Math.max(0, Math.floor(x))) * 4, (py * surface.width + Math.min(surface.width, x + w)) * 4);
      }
    },
    getImageData(x: number, y: number, w: number, h: number) {
      const out = new Uint8ClampedArray(w * h * 4);
      for (let row = 0; row < h; row++) out.set(surface.data.subarray(((y + row) * surface.width + x) * 4, ((y + row) * surface.width + x + w) * 4), row * w * 4);
      return { data: out, width: w, height: h, colorSpace: 'srgb' };
    },
    drawImage(image: unknown, dx: number, dy: number) {
      const source = image as SoftwareSurface;
      for (let y = 0; y < source.height; y++) {
        for (let x = 0; x < source.width; x++) {
          const [r, g, b, a] = source.pixel(x, y);
          surface.blend(dx + x, dy + y, r, g, b, a / 255);
        }
      }
    },
  };
}

/** Surfaces for runExport, remembering each it made. */
export function softwareEnvironment() {
  const made: SoftwareSurface[] = [];
  return {
    made,
    surface(width: number, height: number) {
      const surface = new SoftwareSurface(width, height);
      made.push(surface);
      return surface;
    },
  };
}

const CRC_TABLE = (() => {
  const table = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
})();

function crc32(bytes: Uint8Array): number {
  let c = 0xffffffff;
  for (const byte of bytes) c = CRC_TABLE[(c ^ byte) & 0xff]! ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** A PNG (8-bit RGBA, no filtering) of RGBA pixels: what convertToBlob gives in a browser, for the tests. */
export function encodePng(width: number, height: number, rgba: Uint8ClampedArray): Uint8Array {
  const raw = new Uint8Array(height * (width * 4 + 1));
  for (let y = 0; y < height; y++) raw.set(rgba.subarray(y * width * 4, (y + 1) * width * 4), y * (width * 4 + 1) + 1);
  const chunk = (type: string, body: Uint8Array) => {
    const out = new Uint8Array(12 + body.length);
    const view = new DataView(out.buffer);
    view.setUint32(0, body.length);
    out.set(new TextEncoder().encode(type), 4);
    out.set(body, 8);
    view.setUint32(8 + body.length, crc32(out.subarray(4, 8 + body.length)));
    return out;
  };
  const ihdr = new Uint8Array(13);
  const header = new DataView(ihdr.buffer);
  header.setUint32(0, width);
  header.setUint32(4, height);
  ihdr.set([8, 6, 0, 0, 0], 8);
  const parts = [new Uint8Array([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', ihdr), chunk('IDAT', deflateSync(raw)), chunk('IEND', new Uint8Array())];
  const png = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const part of parts) {
    png.set(part, o);
    o += part.length;
  }
  return png;
}

/** A PNG's size from its IHDR chunk (as the e2e test reads the browser's). */
export function pngSize(bytes: Uint8Array): { width: number; height: number } {
  const signature = [137, 80, 78, 71, 13, 10, 26, 10];
  if (!signature.every((b, i) => bytes[i] === b)) throw new Error('not a PNG');
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (String.fromCharCode(...bytes.subarray(12, 16)) !== 'IHDR') throw new Error('PNG without IHDR first');
  return { width: view.getUint32(16), height: view.getUint32(20) };
}
