/**
 * npm run author-halfpipe -- TEMPLATE CODE [--samples 100] [--seed 1] [--pipe thesis] [--min-hold S] [--min-spin D]
 * [--rounds R] [--keep 8] [--spread 0.05] [--out FILE]: authors a half-pipe trick by search. A
 * template is a run's events with each searched number written $name{lo,hi}, as author-jump's
 * (src/cli/halfpipeTemplates/<name>.template). Each sample runs through the half-pipe engine from
 * the start and is ranked: landed as CODE first (least landing cost), then read as CODE and off the
 * board (the least lean from the board), then read as CODE and crashed (the latest crash after the
 * touchdown), then the rest; with --min-hold a landed sample whose grab is held less than S s ranks
 * after every landed one that holds it that long (the longer the hold, the better), and with
 * --min-spin a landed sample that turned less than D deg in the air (the recognizer names a spin by
 * the nearest 180, so a 272 deg air landed is a 360) ranks after every landed one that turned that
 * far. With --rounds, R rounds of --samples more follow the random ones, each sample one of the
 * --keep best so far with each of its numbers moved, at even odds, by up to --spread of its range
 * either way (kept within [0, 1] where the range is): the landings are narrow, and the rounds find
 * them near the best misses. Measured (issue 11): the straight air lands taken off at 0.80 s; grabs
 * near it (200 samples) came down 0.1-0.9 s from a crash, the board 60-90 deg off the motion; the
 * back 360 with grab, 0 landed of 10,573 random samples, and of 3,000 random then 7,800 in rounds
 * round the best (a search of the same kind), 222 landed. The best is written as a version-3
 * half-pipe document to --out (default /tmp/author-halfpipe-CODE-seed<seed>.json); a line a sample
 * goes to stdout.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { drawRanges, fillTemplate, round, seededRandom, templateRanges } from './templateSearch';
import { HALFPIPE_ENGINE, type HalfpipeReport } from '../sports/halfpipe/engine';
import type { EngineEvent } from '../sports/engine';
import { HALFPIPE_PIPES, type HalfpipePipe } from '../sports/halfpipe';

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: {
    samples: { type: 'string', default: '100' },
    seed: { type: 'string', default: '1' },
    pipe: { type: 'string', default: 'thesis' },
    out: { type: 'string' },
    'min-hold': { type: 'string', default: '0' },
    'min-spin': { type: 'string', default: '0' },
    rounds: { type: 'string', default: '0' },
    keep: { type: 'string', default: '8' },
    spread: { type: 'string', default: '0.05' },
  },
});
const [templateFile, target] = positionals;
const pipe = values.pipe as HalfpipePipe;
if (!templateFile || !target || !HALFPIPE_PIPES.includes(pipe)) {
  process.stderr.write(
    'usage: npm run author-halfpipe -- TEMPLATE CODE [--samples N] [--seed S] [--pipe thesis|fis22] [--min-hold S] [--min-spin D] [--rounds R] [--keep N] [--spread F] [--out FILE]\n',
  );
  process.exit(2);
}
const template = readFileSync(templateFile, 'utf8');
const random = seededRandom(Number(values.seed));
/** s: the hold a landed grab must reach to rank as landed */
const minHold = Number(values['min-hold']);
/** deg: the turn in the air a landed sample must reach to rank as landed */
const minSpin = Number(values['min-spin']);

/** the sample's rank (smaller is better) and its words */
function rank(r: HalfpipeReport): { score: number; words: string } {
  const off = r.problem?.match(/leant up to (\d+)/);
  const grab = r.grab
    ? `, the ${r.grab.hand} hand on the ${r.grab.edge} edge ${r.grab.held.toFixed(2)} s`
    : '';
  const spin = r.spinDegrees === null ? '' : `, ${Math.round(r.spinDegrees)}°`;
  const short =
    Math.max(0, minHold - (r.grab?.held ?? minHold)) +
    Math.max(0, minSpin - Math.abs(r.spinDegrees ?? 0)) / 360;
  if (r.code === target && r.landed && short > 0)
    return { score: 5 + short, words: `landed short${spin}${grab}` };
  if (r.code === target && r.landed) return { score: r.landingCost ?? 0, words: `landed${spin}${grab}` };
  if (r.code === target && off)
    return { score: 10 + Number(off[1]) / 180, words: `off the board ${off[1]}°` };
  if (r.code === target && r.crashAfter !== null)
    return {
      score: 20 - Math.min(1, r.crashAfter),
      words: `${r.crashPart} ${r.crashAfter.toFixed(2)} s${spin}`,
    };
  return { score: 30, words: r.problem ?? 'not landed' };
}

const ranges = templateRanges(template);
/** `base` with each number moved, at even odds, by up to `spread` of its range either way */
const spread = Number(values.spread);
const moved = (base: readonly number[]): number[] =>
  base.map((v, i) => {
    if (random() < 0.5) return v;
    const { lo, hi } = ranges[i];
    const next = v + (random() - 0.5) * 2 * spread * (hi - lo);
    // a pad's x or y stays on its pad
    return round(lo >= 0 && hi <= 1 ? Math.min(1, Math.max(0, next)) : next);
  });

const environment = { pipe };
type Ranked = { score: number; numbers: number[]; events: EngineEvent[]; report: HalfpipeReport };
/** the best samples so far, best first */
const kept: Ranked[] = [];
const keep = Math.max(1, Number(values.keep));
const samples = Number(values.samples);
const rounds = Number(values.rounds);
const total = samples * (1 + rounds);
for (let k = 0; k < total; k++) {
  const stage = Math.floor(k / samples);
  const numbers =
    stage === 0 || kept.length === 0 ? drawRanges(ranges, random) : moved(kept[k % kept.length].numbers);
  const events: EngineEvent[] = JSON.parse(fillTemplate(template, numbers));
  const run = HALFPIPE_ENGINE.simulate(environment, events);
  const report = HALFPIPE_ENGINE.report(run.simulation.recording, environment, 1, 0) as HalfpipeReport;
  const { score, words } = rank(report);
  const where = stage === 0 ? '' : ` (round ${stage})`;
  process.stdout.write(
    `${k + 1}/${total}${where} ${report.code ?? 'no air'}: ${words} ${JSON.stringify(events)}\n`,
  );
  // a sample the same as one kept is not kept twice
  if (kept.some((r) => r.numbers.every((v, i) => v === numbers[i]))) continue;
  kept.push({ score, numbers, events, report });
  kept.sort((a, b) => a.score - b.score);
  kept.length = Math.min(kept.length, keep);
}
const best = kept[0];
const out = values.out ?? `/tmp/author-halfpipe-${target}-seed${values.seed}.json`;
const r = best.report;
const doc = {
  version: 3,
  sport: 'halfpipe',
  environment,
  events: best.events,
  meta: { title: `${r.name}, ${pipe} pipe (authored by search: ${rank(r).words})` },
};
writeFileSync(out, JSON.stringify(doc, null, 1) + '\n');
process.stdout.write(`best: ${r.name}, ${rank(r).words} -> ${out}\n`);
