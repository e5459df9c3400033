/**
 * tanh rounded to float32, exactly as `Math.fround(tanh(x))` with detmath's
 * fdlibm tanh, in about a third of the time. The controller kernel stores
 * every activation in a Float32Array, so only the float32 rounding of tanh
 * matters there.
 *
 * Fast path: tanh(|x|) = 1 - 2 / (e^(2|x|) + 1), with e^y from a table of
 * 2^(j/256) and a degree-4 Taylor polynomial on |r| <= ln2/512 (the classic
 * table-driven exp, P. T. P. Tang, "Table-driven implementation of the
 * exponential function in IEEE floating-point arithmetic", ACM TOMS 15(2),
 * 1989). Its error is below 1e-15; the result is accepted only when both
 * ends of a margin of 2^-40 (a thousand times that) around it round to the
 * same float32 (rounding is monotonic, so no boundary lies between; about one
 * call in 20 000 falls back), so the float32 rounding of the fast value and of fdlibm's value
 * (itself within 2 ulps of tanh) are the same. Otherwise, and for tiny or
 * huge |x|, fdlibm decides. Every step is + - * / or Math.round / fround,
 * which IEEE 754 fixes exactly: the same bits in every engine.
 */
import { pow, tanh } from './detmath.js';

const STEPS = 256;
/** 2^(j/256), j = 0..255, from fdlibm's pow (correct to an ulp; the margin below covers it). */
const TABLE = Float64Array.from({ length: STEPS }, (_, j) => pow(2, j / STEPS));
/** 2^n, n = 0..63, by doubling (exact). */
const POW2 = new Float64Array(64); // 2^n for k / 256, k <= 40 * 256 / ln2
for (let n = 0, v = 1; n < 64; n++, v *= 2) POW2[n] = v;
const STEP = 0.6931471805599453 / STEPS;
const INV_STEP = STEPS / 0.6931471805599453;
/** ln2/256 split (Cody and Waite) so that k * STEP_HI is exact: STEP_HI keeps 30 significant bits, k < 2^14 here. */
const STEP_HI = Math.floor(STEP * 2 ** 38) / 2 ** 38;
const C3 = 1 / 6;
const C4 = 1 / 24;
const STEP_LO = STEP - STEP_HI;
const MARGIN = 2 ** -40;
/** Below this |x|, and above LARGE, fdlibm's own path is used. */
const SMALL = 2 ** -10;
const LARGE = 20;

export function tanhFloat32(x: number): number {
  const a = x < 0 ? -x : x;
  // One call site for fdlibm (two would make this too large to inline).
  let f = NaN;
  if (a >= SMALL && a <= LARGE) {
    const y = 2 * a;
    const k = Math.round(y * INV_STEP) | 0; // below 2^14 here
    const r = y - k * STEP_HI - k * STEP_LO;
    // Degree 4 on |r| <= ln2/512 (truncation below 4e-17), in Estrin's form: a short dependency chain.
    const r2 = r * r;
    const p = 1 + r + r2 * (0.5 + r * C3 + r2 * C4);
    const e = TABLE[k & (STEPS - 1)]! * p * POW2[k >> 8]!;
    const t = 1 - 2 / (e + 1);
    // Rounding to float32 is monotonic: when both ends of [t - MARGIN,
    // t + MARGIN] round alike, so does everything between, fdlibm's value too.
    const rounded = Math.fround(t);
    if (Math.fround(t - MARGIN) === rounded && Math.fround(t + MARGIN) === rounded) f = x < 0 ? -rounded : rounded;
  }
  return f === f ? f : Math.fround(tanh(x));
}
