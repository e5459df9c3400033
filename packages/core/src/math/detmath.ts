/**
 * Deterministic elementary functions.
 *
 * JavaScript engines are free to implement the transcendental `Math` functions
 * however they like, and V8 in Node and V8 in Chromium do round some of them
 * differently in the last bit.  Our chaotic physics simulation amplifies such
 * differences, so this module re-implements them using ONLY IEEE-754 basic
 * operations (+ - * /, sqrt — all correctly rounded on every platform) plus
 * exact operations (abs, floor, comparisons, integer ops and bit manipulation
 * of doubles through a typed-array view).  Given the same inputs, every
 * function here returns bit-identical results on every conforming engine.
 *
 * The algorithms are a faithful port of fdlibm 5.3 (the code base V8 uses, or
 * used, for these functions), including Payne–Hanek argument reduction
 * (__kernel_rem_pio2) so sin/cos/tan stay < 1 ulp for ALL finite arguments,
 * however large.  Special values (NaN, ±Infinity, ±0, overflow/underflow)
 * follow the ECMAScript `Math` semantics.  pow and hypot use exactly V8's
 * operation sequence (V8's own pow is fdlibm's with one modification; V8's
 * hypot is its own algorithm).  In the test sweeps, every function matched
 * Node 20's Math bit for bit (Node 20's V8 uses fdlibm for all of them; newer
 * V8 builds call other libms for some functions and may differ by 1 ulp).
 *
 * Everything is allocation-free: all scratch storage is module-level.
 *
 * ====================================================
 * Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
 *
 * Developed at SunSoft, a Sun Microsystems, Inc. business.
 * Permission to use, copy, modify, and distribute this
 * software is freely granted, provided that this notice
 * is preserved.
 * ====================================================
 */

/* ------------------------------------------------------------------------ */
/* Bit access to doubles (shared scratch, endianness detected at load time)  */
/* ------------------------------------------------------------------------ */

const F64 = new Float64Array(1);
const U32 = new Uint32Array(F64.buffer);
F64[0] = 1;
/** Index of the most significant 32-bit word of a double in U32. */
const HI = U32[1] === 0x3ff00000 ? 1 : 0;
/** Index of the least significant 32-bit word of a double in U32. */
const LO = 1 - HI;

/** High word of x as a SIGNED int32 (like fdlibm's int32_t hx). */
function hiWord(x: number): number {
  F64[0] = x;
  return U32[HI]! | 0;
}

/** Build a double from its high and low 32-bit words. */
function fromWords(hi: number, lo: number): number {
  U32[HI] = hi;
  U32[LO] = lo;
  return F64[0]!;
}

/** x with its low word replaced. */
function withLo(x: number, lo: number): number {
  F64[0] = x;
  U32[LO] = lo;
  return F64[0]!;
}

/** x with its high word replaced. */
function withHi(x: number, hi: number): number {
  F64[0] = x;
  U32[HI] = hi;
  return F64[0]!;
}

/* Exact powers of two, built from their bit patterns. */
const TWO1023 = fromWords(0x7fe00000, 0); // 2^1023
const TWOM969 = fromWords((1023 - 969) << 20, 0); // 2^-969 = 2^-1022 * 2^53
const TWOM1000 = fromWords(0x01700000, 0); // 2^-1000
const TWO24 = 16777216; // 2^24
const TWON24 = 5.9604644775390625e-8; // 2^-24
const TWO53 = 9007199254740992; // 2^53
const TWO54 = 18014398509481984; // 2^54
const HUGE = 1.0e300;
const TINY = 1.0e-300;

/** x * 2^n, computed exactly (single rounding only if the result is subnormal). */
function scalbn(x: number, n: number): number {
  let y = x;
  if (n > 1023) {
    y *= TWO1023;
    n -= 1023;
    if (n > 1023) {
      y *= TWO1023;
      n -= 1023;
      if (n > 1023) n = 1023;
    }
  } else if (n < -1022) {
    // Scale by 2^-969 (not 2^-1022) so the final multiply is the only one
    // that can round into the subnormal range: no double rounding.
    y *= TWOM969;
    n += 969;
    if (n < -1022) {
      y *= TWOM969;
      n += 969;
      if (n < -1022) n = -1022;
    }
  }
  return y * fromWords((0x3ff + n) << 20, 0);
}

/*
 * Thresholds on |x| equivalent to fdlibm's tests on the high word ix of |x|, so the
 * hot paths need no bit access: for finite a = |x|,
 *   ix <  H  <=>  a <  fromWords(H, 0)        ix <= H  <=>  a <  fromWords(H + 1, 0)
 */
const TWO21 = 2097152; // 2^21
const TWO22 = 4194304; // 2^22
const TWOM23 = 1.1920928955078125e-7; // 2^-23
const TWOM24 = 5.9604644775390625e-8; // 2^-24
const TWOM27 = fromWords(0x3e400000, 0); // 2^-27
const TWOM28 = fromWords(0x3e300000, 0); // 2^-28
const TH_PIO4 = fromWords(0x3fe921fc, 0); // ix <= 0x3fe921fb (|x| ~<= pi/4)
const TH_3PIO4 = fromWords(0x4002d97c, 0); // ix < 0x4002d97c (|x| < 3pi/4)
const TH_PIO2_LO = fromWords(0x3ff921fb, 0); // ix == 0x3ff921fb (|x| ~= pi/2) ...
const TH_PIO2_HI = fromWords(0x3ff921fc, 0); // ... <=> TH_PIO2_LO <= |x| < TH_PIO2_HI
const TH_MEDIUM = fromWords(0x413921fc, 0); // ix <= 0x413921fb (|x| ~<= 2^19 * pi/2)
const TH_COS_03 = fromWords(0x3fd33333, 0); // ix < 0x3fd33333 (|x| < 0.3)
const TH_COS_078 = fromWords(0x3fe90001, 0); // ix > 0x3fe90000 (|x| > 0.78125)
const TH_TAN_067 = fromWords(0x3fe59428, 0); // ix >= 0x3fe59428 (|x| >= 0.6744)
const TWO66 = fromWords(0x44100000, 0); // 2^66

/* ------------------------------------------------------------------------ */
/* Exported constants (same values as the corresponding Math constants)      */
/* ------------------------------------------------------------------------ */

/** Double nearest to pi (=== Math.PI). */
export const PI = 3.141592653589793;
/** Double nearest to 2*pi (exactly 2 * PI). */
export const TAU = 6.283185307179586;
/** Double nearest to pi/2 (exactly PI / 2). */
export const HALF_PI = 1.5707963267948966;
/** Double nearest to e (=== Math.E). */
export const E = 2.718281828459045;
/** Double nearest to ln 2 (=== Math.LN2). */
export const LN2 = 0.6931471805599453;

/* ------------------------------------------------------------------------ */
/* Argument reduction: x - n*pi/2                                            */
/* ------------------------------------------------------------------------ */

/**
 * Scratch registers shared by the trigonometric internals:
 *   REM[0], REM[1]  argument of / result of the reduction: y0 + y1 (= x - n*pi/2)
 *   REM[2]          result of a kernel
 * Internal helpers take their doubles from, and leave their results in, this typed
 * array instead of using parameters / return values: across a call that the JIT
 * does not inline, a double argument or return value is boxed in a fresh heap
 * number, and a double stored in a module-level `let` is boxed on every write.
 * This keeps the internals of sin/cos/tan/atan/atan2 allocation-free whatever the
 * JIT inlines.  (Like any JS function, an exported function's own double argument
 * and result may still be boxed at a call site where V8 does not inline it.)
 */
const REM = new Float64Array(3);

/** 2/pi in 24-bit chunks: 396 hex digits (476 decimal) of 2/pi. */
const IPIO2 = Int32Array.of(
  0xa2f983, 0x6e4e44, 0x1529fc, 0x2757d1, 0xf534dd, 0xc0db62, 0x95993c,
  0x439041, 0xfe5163, 0xabdebb, 0xc561b7, 0x246e3a, 0x424dd2, 0xe00649,
  0x2eea09, 0xd1921c, 0xfe1deb, 0x1cb129, 0xa73ee8, 0x8235f5, 0x2ebb44,
  0x84e99c, 0x7026b4, 0x5f7e41, 0x3991d6, 0x398353, 0x39f49c, 0x845f8b,
  0xbdf928, 0x3b1ff8, 0x97ffde, 0x05980f, 0xef2f11, 0x8b5a0a, 0x6d1f6d,
  0x367ecf, 0x27cb09, 0xb74f46, 0x3f669e, 0x5fea2d, 0x7527ba, 0xc7ebe5,
  0xf17b3d, 0x0739f7, 0x8a5292, 0xea6bfb, 0x5fb11f, 0x8d5d08, 0x560330,
  0x46fc7b, 0x6babf0, 0xcfbc20, 0x9af436, 0x1da9e3, 0x91615e, 0xe61b08,
  0x659985, 0x5f14a0, 0x68408d, 0xffd880, 0x4d7327, 0x310606, 0x1556ca,
  0x73a8c9, 0x60e27b, 0xc08c6b,
);

/** pi/2 cut into 24-bit chunks. */
const PIO2_CHUNKS = Float64Array.of(
  1.57079625129699707031e+0, // 0x3FF921FB 0x40000000
  7.54978941586159635335e-8, // 0x3E74442D 0x00000000
  5.39030252995776476554e-15, // 0x3CF84698 0x80000000
  3.28200341580791294123e-22, // 0x3B78CC51 0x60000000
  1.27065575308067607349e-29, // 0x39F01B83 0x80000000
  1.22933308981111328932e-36, // 0x387A2520 0x40000000
  2.73370053816464559624e-44, // 0x36E38222 0x80000000
  2.16741683877804819444e-51, // 0x3569F31D 0x00000000
);

/* Scratch for kernelRemPio2 (sizes as in fdlibm). */
const KR_F = new Float64Array(20);
const KR_Q = new Float64Array(20);
const KR_FQ = new Float64Array(20);
const KR_IQ = new Int32Array(20);
const KR_TX = new Float64Array(3);

/**
 * Payne–Hanek reduction (fdlibm __kernel_rem_pio2, prec = 2 i.e. 64 bits).
 * x[0..nx-1] are 24-bit chunks of the (positive) input, scaled by 2^e0.
 * Returns n mod 8 and sets REM[0] + REM[1] = x - n*pi/2.
 */
function kernelRemPio2(x: Float64Array, e0: number, nx: number): number {
  const f = KR_F;
  const q = KR_Q;
  const fq = KR_FQ;
  const iq = KR_IQ;
  const jk = 4; // init_jk[prec = 2]
  const jp = jk;
  let i = 0;
  let j = 0;
  let k = 0;
  let fw = 0;
  let z = 0;
  let n = 0;
  let ih = 0;
  let carry = 0;

  // determine jx, jv, q0; note that 3 > q0
  const jx = nx - 1;
  let jv = ((e0 - 3) / 24) | 0;
  if (jv < 0) jv = 0;
  let q0 = e0 - 24 * (jv + 1);

  // set up f[0] to f[jx+jk] where f[jx+jk] = ipio2[jv+jk]
  j = jv - jx;
  const m = jx + jk;
  for (i = 0; i <= m; i++, j++) f[i] = j < 0 ? 0 : IPIO2[j]!;

  // compute q[0], q[1], ... q[jk]
  for (i = 0; i <= jk; i++) {
    fw = 0;
    for (j = 0; j <= jx; j++) fw += x[j]! * f[jx + i - j]!;
    q[i] = fw;
  }

  let jz = jk;
  for (;;) {
    // distill q[] into iq[] reversingly
    z = q[jz]!;
    for (i = 0, j = jz; j > 0; i++, j--) {
      fw = (TWON24 * z) | 0;
      iq[i] = (z - TWO24 * fw) | 0;
      z = q[j - 1]! + fw;
    }

    // compute n
    z = scalbn(z, q0); // actual value of z
    z -= 8.0 * Math.floor(z * 0.125); // trim off integer >= 8
    n = z | 0;
    z -= n;
    ih = 0;
    if (q0 > 0) {
      // need iq[jz-1] to determine n
      i = iq[jz - 1]! >> (24 - q0);
      n += i;
      iq[jz - 1] = iq[jz - 1]! - (i << (24 - q0));
      ih = iq[jz - 1]! >> (23 - q0);
    } else if (q0 === 0) {
      ih = iq[jz - 1]! >> 23;
    } else if (z >= 0.5) {
      ih = 2;
    }

    if (ih > 0) {
      // q > 0.5
      n += 1;
      carry = 0;
      for (i = 0; i < jz; i++) {
        // compute 1-q
        j = iq[i]!;
        if (carry === 0) {
          if (j !== 0) {
            carry = 1;
            iq[i] = 0x1000000 - j;
          }
        } else {
          iq[i] = 0xffffff - j;
        }
      }
      if (q0 > 0) {
        // rare case: chance is 1 in 12
        if (q0 === 1) iq[jz - 1] = iq[jz - 1]! & 0x7fffff;
        else if (q0 === 2) iq[jz - 1] = iq[jz - 1]! & 0x3fffff;
      }
      if (ih === 2) {
        z = 1 - z;
        if (carry !== 0) z -= scalbn(1, q0);
      }
    }

    // check if recomputation is needed
    if (z === 0) {
      j = 0;
      for (i = jz - 1; i >= jk; i--) j |= iq[i]!;
      if (j === 0) {
        // need recomputation; k = number of extra terms needed
        for (k = 1; jk >= k && iq[jk - k] === 0; k++) {
          /* empty */
        }
        for (i = jz + 1; i <= jz + k; i++) {
          // add q[jz+1] to q[jz+k]
          f[jx + i] = IPIO2[jv + i]!;
          fw = 0;
          for (j = 0; j <= jx; j++) fw += x[j]! * f[jx + i - j]!;
          q[i] = fw;
        }
        jz += k;
        continue;
      }
    }
    break;
  }

  // chop off zero terms
  if (z === 0) {
    jz -= 1;
    q0 -= 24;
    while (iq[jz] === 0) {
      jz--;
      q0 -= 24;
    }
  } else {
    // break z into 24-bit if necessary
    z = scalbn(z, -q0);
    if (z >= TWO24) {
      fw = (TWON24 * z) | 0;
      iq[jz] = (z - TWO24 * fw) | 0;
      jz += 1;
      q0 += 24;
      iq[jz] = fw;
    } else {
      iq[jz] = z | 0;
    }
  }

  // convert integer "bit" chunk to floating-point value
  fw = scalbn(1, q0);
  for (i = jz; i >= 0; i--) {
    q[i] = fw * iq[i]!;
    fw *= TWON24;
  }

  // compute PIo2[0,...,jp]*q[jz,...,0]
  for (i = jz; i >= 0; i--) {
    fw = 0;
    for (k = 0; k <= jp && k <= jz - i; k++) fw += PIO2_CHUNKS[k]! * q[i + k]!;
    fq[jz - i] = fw;
  }

  // compress fq[] into y[] (prec 2)
  fw = 0;
  for (i = jz; i >= 0; i--) fw += fq[i]!;
  REM[0] = ih === 0 ? fw : -fw;
  fw = fq[0]! - fw;
  for (i = 1; i <= jz; i++) fw += fq[i]!;
  REM[1] = ih === 0 ? fw : -fw;
  return n & 7;
}

/** High words of n*pi/2 for n = 1..32 (no-cancellation fast path in remPio2Medium). */
const NPIO2_HW = Int32Array.of(
  0x3ff921fb, 0x400921fb, 0x4012d97c, 0x401921fb, 0x401f6a7a, 0x4022d97c,
  0x4025fdbb, 0x402921fb, 0x402c463a, 0x402f6a7a, 0x4031475c, 0x4032d97c,
  0x40346b9c, 0x4035fdbb, 0x40378fdb, 0x403921fb, 0x403ab41b, 0x403c463a,
  0x403dd85a, 0x403f6a7a, 0x40407e4c, 0x4041475c, 0x4042106c, 0x4042d97c,
  0x4043a28c, 0x40446b9c, 0x404534ac, 0x4045fdbb, 0x4046c6cb, 0x40478fdb,
  0x404858eb, 0x404921fb,
);

const INVPIO2 = 6.36619772367581382433e-1; // 0x3FE45F30 0x6DC9C883
const PIO2_1 = 1.57079632673412561417e+0; // 0x3FF921FB 0x54400000
const PIO2_1T = 6.07710050650619224932e-11; // 0x3DD0B461 0x1A626331
const PIO2_2 = 6.07710050630396597660e-11; // 0x3DD0B461 0x1A600000
const PIO2_2T = 2.02226624879595063154e-21; // 0x3BA3198A 0x2E037073
const PIO2_3 = 2.02226624871116645580e-21; // 0x3BA3198A 0x2E000000
const PIO2_3T = 8.47842766036889956997e-32; // 0x397B839A 0x252049C1

/**
 * fdlibm __ieee754_rem_pio2 for x = REM[0]: returns n (mod 8 for huge x) and sets
 * REM[0] + REM[1] = x - n*pi/2 with |REM[0]| <= ~pi/4.  (x is passed through the
 * typed array rather than as an argument so that a non-inlined call does not box it.)
 * Cody–Waite with 33+33+33+53 bits of pi/2 for |x| <= 2^19*pi/2,
 * Payne–Hanek (kernelRemPio2) beyond.
 */
function remPio2(): number {
  const x = REM[0]!;
  const ax = Math.abs(x);
  let z = 0;
  let y0 = 0;
  if (ax < TH_PIO4) {
    // |x| ~<= pi/4, no need for reduction
    REM[0] = x;
    REM[1] = 0;
    return 0;
  }
  if (ax < TH_3PIO4) {
    // |x| < 3pi/4, special case with n = +-1
    const nearPio2 = ax >= TH_PIO2_LO && ax < TH_PIO2_HI;
    if (x > 0) {
      z = x - PIO2_1;
      if (!nearPio2) {
        // 33+53 bit pi is good enough
        y0 = z - PIO2_1T;
        REM[0] = y0;
        REM[1] = z - y0 - PIO2_1T;
      } else {
        // near pi/2, use 33+33+53 bit pi
        z -= PIO2_2;
        y0 = z - PIO2_2T;
        REM[0] = y0;
        REM[1] = z - y0 - PIO2_2T;
      }
      return 1;
    }
    z = x + PIO2_1;
    if (!nearPio2) {
      y0 = z + PIO2_1T;
      REM[0] = y0;
      REM[1] = z - y0 + PIO2_1T;
    } else {
      z += PIO2_2;
      y0 = z + PIO2_2T;
      REM[0] = y0;
      REM[1] = z - y0 + PIO2_2T;
    }
    return -1;
  }
  return ax < TH_MEDIUM ? remPio2Medium() : remPio2Large();
}

/** Medium-size part of remPio2: |x| ~<= 2^19*(pi/2), x in REM[0]; Cody–Waite in up to 3 steps. */
function remPio2Medium(): number {
  const x = REM[0]!;
  F64[0] = x;
  const hx = U32[HI]! | 0;
  const ix = hx & 0x7fffffff;
  let y0 = 0;
  let t = Math.abs(x);
  const n = (t * INVPIO2 + 0.5) | 0;
  const fn = n;
  let r = t - fn * PIO2_1;
  let w = fn * PIO2_1T; // 1st round good to 85 bit
  if (n < 32 && ix !== NPIO2_HW[n - 1]) {
    y0 = r - w; // quick check no cancellation
  } else {
    const j = ix >> 20;
    y0 = r - w;
    F64[0] = y0;
    let i = j - ((U32[HI]! >> 20) & 0x7ff);
    if (i > 16) {
      // 2nd iteration needed, good to 118
      t = r;
      w = fn * PIO2_2;
      r = t - w;
      w = fn * PIO2_2T - (t - r - w);
      y0 = r - w;
      F64[0] = y0;
      i = j - ((U32[HI]! >> 20) & 0x7ff);
      if (i > 49) {
        // 3rd iteration needed, 151 bits acc, will cover all possible cases
        t = r;
        w = fn * PIO2_3;
        r = t - w;
        w = fn * PIO2_3T - (t - r - w);
        y0 = r - w;
      }
    }
  }
  const y1 = r - y0 - w;
  if (hx < 0) {
    REM[0] = -y0;
    REM[1] = -y1;
    return -n;
  }
  REM[0] = y0;
  REM[1] = y1;
  return n;
}

/** Large-argument part of remPio2 (input in REM[0]); kept out of line, it is rarely needed. */
function remPio2Large(): number {
  const x = REM[0]!;
  F64[0] = x;
  const hx = U32[HI]! | 0;
  const lx = U32[LO]!;
  const ix = hx & 0x7fffffff;
  if (ix >= 0x7ff00000) {
    // x is inf or NaN
    REM[0] = REM[1] = x - x;
    return 0;
  }
  // set z = scalbn(|x|, ilogb(x) - 23)
  const e0 = (ix >> 20) - 1046; // e0 = ilogb(z) - 23
  let z = fromWords(ix - (e0 << 20), lx);
  const tx = KR_TX;
  for (let i = 0; i < 2; i++) {
    const c = z | 0;
    tx[i] = c;
    z = (z - c) * TWO24;
  }
  tx[2] = z;
  let nx = 3;
  while (tx[nx - 1] === 0) nx--; // skip zero terms
  const n = kernelRemPio2(tx, e0, nx);
  if (hx < 0) {
    REM[0] = -REM[0]!;
    REM[1] = -REM[1]!;
    return -n;
  }
  return n;
}

/* ------------------------------------------------------------------------ */
/* Trigonometric kernels on [-pi/4, pi/4]                                    */
/* ------------------------------------------------------------------------ */

const S1 = -1.66666666666666324348e-1; // 0xBFC55555 0x55555549
const S2 = 8.33333333332248946124e-3; // 0x3F811111 0x1110F8A6
const S3 = -1.98412698298579493134e-4; // 0xBF2A01A0 0x19C161D5
const S4 = 2.75573137070700676789e-6; // 0x3EC71DE3 0x57B1FE7D
const S5 = -2.50507602534068634195e-8; // 0xBE5AE5E6 0x8A2B9CEB
const S6 = 1.58969099521155010221e-10; // 0x3DE5D93A 0x5ACFD57C

/** fdlibm __kernel_sin: REM[2] = sin(y0 + y1), y0 = REM[0], y1 = REM[1] its tail (iy = 0: y1 is 0). */
function kernelSin(iy: number): void {
  const x = REM[0]!;
  if (Math.abs(x) < TWOM27) {
    REM[2] = x; // |x| < 2^-27
    return;
  }
  const z = x * x;
  const v = z * x;
  const r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  if (iy === 0) {
    REM[2] = x + v * (S1 + z * r);
  } else {
    const y = REM[1]!;
    REM[2] = x - (z * (0.5 * y - v * r) - y - v * S1);
  }
}

const C1 = 4.16666666666666019037e-2; // 0x3FA55555 0x5555554C
const C2 = -1.38888888888741095749e-3; // 0xBF56C16C 0x16C15177
const C3 = 2.48015872894767294178e-5; // 0x3EFA01A0 0x19CB1590
const C4 = -2.75573143513906633035e-7; // 0xBE927E4F 0x809C52AD
const C5 = 2.08757232129817482790e-9; // 0x3E21EE9E 0xBDB4B1C4
const C6 = -1.13596475577881948265e-11; // 0xBDA8FAE9 0xBE8838D4

/** fdlibm __kernel_cos: REM[2] = cos(y0 + y1), y0 = REM[0], y1 = REM[1] its tail. */
function kernelCos(): void {
  const x = REM[0]!;
  const y = REM[1]!;
  const ax = Math.abs(x);
  if (ax < TWOM27) {
    REM[2] = 1; // |x| < 2^-27
    return;
  }
  const z = x * x;
  const r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  if (ax < TH_COS_03) {
    REM[2] = 1 - (0.5 * z - (z * r - x * y)); // |x| < 0.3
    return;
  }
  // qx = |x|/4 with its low word cleared (i.e. truncated to 21 significant bits; done exactly with
  // floor since |x| is in [0.25, 1)), or 0.28125 for |x| > 0.78125
  const qx =
    ax >= TH_COS_078 ? 0.28125 : ax < 0.5 ? Math.floor(ax * TWO22) * TWOM24 : Math.floor(ax * TWO21) * TWOM23;
  const iz = 0.5 * z - qx;
  const a = 1 - qx;
  REM[2] = a - (iz - (z * r - x * y));
}

const T0 = 3.33333333333334091986e-1; // 0x3FD55555 0x55555563
const T1 = 1.33333333333201242699e-1; // 0x3FC11111 0x1110FE7A
const T2 = 5.39682539762260521377e-2; // 0x3FABA1BA 0x1BB341FE
const T3 = 2.18694882948595424599e-2; // 0x3F9664F4 0x8406D637
const T4 = 8.86323982359930005737e-3; // 0x3F8226E3 0xE96E8493
const T5 = 3.59207910759131235356e-3; // 0x3F6D6D22 0xC9560328
const T6 = 1.45620945432529025516e-3; // 0x3F57DBC8 0xFEE08315
const T7 = 5.88041240820264096874e-4; // 0x3F4344D8 0xF2F26501
const T8 = 2.46463134818469906812e-4; // 0x3F3026F7 0x1A8D1068
const T9 = 7.81794442939557092300e-5; // 0x3F147E88 0xA03792A6
const T10 = 7.14072491382608190305e-5; // 0x3F12B80F 0x32F0A7E9
const T11 = -1.85586374855275456654e-5; // 0xBEF375CB 0xDB605373
const T12 = 2.59073051863633712884e-5; // 0x3EFB2A70 0x74BF7AD4
const PIO4 = 7.85398163397448278999e-1; // 0x3FE921FB 0x54442D18
const PIO4LO = 3.06161699786838301793e-17; // 0x3C81A626 0x33145C07

/**
 * fdlibm __kernel_tan: REM[2] = tan(y0 + y1) if iy = 1, -1/tan(y0 + y1) if iy = -1,
 * with y0 = REM[0] and y1 = REM[1] its tail.
 */
function kernelTan(iy: number): void {
  let x = REM[0]!;
  let y = REM[1]!;
  const ax = Math.abs(x);
  const neg = x < 0; // (only used where x != 0)
  let z = 0;
  let r = 0;
  let v = 0;
  let w = 0;
  let s = 0;
  let a = 0;
  let t = 0;
  if (ax < TWOM28) {
    // |x| < 2^-28
    if (x === 0 && iy === -1) {
      REM[2] = 1 / ax;
    } else if (iy === 1) {
      REM[2] = x;
    } else {
      // compute -1 / (x+y) carefully
      w = x + y;
      F64[0] = w;
      U32[LO] = 0;
      z = F64[0]!;
      v = y - (z - x);
      a = -1 / w;
      F64[0] = a;
      U32[LO] = 0;
      t = F64[0]!;
      s = 1 + t * z;
      REM[2] = t + a * (s + t * v);
    }
    return;
  }
  const big = ax >= TH_TAN_067; // |x| >= 0.6744
  if (big) {
    if (neg) {
      x = -x;
      y = -y;
    }
    z = PIO4 - x;
    w = PIO4LO - y;
    x = z + w;
    y = 0;
  }
  z = x * x;
  w = z * z;
  // Break x^5*(T1+x^2*T2+...) into
  // x^5(T1+x^4*T3+...+x^20*T11) + x^5(x^2*(T2+x^4*T4+...+x^22*T12))
  r = T1 + w * (T3 + w * (T5 + w * (T7 + w * (T9 + w * T11))));
  v = z * (T2 + w * (T4 + w * (T6 + w * (T8 + w * (T10 + w * T12)))));
  s = z * x;
  r = y + z * (s * (r + v) + y);
  r += T0 * s;
  w = x + r;
  if (big) {
    v = iy;
    REM[2] = (neg ? -1 : 1) * (v - 2.0 * (x - ((w * w) / (w + v) - r)));
  } else if (iy === 1) {
    REM[2] = w;
  } else {
    // compute -1.0 / (x+r) accurately
    F64[0] = w;
    U32[LO] = 0;
    z = F64[0]!;
    v = r - (z - x); // z+v = r+x
    a = -1.0 / w;
    F64[0] = a;
    U32[LO] = 0;
    t = F64[0]!;
    s = 1.0 + t * z;
    REM[2] = t + a * (s + t * v);
  }
}

/* ------------------------------------------------------------------------ */
/* sin, cos, tan                                                             */
/* ------------------------------------------------------------------------ */

/*
 * With n = (quadrant of x) mod 4 and y = y0 + y1 = x - n*pi/2 (fdlibm's table):
 *     n    sin(x)   cos(x)   tan(x)
 *     0     S(y)     C(y)     T(y)
 *     1     C(y)    -S(y)   -1/T(y)
 *     2    -S(y)    -C(y)     T(y)
 *     3    -C(y)     S(y)   -1/T(y)
 */

/** sin(x): fdlibm s_sin (Cody–Waite / Payne–Hanek reduction + k_sin/k_cos); < 1 ulp for all finite x. */
export function sin(x: number): number {
  let n = 0;
  let iy = 0; // no tail for |x| ~< pi/4
  const ax = Math.abs(x);
  REM[0] = x;
  REM[1] = 0;
  if (!(ax < TH_PIO4)) {
    if (!(ax < Infinity)) return x - x; // sin(Inf or NaN) is NaN
    n = remPio2();
    iy = 1;
  }
  if ((n & 1) === 0) kernelSin(iy);
  else kernelCos();
  const r = REM[2]!;
  return (n & 2) === 0 ? r : -r;
}

/** cos(x): fdlibm s_cos (Cody–Waite / Payne–Hanek reduction + k_sin/k_cos); < 1 ulp for all finite x. */
export function cos(x: number): number {
  let n = 0;
  const ax = Math.abs(x);
  REM[0] = x;
  REM[1] = 0;
  if (!(ax < TH_PIO4)) {
    if (!(ax < Infinity)) return x - x; // cos(Inf or NaN) is NaN
    n = remPio2();
  }
  if ((n & 1) === 0) kernelCos();
  else kernelSin(1);
  const r = REM[2]!;
  return ((n + 1) & 2) === 0 ? r : -r;
}

/** tan(x): fdlibm s_tan (Cody–Waite / Payne–Hanek reduction + k_tan); < 1 ulp for all finite x. */
export function tan(x: number): number {
  let n = 0;
  const ax = Math.abs(x);
  REM[0] = x;
  REM[1] = 0;
  if (!(ax < TH_PIO4)) {
    if (!(ax < Infinity)) return x - x; // tan(Inf or NaN) is NaN
    n = remPio2();
  }
  kernelTan(1 - ((n & 1) << 1)); // 1: n even, -1: n odd
  return REM[2]!;
}

/* ------------------------------------------------------------------------ */
/* atan, atan2                                                               */
/* ------------------------------------------------------------------------ */

const ATANHI0 = 4.63647609000806093515e-1; // 0x3FDDAC67 0x0561BB4F atan(0.5) hi
const ATANHI1 = 7.85398163397448278999e-1; // 0x3FE921FB 0x54442D18 atan(1.0) hi
const ATANHI2 = 9.82793723247329054082e-1; // 0x3FEF730B 0xD281F69B atan(1.5) hi
const ATANHI3 = 1.57079632679489655800e+0; // 0x3FF921FB 0x54442D18 atan(inf) hi
const ATANLO0 = 2.26987774529616870924e-17; // 0x3C7A2B7F 0x222F65E2 atan(0.5) lo
const ATANLO1 = 3.06161699786838301793e-17; // 0x3C81A626 0x33145C07 atan(1.0) lo
const ATANLO2 = 1.39033110312309984516e-17; // 0x3C700788 0x7AF0CBBD atan(1.5) lo
const ATANLO3 = 6.12323399573676603587e-17; // 0x3C91A626 0x33145C07 atan(inf) lo
const AT0 = 3.33333333333329318027e-1; // 0x3FD55555 0x5555550D
const AT1 = -1.99999999998764832476e-1; // 0xBFC99999 0x9998EBC4
const AT2 = 1.42857142725034663711e-1; // 0x3FC24924 0x920083FF
const AT3 = -1.11111104054623557880e-1; // 0xBFBC71C6 0xFE231671
const AT4 = 9.09088713343650656196e-2; // 0x3FB745CD 0xC54C206E
const AT5 = -7.69187620504482999495e-2; // 0xBFB3B0F2 0xAF749A6D
const AT6 = 6.66107313738753120669e-2; // 0x3FB10D66 0xA0D03D51
const AT7 = -5.83357013379057348645e-2; // 0xBFADDE2D 0x52DEFD9A
const AT8 = 4.97687799461593236017e-2; // 0x3FA97B4B 0x24760DEB
const AT9 = -3.65315727442169155270e-2; // 0xBFA2B444 0x2C6A6C2F
const AT10 = 1.62858201153657823623e-2; // 0x3F90AD3A 0xE322DA11

/** atan(x): fdlibm s_atan (reduction to 4 breakpoints + degree-22 odd polynomial); < 1 ulp. */
export function atan(x: number): number {
  REM[0] = x;
  atanCore();
  return REM[2]!;
}

/** fdlibm atan: REM[2] = atan(REM[0]) (scratch-register calling convention, see REM). */
function atanCore(): void {
  // (fdlibm tests the high word ix of |x|; the thresholds below are exact powers
  // of two or short dyadic numbers, so comparing |x| directly is equivalent.)
  let x = REM[0]!;
  const ax = Math.abs(x);
  const neg = x < 0;
  let id = 0;
  if (!(ax < TWO66)) {
    // |x| >= 2^66 or NaN
    if (x !== x) REM[2] = x + x; // NaN
    else REM[2] = x > 0 ? ATANHI3 + ATANLO3 : -ATANHI3 - ATANLO3;
    return;
  }
  if (ax < 0.4375) {
    if (ax < TWOM27) {
      REM[2] = x; // |x| < 2^-27
      return;
    }
    id = -1;
  } else {
    x = ax;
    if (ax < 1.1875) {
      if (ax < 0.6875) {
        // 7/16 <= |x| < 11/16
        id = 0;
        x = (2.0 * x - 1.0) / (2.0 + x);
      } else {
        // 11/16 <= |x| < 19/16
        id = 1;
        x = (x - 1.0) / (x + 1.0);
      }
    } else if (ax < 2.4375) {
      id = 2;
      x = (x - 1.5) / (1.0 + 1.5 * x);
    } else {
      // 2.4375 <= |x| < 2^66
      id = 3;
      x = -1.0 / x;
    }
  }
  // end of argument reduction
  let z = x * x;
  const w = z * z;
  // break sum from i=0 to 10 aT[i]z**(i+1) into odd and even poly
  const s1 = z * (AT0 + w * (AT2 + w * (AT4 + w * (AT6 + w * (AT8 + w * AT10)))));
  const s2 = w * (AT1 + w * (AT3 + w * (AT5 + w * (AT7 + w * AT9))));
  if (id < 0) {
    REM[2] = x - x * (s1 + s2);
    return;
  }
  let hi: number;
  let lo: number;
  if (id === 0) {
    hi = ATANHI0;
    lo = ATANLO0;
  } else if (id === 1) {
    hi = ATANHI1;
    lo = ATANLO1;
  } else if (id === 2) {
    hi = ATANHI2;
    lo = ATANLO2;
  } else {
    hi = ATANHI3;
    lo = ATANLO3;
  }
  z = hi - (x * (s1 + s2) - lo - x);
  REM[2] = neg ? -z : z;
}

const PI_O_4 = 7.8539816339744827900e-1; // 0x3FE921FB 0x54442D18
const PI_O_2 = 1.5707963267948965580e+0; // 0x3FF921FB 0x54442D18
const PI_HI = 3.1415926535897931160e+0; // 0x400921FB 0x54442D18
const PI_LO = 1.2246467991473531772e-16; // 0x3CA1A626 0x33145C07

/** atan2(y, x): fdlibm e_atan2 (quadrant logic + atan(|y/x|) with a pi_lo correction); < 1.5 ulp (measured 1.25). */
export function atan2(y: number, x: number): number {
  if (x !== x || y !== y) return x + y; // x or y is NaN
  if (x === 1) {
    REM[0] = y; // x = 1.0: atan(y)
    atanCore();
    return REM[2]!;
  }
  F64[0] = x;
  const hx = U32[HI]! | 0;
  F64[0] = y;
  const hy = U32[HI]! | 0;
  const ix = hx & 0x7fffffff;
  const iy = hy & 0x7fffffff;
  let m = ((hy >> 31) & 1) | ((hx >> 30) & 2); // 2*sign(x) + sign(y)

  // when y = 0
  if (y === 0) {
    if (m < 2) return y; // atan(+-0, +anything) = +-0
    return m === 2 ? PI_HI : -PI_HI; // atan(+-0, -anything) = +-pi
  }
  // when x = 0
  if (x === 0) return hy < 0 ? -PI_O_2 : PI_O_2;

  // when x is INF
  if (ix === 0x7ff00000) {
    if (iy === 0x7ff00000) {
      switch (m) {
        case 0:
          return PI_O_4; // atan(+INF, +INF)
        case 1:
          return -PI_O_4; // atan(-INF, +INF)
        case 2:
          return 3.0 * PI_O_4; // atan(+INF, -INF)
        default:
          return -3.0 * PI_O_4; // atan(-INF, -INF)
      }
    }
    switch (m) {
      case 0:
        return 0; // atan(+..., +INF)
      case 1:
        return -0; // atan(-..., +INF)
      case 2:
        return PI_HI; // atan(+..., -INF)
      default:
        return -PI_HI; // atan(-..., -INF)
    }
  }
  // when y is INF
  if (iy === 0x7ff00000) return hy < 0 ? -PI_O_2 : PI_O_2;

  // compute y/x
  const k = (iy - ix) >> 20;
  let z: number;
  if (k > 60) {
    // |y/x| > 2^60
    z = PI_O_2 + 0.5 * PI_LO;
    m &= 1;
  } else if (hx < 0 && k < -60) {
    z = 0.0; // 0 > |y|/x > -2^-60
  } else {
    REM[0] = Math.abs(y / x); // safe to do y/x
    atanCore();
    z = REM[2]!;
  }
  switch (m) {
    case 0:
      return z; // atan(+, +)
    case 1:
      return -z; // atan(-, +)
    case 2:
      return PI_HI - (z - PI_LO); // atan(+, -)
    default:
      return z - PI_LO - PI_HI; // atan(-, -)
  }
}

/* ------------------------------------------------------------------------ */
/* exp, expm1                                                                */
/* ------------------------------------------------------------------------ */

const O_THRESHOLD = 7.09782712893383973096e+2; // 0x40862E42 0xFEFA39EF
const U_THRESHOLD = -7.45133219101941108420e+2; // 0xC0874910 0xD52D3051
const LN2_HI = 6.93147180369123816490e-1; // 0x3FE62E42 0xFEE00000
const LN2_LO = 1.90821492927058770002e-10; // 0x3DEA39EF 0x35793C76
const INVLN2 = 1.44269504088896338700e+0; // 0x3FF71547 0x652B82FE
const P1 = 1.66666666666666019037e-1; // 0x3FC55555 0x5555553E
const P2 = -2.77777777770155933842e-3; // 0xBF66C16C 0x16BEBD93
const P3 = 6.61375632143793436117e-5; // 0x3F11566A 0xAF25DE2C
const P4 = -1.65339022054652515390e-6; // 0xBEBBBD41 0xC5D26BF1
const P5 = 4.13813679705723846039e-8; // 0x3E663769 0x72BEA4D0

/** exp(x): fdlibm e_exp (x = k*ln2 + r, Remez rational approximation of exp(r)); < 1 ulp. */
export function exp(x: number): number {
  F64[0] = x;
  let hx = U32[HI]! | 0;
  const lx = U32[LO]!;
  const xsb = hx >>> 31; // sign bit of x
  hx &= 0x7fffffff; // high word of |x|

  // filter out non-finite argument
  if (hx >= 0x40862e42) {
    // |x| >= 709.78...
    if (hx >= 0x7ff00000) {
      if (((hx & 0xfffff) | lx) !== 0) return x + x; // NaN
      return xsb === 0 ? x : 0.0; // exp(+-inf) = {inf, 0}
    }
    if (x > O_THRESHOLD) return Infinity; // overflow
    if (x < U_THRESHOLD) return 0; // underflow
  }

  // argument reduction
  let hi = 0.0;
  let lo = 0.0;
  let k = 0;
  if (hx > 0x3fd62e42) {
    // |x| > 0.5 ln2
    if (hx < 0x3ff0a2b2) {
      // and |x| < 1.5 ln2
      // exp(1) is special-cased (as in V8) so that it returns exactly E;
      // the generic path would be 1 ulp off there.
      if (x === 1.0) return E;
      if (xsb === 0) {
        hi = x - LN2_HI;
        lo = LN2_LO;
        k = 1;
      } else {
        hi = x + LN2_HI;
        lo = -LN2_LO;
        k = -1;
      }
    } else {
      k = (INVLN2 * x + (xsb === 0 ? 0.5 : -0.5)) | 0;
      const t = k;
      hi = x - t * LN2_HI; // t*ln2HI is exact here
      lo = t * LN2_LO;
    }
    x = hi - lo;
  } else if (hx < 0x3e300000) {
    // |x| < 2^-28
    return 1 + x;
  }

  // x is now in primary range
  const t = x * x;
  const c = x - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
  if (k === 0) return 1 - ((x * c) / (c - 2.0) - x);
  const y = 1 - (lo - (x * c) / (2.0 - c) - hi);
  if (k >= -1021) {
    if (k === 1024) return y * 2.0 * TWO1023;
    return y * fromWords(0x3ff00000 + (k << 20), 0);
  }
  return y * fromWords(0x3ff00000 + ((k + 1000) << 20), 0) * TWOM1000;
}

const Q1 = -3.33333333333331316428e-2; // 0xBFA11111 0x111110F4
const Q2 = 1.58730158725481460165e-3; // 0x3F5A01A0 0x19FE5585
const Q3 = -7.93650757867487942473e-5; // 0xBF14CE19 0x9EAADBB7
const Q4 = 4.00821782732936239552e-6; // 0x3ED0CFCA 0x86E65239
const Q5 = -2.01099218183624371326e-7; // 0xBE8AFDB7 0x6E09C32D

/* expm1's tests on the high word hx of |x| (see the thresholds at the top): */
const TH_EXPM1_BIG = fromWords(0x4043687a, 0); // hx >= 0x4043687a (|x| >= 56 ln2)
const TH_EXPM1_HUGE = fromWords(0x40862e42, 0); // hx >= 0x40862e42 (|x| >= 709.78)
const TH_EXPM1_HALF = fromWords(0x3fd62e43, 0); // hx > 0x3fd62e42 (|x| > 0.5 ln2)
const TH_EXPM1_3HALF = fromWords(0x3ff0a2b2, 0); // hx < 0x3ff0a2b2 (|x| < 1.5 ln2)
const TWOM54 = fromWords(0x3c900000, 0); // hx < 0x3c900000 (|x| < 2^-54)
/** POW2[k + POW2_BIAS] = 2^k, exactly, for -64 <= k <= 1023 (fdlibm builds these from words). */
const POW2_BIAS = 64;
const POW2 = Float64Array.from({ length: 1024 + POW2_BIAS }, (_, i) => scalbn(1, i - POW2_BIAS));

/**
 * expm1(x) = e^x - 1: fdlibm s_expm1 (reduction with correction term + rational approximation); < 1 ulp.
 * fdlibm's tests on the high word are comparisons of |x| with the equivalent
 * thresholds, and its powers of two 2^k come from a table: the same operations
 * on the same values without bit access, which is slow in JavaScript (tanh
 * calls expm1 for every unit of the controller network).
 */
export function expm1(x: number): number {
  const ax = Math.abs(x);
  const neg = x < 0; // fdlibm's sign bit xsb, where it is used (x is not +-0 or NaN there)

  // filter out huge and non-finite argument
  if (!(ax < TH_EXPM1_BIG)) {
    // |x| >= 56*ln2, or NaN
    if (!(ax < TH_EXPM1_HUGE)) {
      // |x| >= 709.78..., or NaN
      if (ax !== ax) return x + x; // NaN
      if (ax === Infinity) return neg ? -1.0 : x; // expm1(+-inf) = {inf, -1}
      if (x > O_THRESHOLD) return Infinity; // overflow
    }
    if (neg) return -1.0; // x < -56*ln2
  }

  // argument reduction
  let k = 0;
  let c = 0;
  let t = 0;
  if (ax >= TH_EXPM1_HALF) {
    // |x| > 0.5 ln2
    let hi: number;
    let lo: number;
    if (ax < TH_EXPM1_3HALF) {
      // and |x| < 1.5 ln2
      if (!neg) {
        hi = x - LN2_HI;
        lo = LN2_LO;
        k = 1;
      } else {
        hi = x + LN2_HI;
        lo = -LN2_LO;
        k = -1;
      }
    } else {
      k = (INVLN2 * x + (neg ? -0.5 : 0.5)) | 0;
      t = k;
      hi = x - t * LN2_HI; // t*ln2_hi is exact here
      lo = t * LN2_LO;
    }
    x = hi - lo;
    c = hi - x - lo;
  } else if (ax < TWOM54) {
    // |x| < 2^-54, return x
    return x;
  }

  // x is now in primary range
  const hfx = 0.5 * x;
  const hxs = x * hfx;
  const r1 = 1 + hxs * (Q1 + hxs * (Q2 + hxs * (Q3 + hxs * (Q4 + hxs * Q5))));
  t = 3.0 - r1 * hfx;
  let e = hxs * ((r1 - t) / (6.0 - x * t));
  if (k === 0) return x - (x * e - hxs); // c is 0
  e = x * (e - c) - c;
  e -= hxs;
  if (k === -1) return 0.5 * (x - e) - 0.5;
  if (k === 1) {
    if (x < -0.25) return -2.0 * (e - (x + 0.5));
    return 1 + 2.0 * (x - e);
  }
  let y: number;
  if (k <= -2 || k > 56) {
    // suffice to return exp(x)-1
    y = 1 - (e - x);
    if (k === 1024) y = y * 2.0 * TWO1023;
    else y = y * POW2[k + POW2_BIAS]!;
    return y - 1;
  }
  const twopk = POW2[k + POW2_BIAS]!;
  if (k < 20) {
    t = 1 - POW2[POW2_BIAS - k]!; // t = 1 - 2^-k, exact
    y = t - (e - x);
    y = y * twopk;
  } else {
    t = POW2[POW2_BIAS - k]!; // 2^-k
    y = x - (e + t);
    y += 1;
    y = y * twopk;
  }
  return y;
}

/* ------------------------------------------------------------------------ */
/* log, log1p                                                                */
/* ------------------------------------------------------------------------ */

const LG1 = 6.666666666666735130e-1; // 0x3FE55555 0x55555593
const LG2 = 3.999999999940941908e-1; // 0x3FD99999 0x9997FA04
const LG3 = 2.857142874366239149e-1; // 0x3FD24924 0x94229359
const LG4 = 2.222219843214978396e-1; // 0x3FCC71C5 0x1D8E78AF
const LG5 = 1.818357216161805012e-1; // 0x3FC74664 0x96CB03DE
const LG6 = 1.531383769920937332e-1; // 0x3FC39A09 0xD078C69F
const LG7 = 1.479819860511658591e-1; // 0x3FC2F112 0xDF3E5244

/** log(x): fdlibm e_log (x = 2^k(1+f), log(1+f) via s = f/(2+f) and a degree-14 Remez polynomial); < 1 ulp. */
export function log(x: number): number {
  F64[0] = x;
  let hx = U32[HI]! | 0;
  const lx = U32[LO]!;
  let k = 0;
  if (hx < 0x00100000) {
    // x < 2^-1022
    if (((hx & 0x7fffffff) | lx) === 0) return -Infinity; // log(+-0) = -inf
    if (hx < 0) return NaN; // log(-#) = NaN
    k -= 54;
    x *= TWO54; // subnormal number, scale up x
    hx = hiWord(x);
  }
  if (hx >= 0x7ff00000) return x + x; // +Inf or NaN
  k += (hx >> 20) - 1023;
  hx &= 0x000fffff;
  let i = (hx + 0x95f64) & 0x100000;
  x = withHi(x, hx | (i ^ 0x3ff00000)); // normalize x or x/2
  k += i >> 20;
  const f = x - 1.0;
  let dk: number;
  if ((0x000fffff & (2 + hx)) < 3) {
    // -2^-20 <= f < 2^-20
    if (f === 0) {
      if (k === 0) return 0;
      dk = k;
      return dk * LN2_HI + dk * LN2_LO;
    }
    const R = f * f * (0.5 - 0.33333333333333333 * f);
    if (k === 0) return f - R;
    dk = k;
    return dk * LN2_HI - (R - dk * LN2_LO - f);
  }
  const s = f / (2.0 + f);
  dk = k;
  const z = s * s;
  i = hx - 0x6147a;
  const w = z * z;
  const j = 0x6b851 - hx;
  const t1 = w * (LG2 + w * (LG4 + w * LG6));
  const t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
  i |= j;
  const R = t2 + t1;
  if (i > 0) {
    const hfsq = 0.5 * f * f;
    if (k === 0) return f - (hfsq - s * (hfsq + R));
    return dk * LN2_HI - (hfsq - (s * (hfsq + R) + dk * LN2_LO) - f);
  }
  if (k === 0) return f - s * (f - R);
  return dk * LN2_HI - (s * (f - R) - dk * LN2_LO - f);
}

/** log1p(x) = log(1 + x): fdlibm s_log1p (as log, plus a correction term for the rounding of 1+x); < 1 ulp. */
export function log1p(x: number): number {
  const hx = hiWord(x);
  const ax = hx & 0x7fffffff;
  let k = 1;
  let f = 0;
  let c = 0;
  let hu = 0;
  if (hx < 0x3fda827a) {
    // 1+x < sqrt(2)+
    if (ax >= 0x3ff00000) {
      // x <= -1.0 (or -Inf / negative NaN)
      if (x === -1.0) return -Infinity; // log1p(-1) = -inf
      return NaN; // log1p(x < -1) = NaN
    }
    if (ax < 0x3e200000) {
      // |x| < 2^-29
      if (ax < 0x3c900000) return x; // |x| < 2^-54
      return x - x * x * 0.5;
    }
    if (hx > 0 || hx <= (0xbfd2bec4 | 0)) {
      // sqrt(2)/2- <= 1+x < sqrt(2)+
      k = 0;
      f = x;
      hu = 1;
    }
  }
  if (hx >= 0x7ff00000) return x + x; // +Inf or NaN
  if (k !== 0) {
    let u: number;
    if (hx < 0x43400000) {
      u = 1.0 + x;
      hu = hiWord(u);
      k = (hu >> 20) - 1023;
      c = k > 0 ? 1.0 - (u - x) : x - (u - 1.0); // correction term
      c /= u;
    } else {
      u = x;
      hu = hiWord(u);
      k = (hu >> 20) - 1023;
      c = 0;
    }
    hu &= 0x000fffff;
    // The approximation to sqrt(2) used in thresholds is not critical.
    // However, the ones used above must give less strict bounds than the
    // one here so that the k==0 case is never reached from here, since
    // here we have committed to using the correction term but don't use
    // it if k==0.
    if (hu < 0x6a09e) {
      // u ~< sqrt(2)
      u = withHi(u, hu | 0x3ff00000); // normalize u
    } else {
      k += 1;
      u = withHi(u, hu | 0x3fe00000); // normalize u/2
      hu = (0x00100000 - hu) >> 2;
    }
    f = u - 1.0;
  }
  const hfsq = 0.5 * f * f;
  if (hu === 0) {
    // |f| < 2^-20
    if (f === 0) {
      if (k === 0) return 0;
      c += k * LN2_LO;
      return k * LN2_HI + c;
    }
    const R = hfsq * (1.0 - 0.66666666666666666 * f);
    if (k === 0) return f - R;
    return k * LN2_HI - (R - (k * LN2_LO + c) - f);
  }
  const s = f / (2.0 + f);
  const z = s * s;
  const R = z * (LG1 + z * (LG2 + z * (LG3 + z * (LG4 + z * (LG5 + z * (LG6 + z * LG7))))));
  if (k === 0) return f - (hfsq - s * (hfsq + R));
  return k * LN2_HI - (hfsq - (s * (hfsq + R) + (k * LN2_LO + c)) - f);
}

/* ------------------------------------------------------------------------ */
/* pow                                                                       */
/* ------------------------------------------------------------------------ */

const DP_H1 = 5.84962487220764160156e-1; // 0x3FE2B803 0x40000000
const DP_L1 = 1.35003920212974897128e-8; // 0x3E4CFDEB 0x43CFD006
const L1 = 5.99999999999994648725e-1; // 0x3FE33333 0x33333303
const L2 = 4.28571428578550184252e-1; // 0x3FDB6DB6 0xDB6FABFF
const L3 = 3.33333329818377432918e-1; // 0x3FD55555 0x518F264D
const L4 = 2.72728123808534006489e-1; // 0x3FD17460 0xA91D4101
const L5 = 2.30660745775561754067e-1; // 0x3FCD864A 0x93C9DB65
const L6 = 2.06975017800338417784e-1; // 0x3FCA7E28 0x4A454EEF
const LG2_FULL = 6.93147180559945286227e-1; // 0x3FE62E42 0xFEFA39EF
const LG2_H = 6.93147182464599609375e-1; // 0x3FE62E43 0x00000000
const LG2_L = -1.90465429995776804525e-9; // 0xBE205C61 0x0CA86C39
const OVT = 8.0085662595372944372e-17; // -(1024-log2(ovfl+.5ulp))
const CP = 9.61796693925975554329e-1; // 0x3FEEC709 0xDC3A03FD =2/(3ln2)
const CP_H = 9.61796700954437255859e-1; // 0x3FEEC709 0xE0000000 =(float)cp
const CP_L = -7.02846165095275826516e-9; // 0xBE3E2FE0 0x145B01F5 =tail of cp_h
const IVLN2 = 1.44269504088896338700e+0; // 0x3FF71547 0x652B82FE =1/ln2
const IVLN2_H = 1.44269502162933349609e+0; // 0x3FF71547 0x60000000 =24b 1/ln2
const IVLN2_L = 1.92596299112661746887e-8; // 0x3E54AE0B 0xF85DDF44 =1/ln2 tail

/** pow(x, y): V8's variant of fdlibm e_pow (log2 x in extra precision, 2^(y log2 x) by rational approx.); < 1 ulp, except up to ~1e-13 relative error if |y| > 2^31 and |x-1| < 2^-20 (as in V8). */
export function pow(x: number, y: number): number {
  F64[0] = x;
  const hx = U32[HI]! | 0;
  const lx = U32[LO]!;
  F64[0] = y;
  const hy = U32[HI]! | 0;
  const ly = U32[LO]!;
  let ix = hx & 0x7fffffff;
  const iy = hy & 0x7fffffff;
  let i = 0;
  let j = 0;
  let k = 0;
  let n = 0;
  let z = 0;
  let t = 0;
  let t1 = 0;
  let t2 = 0;
  let u = 0;
  let v = 0;
  let w = 0;
  let r = 0;

  // ECMAScript special cases: pow(NaN, +-0) = 1, pow(x, NaN) = NaN, pow(+-1, +-Infinity) = NaN (C differs).
  // y == zero: x**0 = 1 (also for NaN x, as in ECMAScript)
  if ((iy | ly) === 0) return 1;

  // +-NaN return NaN (ECMAScript: also 1**NaN is NaN)
  if (x !== x || y !== y) return NaN;

  // determine if y is an odd int when x < 0
  // yisint = 0 ... y is not an integer
  // yisint = 1 ... y is an odd int
  // yisint = 2 ... y is an even int
  let yisint = 0;
  if (hx < 0) {
    if (iy >= 0x43400000) {
      yisint = 2; // even integer y
    } else if (iy >= 0x3ff00000) {
      k = (iy >> 20) - 0x3ff; // exponent
      if (k > 20) {
        j = ly >>> (52 - k);
        if (j << (52 - k) === (ly | 0)) yisint = 2 - (j & 1);
      } else if (ly === 0) {
        j = iy >> (20 - k);
        if (j << (20 - k) === iy) yisint = 2 - (j & 1);
      }
    }
  }

  // special value of y
  if (ly === 0) {
    if (iy === 0x7ff00000) {
      // y is +-inf
      if (((ix - 0x3ff00000) | lx) === 0) return NaN; // (+-1)**+-inf is NaN in ECMAScript
      if (ix >= 0x3ff00000) return hy >= 0 ? y : 0; // (|x|>1)**+-inf = inf, 0
      return hy < 0 ? -y : 0; // (|x|<1)**-,+inf = inf, 0
    }
    if (iy === 0x3ff00000) {
      // y is +-1
      return hy < 0 ? 1 / x : x;
    }
    if (hy === 0x40000000) return x * x; // y is 2
    if (hy === 0x3fe00000 && hx >= 0) return Math.sqrt(x); // y is 0.5 and x >= +0
  }

  let ax = Math.abs(x);
  // special value of x
  if (lx === 0) {
    if (ix === 0x7ff00000 || ix === 0 || ix === 0x3ff00000) {
      z = ax; // x is +-0, +-inf, +-1
      if (hy < 0) z = 1 / z; // z = (1/|x|)
      if (hx < 0) {
        if (((ix - 0x3ff00000) | yisint) === 0) {
          z = NaN; // (-1)**non-int is NaN
        } else if (yisint === 1) {
          z = -z; // (x<0)**odd = -(|x|**odd)
        }
      }
      return z;
    }
  }

  n = (hx >> 31) + 1;

  // (x<0)**(non-int) is NaN
  if ((n | yisint) === 0) return NaN;

  let s = 1.0; // s (sign of result -ve**odd) = -1 else = 1
  if ((n | (yisint - 1)) === 0) s = -1.0; // (-ve)**(odd int)

  // |y| is huge
  if (iy > 0x41e00000) {
    // |y| > 2^31
    if (iy > 0x43f00000) {
      // |y| > 2^64, must o/uflow
      if (ix <= 0x3fefffff) return hy < 0 ? HUGE * HUGE : TINY * TINY;
      if (ix >= 0x3ff00000) return hy > 0 ? HUGE * HUGE : TINY * TINY;
    }
    // over/underflow if x is not close to one
    if (ix < 0x3fefffff) return hy < 0 ? s * HUGE * HUGE : s * TINY * TINY;
    if (ix > 0x3ff00000) return hy > 0 ? s * HUGE * HUGE : s * TINY * TINY;
    // now |1-x| is tiny <= 2^-20, suffice to compute log(x) by x-x^2/2+x^3/3-x^4/4
    // (fdlibm / V8 limitation: IVLN2_H * t below is NOT exact — t has up to 32 significant bits — so this
    // branch loses accuracy in proportion to |y*(x-1)|: up to a few hundred ulps before overflow. Kept
    // as is for bit-compatibility with V8's pow.)
    t = ax - 1; // t has 20 trailing zeros
    w = t * t * (0.5 - t * (0.3333333333333333333333 - t * 0.25));
    u = IVLN2_H * t; // ivln2_h has 21 sig. bits
    v = t * IVLN2_L - w * IVLN2;
    t1 = withLo(u + v, 0);
    t2 = v - (t1 - u);
  } else {
    n = 0;
    // take care subnormal number
    if (ix < 0x00100000) {
      ax *= TWO53;
      n -= 53;
      ix = hiWord(ax);
    }
    n += (ix >> 20) - 0x3ff;
    j = ix & 0x000fffff;
    // determine interval
    ix = j | 0x3ff00000; // normalize ix
    if (j <= 0x3988e) {
      k = 0; // |x| < sqrt(3/2)
    } else if (j < 0xbb67a) {
      k = 1; // |x| < sqrt(3)
    } else {
      k = 0;
      n += 1;
      ix -= 0x00100000;
    }
    ax = withHi(ax, ix);
    const bp = k === 0 ? 1.0 : 1.5;
    const dpH = k === 0 ? 0.0 : DP_H1;
    const dpL = k === 0 ? 0.0 : DP_L1;

    // compute ss = s_h+s_l = (x-1)/(x+1) or (x-1.5)/(x+1.5)
    u = ax - bp;
    v = 1 / (ax + bp);
    const ss = u * v;
    const sH = withLo(ss, 0);
    // t_h = ax+bp[k] High
    let tH = fromWords(((ix >> 1) | 0x20000000) + 0x00080000 + (k << 18), 0);
    let tL = ax - (tH - bp);
    const sL = v * (u - sH * tH - sH * tL);
    // compute log(ax)
    let s2 = ss * ss;
    r = s2 * s2 * (L1 + s2 * (L2 + s2 * (L3 + s2 * (L4 + s2 * (L5 + s2 * L6)))));
    r += sL * (sH + ss);
    s2 = sH * sH;
    tH = withLo(3.0 + s2 + r, 0);
    tL = r - (tH - 3.0 - s2);
    // u+v = ss*(1+...)
    u = sH * tH;
    v = sL * tH + tL * ss;
    // 2/(3log2)*(ss+...)
    const pH = withLo(u + v, 0);
    const pL = v - (pH - u);
    const zH = CP_H * pH; // cp_h+cp_l = 2/(3*log2)
    const zL = CP_L * pH + pL * CP + dpL;
    // log2(ax) = (ss+..)*2/(3*log2) = n + dp_h + z_h + z_l
    t = n;
    t1 = withLo(zH + zL + dpH + t, 0);
    t2 = zL - (t1 - t - dpH - zH);
  }

  // split up y into y1+y2 and compute (y1+y2)*(t1+t2)
  const y1 = withLo(y, 0);
  const pL = (y - y1) * t1 + y * t2;
  let pH = y1 * t1;
  z = pL + pH;
  F64[0] = z;
  j = U32[HI]! | 0;
  i = U32[LO]!;
  if (j >= 0x40900000) {
    // z >= 1024
    if (((j - 0x40900000) | i) !== 0) return s * HUGE * HUGE; // z > 1024: overflow
    if (pL + OVT > z - pH) return s * HUGE * HUGE; // overflow
  } else if ((j & 0x7fffffff) >= 0x4090cc00) {
    // z <= -1075
    if (((j - 0xc090cc00) | i) !== 0) return s * TINY * TINY; // z < -1075: underflow
    if (pL <= z - pH) return s * TINY * TINY; // underflow
  }

  // compute 2**(p_h+p_l)
  i = j & 0x7fffffff;
  k = (i >> 20) - 0x3ff;
  n = 0;
  if (i > 0x3fe00000) {
    // |z| > 0.5, set n = [z+0.5]
    n = j + (0x00100000 >> (k + 1));
    k = ((n & 0x7fffffff) >> 20) - 0x3ff; // new k for n
    t = fromWords(n & ~(0x000fffff >> k), 0);
    n = ((n & 0x000fffff) | 0x00100000) >> (20 - k);
    if (j < 0) n = -n;
    pH -= t;
  }
  t = withLo(pL + pH, 0);
  u = t * LG2_H;
  v = (pL - (t - pH)) * LG2_FULL + t * LG2_L;
  z = u + v;
  w = v - (z - u);
  t = z * z;
  t1 = z - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
  // V8 deviation from fdlibm (which has r = (z*t1)/(t1-2) - (w+z*w)): the correction term sits in the
  // divisor.  Kept so that results are bit-identical to V8's own pow (used by Node 20); fdlibm's form
  // differs from it by 1 ulp in ~4% of cases.  Both are < 1 ulp (measured max 0.91 ulp for this form,
  // 0.78 for fdlibm's).
  r = (z * t1) / (t1 - 2.0 - (w + z * w));
  z = 1 - (r - z);
  j = hiWord(z);
  j = (j + (n << 20)) | 0;
  if (j >> 20 <= 0) z = scalbn(z, n); // subnormal output
  else z = withHi(z, j);
  return s * z;
}

/* ------------------------------------------------------------------------ */
/* tanh                                                                      */
/* ------------------------------------------------------------------------ */

/** tanh(x): fdlibm s_tanh (-t/(t+2) or 1-2/(t+2) with t = expm1(-+2|x|), +-1 for |x| >= 22); ~2 ulp (measured 2.01). */
export function tanh(x: number): number {
  // (fdlibm tests the high word of x; these thresholds are powers of two or 22, so
  // comparing |x| is equivalent. x is not NaN or +-0 where its sign is tested.)
  const ax = Math.abs(x);
  let z: number;
  if (!(ax < 22)) {
    if (ax !== ax) return x + x; // tanh(NaN) = NaN
    z = 1; // |x| >= 22 (or infinite), return +-1
  } else {
    if (ax < TWOM28) return x; // |x| < 2^-28: tanh(tiny) = tiny
    if (ax >= 1) {
      // |x| >= 1
      const t = expm1(2 * ax);
      z = 1 - 2 / (t + 2);
    } else {
      const t = expm1(-2 * ax);
      z = -t / (t + 2);
    }
  }
  return x > 0 ? z : -z;
}

/* ------------------------------------------------------------------------ */
/* asin, acos                                                                */
/* ------------------------------------------------------------------------ */

const PIO2_HI = 1.57079632679489655800e+0; // 0x3FF921FB 0x54442D18
const PIO2_LO = 6.12323399573676603587e-17; // 0x3C91A626 0x33145C07
const PIO4_HI = 7.85398163397448278999e-1; // 0x3FE921FB 0x54442D18
const PS0 = 1.66666666666666657415e-1; // 0x3FC55555 0x55555555
const PS1 = -3.25565818622400915405e-1; // 0xBFD4D612 0x03EB6F7D
const PS2 = 2.01212532134862925881e-1; // 0x3FC9C155 0x0E884455
const PS3 = -4.00555345006794114027e-2; // 0xBFA48228 0xB5688F3B
const PS4 = 7.91534994289814532176e-4; // 0x3F49EFE0 0x7501B288
const PS5 = 3.47933107596021167570e-5; // 0x3F023DE1 0x0DFDF709
const QS1 = -2.40339491173441421878e+0; // 0xC0033A27 0x1C8A2D4B
const QS2 = 2.02094576023350569471e+0; // 0x40002AE5 0x9C598AC8
const QS3 = -6.88283971605453293030e-1; // 0xBFE6066C 0x1B8D0159
const QS4 = 7.70381505559019352791e-2; // 0x3FB3B8C5 0xB12E9282

/** asin(x): fdlibm e_asin (rational approximation on [0,0.5], half-angle identity with sqrt on [0.5,1]); < 1 ulp. */
export function asin(x: number): number {
  F64[0] = x;
  const hx = U32[HI]! | 0;
  const lx = U32[LO]!;
  const ix = hx & 0x7fffffff;
  let t = 0;
  let w = 0;
  let p = 0;
  let q = 0;
  if (ix >= 0x3ff00000) {
    // |x| >= 1
    if (((ix - 0x3ff00000) | lx) === 0) return x * PIO2_HI + x * PIO2_LO; // asin(+-1) = +-pi/2
    return NaN; // asin(|x|>1) is NaN
  }
  if (ix < 0x3fe00000) {
    // |x| < 0.5
    if (ix < 0x3e400000) return x; // |x| < 2^-27
    t = x * x;
    p = t * (PS0 + t * (PS1 + t * (PS2 + t * (PS3 + t * (PS4 + t * PS5)))));
    q = 1 + t * (QS1 + t * (QS2 + t * (QS3 + t * QS4)));
    w = p / q;
    return x + x * w;
  }
  // 1 > |x| >= 0.5
  w = 1 - Math.abs(x);
  t = w * 0.5;
  p = t * (PS0 + t * (PS1 + t * (PS2 + t * (PS3 + t * (PS4 + t * PS5)))));
  q = 1 + t * (QS1 + t * (QS2 + t * (QS3 + t * QS4)));
  const s = Math.sqrt(t);
  if (ix >= 0x3fef3333) {
    // |x| > 0.975
    w = p / q;
    t = PIO2_HI - (2.0 * (s + s * w) - PIO2_LO);
  } else {
    w = withLo(s, 0);
    const c = (t - w * w) / (s + w);
    const r = p / q;
    p = 2.0 * s * r - (PIO2_LO - 2.0 * c);
    q = PIO4_HI - 2.0 * w;
    t = PIO4_HI - (p - q);
  }
  return hx > 0 ? t : -t;
}

/** acos(x): fdlibm e_acos (same rational approximation as asin, with half-angle identities); < 1 ulp. */
export function acos(x: number): number {
  F64[0] = x;
  const hx = U32[HI]! | 0;
  const lx = U32[LO]!;
  const ix = hx & 0x7fffffff;
  let z: number;
  let p: number;
  let q: number;
  let r: number;
  let w: number;
  let s: number;
  if (ix >= 0x3ff00000) {
    // |x| >= 1
    if (((ix - 0x3ff00000) | lx) === 0) {
      // |x| == 1
      if (hx > 0) return 0.0; // acos(1) = 0
      return PI_HI + 2.0 * PIO2_LO; // acos(-1) = pi
    }
    return NaN; // acos(|x|>1) is NaN
  }
  if (ix < 0x3fe00000) {
    // |x| < 0.5
    if (ix <= 0x3c600000) return PIO2_HI + PIO2_LO; // |x| < 2^-57
    z = x * x;
    p = z * (PS0 + z * (PS1 + z * (PS2 + z * (PS3 + z * (PS4 + z * PS5)))));
    q = 1 + z * (QS1 + z * (QS2 + z * (QS3 + z * QS4)));
    r = p / q;
    return PIO2_HI - (x - (PIO2_LO - x * r));
  }
  if (hx < 0) {
    // x < -0.5
    z = (1 + x) * 0.5;
    p = z * (PS0 + z * (PS1 + z * (PS2 + z * (PS3 + z * (PS4 + z * PS5)))));
    q = 1 + z * (QS1 + z * (QS2 + z * (QS3 + z * QS4)));
    s = Math.sqrt(z);
    r = p / q;
    w = r * s - PIO2_LO;
    return PI_HI - 2.0 * (s + w);
  }
  // x > 0.5
  z = (1 - x) * 0.5;
  s = Math.sqrt(z);
  const df = withLo(s, 0);
  const c = (z - df * df) / (s + df);
  p = z * (PS0 + z * (PS1 + z * (PS2 + z * (PS3 + z * (PS4 + z * PS5)))));
  q = 1 + z * (QS1 + z * (QS2 + z * (QS3 + z * QS4)));
  r = p / q;
  w = r * s + c;
  return 2.0 * (df + w);
}

/* ------------------------------------------------------------------------ */
/* sqrt, hypot                                                               */
/* ------------------------------------------------------------------------ */

/** sqrt(x): IEEE-754 square root (Math.sqrt is correctly rounded on every engine); <= 0.5 ulp. */
export const sqrt: (x: number) => number = Math.sqrt;

/** hypot(x, y): V8's algorithm max * sqrt(1 + (min/max)^2) (scaling: no spurious over/underflow), bit-identical to V8; < 2 ulp (measured 1.78). */
export function hypot(x: number, y: number): number {
  const ax = Math.abs(x);
  const ay = Math.abs(y);
  if (ax === Infinity || ay === Infinity) return Infinity; // even if the other one is NaN
  if (ax !== ax || ay !== ay) return NaN;
  const max = ax > ay ? ax : ay;
  if (max === 0) return 0;
  const a = ax / max; // one of a, b is exactly 1
  const b = ay / max;
  return Math.sqrt(a * a + b * b) * max;
}
