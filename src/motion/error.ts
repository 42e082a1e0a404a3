/**
 * MotionError, the one error every motion reader throws (document, link, file, storage), and
 * describeValue, the short never-throwing description of any input that its messages quote.
 */

/** An input that is not a valid motion; the message names the problem and where. */
export class MotionError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'MotionError';
  }
}

/** A short, never-throwing description of any value for messages: 1.5, "tuck", an object. */
export function describeValue(value: unknown): string {
  switch (typeof value) {
    case 'number':
      return Object.is(value, -0) ? '-0' : String(value);
    case 'string':
      return value.length <= 40
        ? JSON.stringify(value)
        : `${JSON.stringify(value.slice(0, 40))}... (${value.length} characters)`;
    case 'bigint':
      return `${value}n`;
    case 'boolean':
    case 'undefined':
      return String(value);
    case 'object':
      return value === null ? 'null' : Array.isArray(value) ? 'an array' : 'an object';
    default:
      return `a ${typeof value}`;
  }
}

/** Text with its control and invisible line-breaking characters shown as escapes (\n, \u0000), for messages. */
export const printable = (text: string): string =>
  // eslint-disable-next-line no-control-regex
  text.replace(/[\u0000-\u001f\u007f-\u009f\u2028\u2029]/g, (c) =>
    c === '\n'
      ? '\\n'
      : c === '\t'
        ? '\\t'
        : c === '\r'
          ? '\\r'
          : `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`,
  );

/** The message of anything thrown, printable, for wrapping it in a MotionError (JSON.parse quotes its input). */
export const messageOf = (error: unknown): string =>
  error instanceof Error ? printable(error.message) : describeValue(error);
