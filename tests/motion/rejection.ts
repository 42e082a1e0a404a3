/** rejection(): the MotionError message a reader throws for an input (the test fails if it accepts it or throws anything else). */
import { expect } from 'vitest';
import { MotionError, parseMotion } from '../../src/motion/document';

export function rejection(input: unknown, parse: (input: never) => unknown = parseMotion): string {
  try {
    parse(input as never);
  } catch (error) {
    expect(error).toBeInstanceOf(MotionError);
    return (error as MotionError).message;
  }
  throw new Error('expected a MotionError, but the input was accepted');
}

/** The same for a reader that returns a promise. */
export async function asyncRejection(promise: Promise<unknown>): Promise<string> {
  try {
    await promise;
  } catch (error) {
    expect(error).toBeInstanceOf(MotionError);
    return (error as MotionError).message;
  }
  throw new Error('expected a MotionError, but the input was accepted');
}
