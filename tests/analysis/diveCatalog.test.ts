import { describe, expect, it } from 'vitest';
import {
  degreeOfDifficulty,
  diveCode,
  diveName,
  type DiveNumber,
} from '../../src/sports/diving/analysis/diveCatalog';

const dives: readonly (readonly [DiveNumber, string, string])[] = [
  [{ direction: 1, halfSomersaults: 1, halfTwists: 0, position: 'A' }, '101A', 'forward dive straight'],
  [{ direction: 2, halfSomersaults: 2, halfTwists: 0, position: 'C' }, '202C', 'back somersault tuck'],
  [{ direction: 1, halfSomersaults: 5, halfTwists: 0, position: 'B' }, '105B', 'forward 2½ somersaults pike'],
  [{ direction: 4, halfSomersaults: 4, halfTwists: 0, position: 'C' }, '404C', 'inward 2 somersaults tuck'],
  [
    { direction: 1, halfSomersaults: 3, halfTwists: 2, position: 'D' },
    '5132D',
    'forward 1½ somersaults 1 twist free',
  ],
  [
    { direction: 2, halfSomersaults: 5, halfTwists: 3, position: 'B' },
    '5253B',
    'back 2½ somersaults 1½ twists pike',
  ],
  [{ direction: 3, halfSomersaults: 1, halfTwists: 1, position: 'D' }, '5311D', 'reverse dive ½ twist free'],
  [
    { direction: 1, halfSomersaults: 3, halfTwists: 10, position: 'D' },
    '513XD',
    'forward 1½ somersaults 5 twists free',
  ],
];

describe('dive numbers and names', () => {
  it.each(dives)('%o is %s, %s', (dive, code, name) => {
    expect(diveCode(dive)).toBe(code);
    expect(diveName(dive)).toBe(name);
  });
});

describe('degree of difficulty', () => {
  it('reads the column of the platform height', () => {
    expect(degreeOfDifficulty('105B', 5)).toBe(2.6);
    expect(degreeOfDifficulty('105B', 7.5)).toBe(2.4);
    expect(degreeOfDifficulty('105B', 10)).toBe(2.3);
  });

  it('is null for an unlisted height, dive or value', () => {
    expect(degreeOfDifficulty('105B', 3)).toBeNull();
    expect(degreeOfDifficulty('102A', 10)).toBeNull();
    expect(degreeOfDifficulty('109C', 5)).toBeNull();
  });
});
