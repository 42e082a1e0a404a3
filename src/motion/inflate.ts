/**
 * inflateBounded: raw DEFLATE decompression (fflate's streaming Inflate) that refuses to produce
 * more than a given number of bytes. The input is fed in small pieces and the output counted as it
 * comes, so a "zip bomb" (deflate expands up to ~1032:1) is stopped after about maxBytes plus
 * 1032 x CHUNK bytes, never allocated whole.
 */
import { Inflate } from 'fflate';

/** Input bytes pushed at a time: at most ~66 kB of output per push. */
const CHUNK = 64;

export type InflateResult =
  | { ok: true; bytes: Uint8Array }
  /** produced: how many bytes were inflated before stopping (at most maxBytes + ~1032 x CHUNK) */
  | { ok: false; reason: 'too-large'; produced: number }
  | { ok: false; reason: 'damaged'; detail: string };

export function inflateBounded(data: Uint8Array, maxBytes: number): InflateResult {
  const chunks: Uint8Array[] = [];
  let total = 0;
  const inflater = new Inflate((chunk) => {
    total += chunk.length;
    if (total <= maxBytes) chunks.push(chunk);
  });
  try {
    for (let i = 0; i < data.length || i === 0; i += CHUNK) {
      const end = Math.min(data.length, i + CHUNK);
      inflater.push(data.subarray(i, end), end === data.length);
      if (total > maxBytes) return { ok: false, reason: 'too-large', produced: total };
    }
  } catch (error) {
    return { ok: false, reason: 'damaged', detail: error instanceof Error ? error.message : String(error) };
  }
  const bytes = new Uint8Array(total);
  let at = 0;
  for (const chunk of chunks) {
    bytes.set(chunk, at);
    at += chunk.length;
  }
  return { ok: true, bytes };
}
