/**
 * npm run author-halfpipe: a template's ranges sampled through the half-pipe engine and the best run
 * written as a half-pipe document; here the landed straight air's template (its ranges one value
 * each), which must come back landed and readable as a motion; and with --rounds, the samples after
 * the random ones are the best kept so far with each number moved by at most --spread of its range.
 */
import { describe, expect, it } from 'vitest';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parseMotion } from '../../src/motion/document';
import { cliOutput, runCli } from '../support/cli';

describe('author-halfpipe CLI', () => {
  it('writes the best sample as a half-pipe document, ranked landed first', () => {
    const out = join(mkdtempSync(join(tmpdir(), 'author-halfpipe-')), 'straight-air.json');
    const stdout = cliOutput(
      runCli(
        'authorHalfpipe',
        'src/cli/halfpipeTemplates/straight-air.template',
        'straight-air',
        '--samples',
        '1',
        '--out',
        out,
      ),
    );
    // landed, with its turn about the board's normal in the air
    expect(stdout).toMatch(/^1\/1 straight-air: landed, -?\d+° /);
    const doc = parseMotion(JSON.parse(readFileSync(out, 'utf8')));
    expect(doc).toMatchObject({ sport: 'halfpipe', environment: { pipe: 'thesis' } });
    expect(doc.events.map((e) => [e.t, e.action])).toEqual([
      [0, 'crouch-left'],
      [0.8, 'takeoff'],
      [1.4, 'landing'],
    ]);
  });

  it('samples its rounds near the best kept so far, within the spread of each range', () => {
    const dir = mkdtempSync(join(tmpdir(), 'author-halfpipe-rounds-'));
    // the straight air with its landing's lean searched over 0.3-0.7 (the landed one is at 0.5)
    const template = join(dir, 'lean.template');
    writeFileSync(
      template,
      readFileSync('src/cli/halfpipeTemplates/straight-air.template', 'utf8').replace(
        '$lean{0.5,0.5}',
        '$lean{0.3,0.7}',
      ),
    );
    const out = join(dir, 'best.json');
    const args = ['--samples', '2', '--rounds', '1', '--keep', '1', '--spread', '0.05', '--seed', '4'];
    const stdout = cliOutput(runCli('authorHalfpipe', template, 'straight-air', ...args, '--out', out));
    const lines = stdout.trim().split('\n');
    const lean = (line: string) => (JSON.parse(line.slice(line.indexOf('['))) as { y: number }[])[2].y;
    // seed 4: the first sample lands (lean 0.5105), the second crashes (0.6338, on its hands)
    expect(lines[0]).toMatch(/^1\/4 straight-air: landed/);
    expect(lines[1]).toMatch(/^2\/4 straight-air: hands/);
    // the round's two samples are the one kept (--keep 1: the landed one), its lean moved by at
    // most 0.05 of the range's 0.4 (and rounded to 4 decimals)
    for (const k of [2, 3]) {
      expect(lines[k]).toMatch(new RegExp(`^${k + 1}/4 \\(round 1\\) `));
      expect(lean(lines[k])).not.toBe(lean(lines[0]));
      expect(Math.abs(lean(lines[k]) - lean(lines[0]))).toBeLessThanOrEqual(0.02 + 1e-4);
    }
    expect(lines[4]).toMatch(/^best: straight air, landed/);
    const leans = lines.slice(0, 4).map(lean);
    // the document written is one of the samples
    const doc = parseMotion(JSON.parse(readFileSync(out, 'utf8')));
    expect(leans).toContain(doc.events[2].y);
  });
});
