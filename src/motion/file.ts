/**
 * Motion files (.json, imported by the file picker or by dropping): the size is checked before
 * anything is read, then the text is parsed as a motion document of any known version.
 */
import { MotionError, describeValue, messageOf } from './error';
import { MAX_MOTION_JSON_LENGTH } from './limits';
import { parseMotionJson, type MotionDocument } from './document';

/**
 * Largest motion file read, in bytes: 1 MB. The largest valid document is under 30 kB of compact
 * JSON; this leaves room for any indentation. (A file of at most this many UTF-8 bytes is never
 * more than MAX_MOTION_JSON_LENGTH characters of text.)
 */
export const MAX_MOTION_FILE_BYTES = MAX_MOTION_JSON_LENGTH;

/** What parseMotionFile needs of a File (or Blob). */
export interface MotionFileLike {
  readonly size: number;
  text(): Promise<string>;
}

/** Throws MotionError if a file of this size is not read at all. */
export function checkMotionFileSize(file: { readonly size: number }): void {
  const size: unknown = file?.size;
  if (typeof size !== 'number' || !Number.isSafeInteger(size) || size < 0) {
    throw new MotionError(`this file has no readable size (got ${describeValue(size)})`);
  }
  if (size === 0) throw new MotionError('this file is empty');
  if (size > MAX_MOTION_FILE_BYTES) {
    throw new MotionError(
      `this file is too large for a motion (${size} bytes, more than the ${MAX_MOTION_FILE_BYTES} allowed)`,
    );
  }
}

/** The motion in a file's text (a leading byte-order mark is ignored); throws only MotionError. */
export function parseMotionFileText(text: string): MotionDocument {
  return parseMotionJson(typeof text === 'string' && text.startsWith('\uFEFF') ? text.slice(1) : text);
}

/** Checks a File's size, then reads and parses it; rejects only with MotionError. */
export async function parseMotionFile(file: MotionFileLike): Promise<MotionDocument> {
  checkMotionFileSize(file);
  let text: string;
  try {
    text = await file.text();
  } catch (error) {
    throw new MotionError(`this file could not be read (${messageOf(error)})`);
  }
  return parseMotionFileText(text);
}
