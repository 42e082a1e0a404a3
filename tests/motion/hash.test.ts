/** Tests of the pure-TypeScript SHA-256 and trajectoryHash against node:crypto. */
import { createHash } from 'node:crypto';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Sha256, sha256Hex, trajectoryHash } from '../../src/motion/hash';

const nodeSha256 = (bytes: Uint8Array): string => createHash('sha256').update(bytes).digest('hex');
const text = (s: string): Uint8Array => new TextEncoder().encode(s);

/** The doubles as little-endian bytes, written by Node's Buffer rather than a DataView. */
function littleEndian(numbers: ArrayLike<number>): Uint8Array {
  const buffer = Buffer.alloc(numbers.length * 8);
  for (let i = 0; i < numbers.length; i++) buffer.writeDoubleLE(numbers[i], i * 8);
  return buffer;
}

describe('sha256Hex', () => {
  it('matches the FIPS 180-4 test vectors', () => {
    expect(sha256Hex(new Uint8Array(0))).toBe(
      'e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855',
    );
    expect(sha256Hex(text('abc'))).toBe('ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad');
    expect(sha256Hex(text('abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq'))).toBe(
      '248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1',
    );
    expect(sha256Hex(new Uint8Array(1_000_000).fill(0x61))).toBe(
      'cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0',
    );
  });

  it.each([0, 1, 55, 56, 57, 63, 64, 65, 119, 120, 127, 128, 129, 1000, 65_537, 3_000_001])(
    'matches node:crypto on random input of %i bytes',
    (length) => {
      const bytes = new Uint8Array(length);
      for (let i = 0; i < length; i++) bytes[i] = (Math.random() * 256) | 0;
      expect(sha256Hex(bytes)).toBe(nodeSha256(bytes));
    },
  );

  it('matches node:crypto on random inputs of random lengths', () => {
    fc.assert(
      fc.property(fc.uint8Array({ maxLength: 600 }), (bytes) => {
        expect(sha256Hex(bytes)).toBe(nodeSha256(bytes));
      }),
      { numRuns: 500 },
    );
  });

  it('hashes only the bytes of a view, not its whole buffer', () => {
    const buffer = new Uint8Array(200).map((_, i) => i);
    const view = buffer.subarray(13, 150);
    expect(sha256Hex(view)).toBe(nodeSha256(Buffer.from(buffer.slice(13, 150))));
  });

  it('gives the same digest for the same bytes fed in any chunks', () => {
    fc.assert(
      fc.property(fc.uint8Array({ maxLength: 400 }), fc.array(fc.nat(400)), (bytes, cuts) => {
        const hash = new Sha256();
        let start = 0;
        for (const cut of [...cuts.map((c) => c % (bytes.length + 1))].sort((a, b) => a - b)) {
          hash.update(bytes.subarray(start, cut));
          start = cut;
        }
        expect(hash.update(bytes.subarray(start)).hex()).toBe(nodeSha256(bytes));
      }),
      { numRuns: 300 },
    );
  });

  it('refuses to be used after its digest is taken', () => {
    const hash = new Sha256();
    hash.hex();
    expect(() => hash.update(new Uint8Array(1))).toThrow();
    expect(() => hash.hex()).toThrow();
  });
});

describe('trajectoryHash', () => {
  it('is the SHA-256 of the little-endian doubles', () => {
    const states = new Float64Array([0, 1, -2.5, Math.PI, 1e-310, -Infinity, Number.MAX_VALUE]);
    expect(trajectoryHash(states)).toBe(nodeSha256(littleEndian(states)));
    // Fixed value: the same on any platform and in any future version.
    expect(trajectoryHash(new Float64Array([1, 2]))).toBe(
      nodeSha256(Uint8Array.from([0, 0, 0, 0, 0, 0, 0xf0, 0x3f, 0, 0, 0, 0, 0, 0, 0, 0x40])),
    );
  });

  it('matches node:crypto on random doubles, across its internal chunks', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ noNaN: true }), { maxLength: 300 }), (numbers) => {
        expect(trajectoryHash(Float64Array.from(numbers))).toBe(nodeSha256(littleEndian(numbers)));
      }),
      { numRuns: 300 },
    );
    const long = Float64Array.from({ length: 50_001 }, (_, i) => Math.sin(i) * 1e3);
    expect(trajectoryHash(long)).toBe(nodeSha256(littleEndian(long)));
  });

  it('hashes only the first count numbers, and the numbers of a view only', () => {
    const buffer = Float64Array.from({ length: 40 }, (_, i) => i * 0.5);
    const view = buffer.subarray(5, 30);
    expect(trajectoryHash(view)).toBe(nodeSha256(littleEndian(buffer.slice(5, 30))));
    expect(trajectoryHash(view, 10)).toBe(nodeSha256(littleEndian(buffer.slice(5, 15))));
    expect(trajectoryHash(view, 0)).toBe(sha256Hex(new Uint8Array(0)));
  });

  it('tells apart numbers that differ in the last bit, and 0 from -0', () => {
    expect(trajectoryHash(new Float64Array([1]))).not.toBe(
      trajectoryHash(new Float64Array([1 + Number.EPSILON])),
    );
    expect(trajectoryHash(new Float64Array([0]))).not.toBe(trajectoryHash(new Float64Array([-0])));
  });

  it('hashes every NaN as the one quiet NaN', () => {
    const canonical = nodeSha256(Uint8Array.from([0, 0, 0, 0, 0, 0, 0xf8, 0x7f]));
    const states = new Float64Array(1);
    const bytes = new Uint8Array(states.buffer);
    for (const pattern of [
      [0, 0, 0, 0, 0, 0, 0xf8, 0x7f],
      [1, 0, 0, 0, 0, 0, 0xf0, 0x7f], // signalling NaN
      [0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff], // negative NaN with a full payload
    ]) {
      bytes.set(pattern);
      expect(Number.isNaN(states[0])).toBe(true);
      expect(trajectoryHash(states)).toBe(canonical);
    }
  });

  it.each([-1, 4, 1.5, NaN])('rejects count %s for 3 numbers', (count) => {
    expect(() => trajectoryHash(new Float64Array(3), count)).toThrow(RangeError);
  });
});
