import { describe, expect, it } from 'vitest';
import jumps from '../../../src/sports/aerials/data/jumps.json';
import {
  fittedDd,
  formatJumpCode,
  jumpDifficulty,
  jumpName,
  parseJumpCode,
} from '../../../src/sports/aerials/jumpCatalog';

const code = (text: string) => {
  const c = parseJumpCode(text);
  if (!c) throw new Error(`not a code: ${text}`);
  return c;
};

describe('aerial jump codes', () => {
  it('reads and writes the glossary codes, one token per somersault', () => {
    for (const text of [
      'bFF',
      'bL',
      'bLLT',
      'bLTL',
      'bPP',
      'bTT',
      'fF',
      'fL',
      'fPP',
      'fT',
      'fTT',
      'fTTT',
      'bFdFF',
      'bRuRaF',
    ])
      expect(formatJumpCode(code(text))).toBe(text);
    expect(code('bFdFF').somersaults).toEqual(['F', 'dF', 'F']);
    for (const bad of ['', 'b', 'xT', 'bX', 'BTT', 'bTd', 'fTT '] as const)
      expect(parseJumpCode(bad)).toBeNull();
  });

  it('names a jump in words', () => {
    expect(jumpName(code('bLTL'))).toBe('back lay-tuck-lay (triple)');
    expect(jumpName(code('bFF'))).toBe('back full-full (double)');
    expect(jumpName(code('fTTT'))).toBe('front tuck-tuck-tuck (triple)');
    expect(jumpName(code('bL'))).toBe('back layout (single)');
    expect(jumpName(code('bLdFF'))).toBe('back lay-double full-full (triple)');
  });

  it('gives the listed DD where the FIS list has one', () => {
    expect(jumpDifficulty(code('bFF'))).toEqual({ dd: 3.15, source: 'listed', note: null });
    expect(jumpDifficulty(code('bLLL')).dd).toBe(3.3);
  });

  it('has a fitted rule that reproduces every listed back jump but the rudy-randy', () => {
    const listed = Object.entries(jumps.listed as Record<string, number>);
    expect(listed.length).toBe(28);
    for (const [text, dd] of listed) {
      if (text === 'bRuRaF') expect(fittedDd(code(text).somersaults)).toBeNull();
      else expect(fittedDd(code(text).somersaults), text).toBe(dd);
    }
  });

  it('prices the unlisted thesis back jumps by the rule, marked as such', () => {
    expect(jumpDifficulty(code('bLTL'))).toEqual({ dd: 3.25, source: 'fitted rule', note: null });
    expect(jumpDifficulty(code('bLLT')).dd).toBe(3.25);
    expect(jumpDifficulty(code('bTT')).dd).toBe(2.55);
    expect(jumpDifficulty(code('bPP')).dd).toBe(2.55);
    expect(jumpDifficulty(code('bF')).dd).toBe(2.3);
  });

  it('says a front jump has no known DD, and why', () => {
    const d = jumpDifficulty(code('fTT'));
    expect(d.dd).toBeNull();
    expect(d.source).toBe('none known');
    expect(d.note).toMatch(/front/);
    expect(jumpDifficulty(code('bHT')).dd).toBeNull();
  });
});
