/**
 * Deterministic sin, cos and atan2, built only from + - * / (which IEEE 754 rounds the same way on
 * every engine). Math.sin/cos/atan2 are not specified to the last bit: Node 20 and Chromium give
 * different bits for the same argument (measured), and one differing bit in a joint angle makes the
 * whole trajectory's hash differ. The simulation core therefore uses these instead.
 *
 * The algorithms and coefficients are fdlibm's (Sun Microsystems, 1993; s_sin.c, k_sin.c, k_cos.c,
 * e_rem_pio2.c, s_atan.c, e_atan2.c), accurate to about one ulp. The range reduction is the
 * "medium" Cody-Waite one (pi/2 in three 33-bit pieces), exact for |x| < 2^20 * pi/2 (about 1.6e6
 * rad); larger angles never occur in a simulation and lose accuracy gracefully, not determinism.
 */

const INV_PIO2 = 6.36619772367581382433e-1; // 2/pi
const PIO2_1 = 1.57079632673412561417; // first 33 bits of pi/2
const PIO2_2 = 6.0771005063039659766e-11; // next 33 bits
const PIO2_2T = 2.02226624879595063154e-21; // pi/2 - (PIO2_1 + PIO2_2)

const S1 = -1.66666666666666324348e-1;
const S2 = 8.33333333332248946124e-3;
const S3 = -1.98412698298579493134e-4;
const S4 = 2.75573137070700676789e-6;
const S5 = -2.50507602534068634195e-8;
const S6 = 1.58969099521155010221e-10;

const C1 = 4.16666666666666019037e-2;
const C2 = -1.38888888888741095749e-3;
const C3 = 2.48015872894767294178e-5;
const C4 = -2.75573143513906633035e-7;
const C5 = 2.0875723212981748279e-9;
const C6 = -1.13596475577881948265e-11;

/** sin(x + y) for |x + y| <= pi/4, y the tail of the reduced argument. */
function kernelSin(x: number, y: number): number {
  const z = x * x;
  const v = z * x;
  const r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  return x - (z * (0.5 * y - v * r) - y - v * S1);
}

/** cos(x + y) for |x + y| <= pi/4. */
function kernelCos(x: number, y: number): number {
  const z = x * x;
  const w = z * z;
  const r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const hz = 0.5 * z;
  const one = 1 - hz;
  return one + (1 - one - hz + (z * r - x * y));
}

// The reduced argument x = n * pi/2 + (reducedHead + reducedTail), kept in module state so that the
// per-step callers allocate nothing.
let reducedHead = 0;
let reducedTail = 0;

function reduce(x: number): number {
  const n = Math.round(x * INV_PIO2);
  const r0 = x - n * PIO2_1; // exact: n * PIO2_1 has at most 53 bits
  const w0 = n * PIO2_2;
  const r = r0 - w0;
  const w = n * PIO2_2T - (r0 - r - w0);
  reducedHead = r - w;
  reducedTail = r - reducedHead - w;
  return n & 3;
}

export function sin(x: number): number {
  if (!Number.isFinite(x)) return NaN;
  switch (reduce(x)) {
    case 0:
      return kernelSin(reducedHead, reducedTail);
    case 1:
      return kernelCos(reducedHead, reducedTail);
    case 2:
      return -kernelSin(reducedHead, reducedTail);
    default:
      return -kernelCos(reducedHead, reducedTail);
  }
}

export function cos(x: number): number {
  if (!Number.isFinite(x)) return NaN;
  switch (reduce(x)) {
    case 0:
      return kernelCos(reducedHead, reducedTail);
    case 1:
      return -kernelSin(reducedHead, reducedTail);
    case 2:
      return -kernelCos(reducedHead, reducedTail);
    default:
      return kernelSin(reducedHead, reducedTail);
  }
}

const ATAN_HI = [
  4.63647609000806093515e-1, 7.85398163397448278999e-1, 9.82793723247329054082e-1, 1.570796326794896558,
];
const ATAN_LO = [
  2.26987774529616870924e-17, 3.06161699786838301793e-17, 1.39033110312309984516e-17,
  6.12323399573676603587e-17,
];
const AT = [
  3.33333333333329318027e-1, -1.99999999998764832476e-1, 1.42857142725034663711e-1, -1.1111110405462355788e-1,
  9.09088713343650656196e-2, -7.69187620504482999495e-2, 6.66107313738753120669e-2,
  -5.83357013379057348645e-2, 4.97687799461593236017e-2, -3.6531572744216915527e-2, 1.62858201153657823623e-2,
];

/** atan(a) for a >= 0 (finite or +Infinity). */
function atanNonNegative(a: number): number {
  if (a >= 7.378697629483821e19) return ATAN_HI[3] + ATAN_LO[3]; // 2^66: atan is pi/2 to the last bit
  let id: number;
  let x: number;
  if (a < 0.4375) {
    if (a < 7.450580596923828e-9) return a; // 2^-27
    id = -1;
    x = a;
  } else if (a < 1.1875) {
    if (a < 0.6875) {
      id = 0;
      x = (2 * a - 1) / (2 + a);
    } else {
      id = 1;
      x = (a - 1) / (a + 1);
    }
  } else if (a < 2.4375) {
    id = 2;
    x = (a - 1.5) / (1 + 1.5 * a);
  } else {
    id = 3;
    x = -1 / a;
  }
  const z = x * x;
  const w = z * z;
  const s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
  const s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
  if (id < 0) return x - x * (s1 + s2);
  return ATAN_HI[id] - (x * (s1 + s2) - ATAN_LO[id] - x);
}

const PI = Math.PI;
const PI_LO = 1.2246467991473532e-16; // pi - PI

/** The angle of the point (x, y) from the +x axis, in (-pi, pi], as Math.atan2. */
export function atan2(y: number, x: number): number {
  if (Number.isNaN(x) || Number.isNaN(y)) return NaN;
  // Zeros and infinities give exact multiples of pi/4, which every engine rounds alike.
  if (y === 0 || x === 0 || !Number.isFinite(x) || !Number.isFinite(y)) return Math.atan2(y, x);
  const ratio = Math.abs(y / x);
  let z: number;
  if (ratio > 1.152921504606847e18)
    z = 0.5 * PI + 0.5 * PI_LO; // |y/x| > 2^60
  else if (x < 0 && ratio < 8.673617379884035e-19)
    z = 0; // |y/x| < 2^-60
  else z = atanNonNegative(ratio);
  if (x > 0) return y > 0 ? z : -z;
  return y > 0 ? PI - (z - PI_LO) : z - PI_LO - PI;
}
