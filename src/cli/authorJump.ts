/**
 * npm run author-jump -- TEMPLATE CODE [--samples 250] [--keep 8] [--landings 50] [--seed 1]
 * [--out FILE]: authors an aerial jump of the gallery by search, in two stages. A template is a
 * jump's events with each searched number written $name{lo,hi} (src/cli/jumpTemplates/<code>.template,
 * one per code; CODE "straight" asks for no somersault). (A) Random samples of every range, through the
 * aerials engine from the start gate; the samples read as CODE are kept, ranked by how near their
 * somersault is to the one that arrives square to the hill, or by their landing error if they
 * landed. (B) For the best --keep of them, random samples of the last event alone (its time, x, y),
 * re-run from the snapshot before the event ahead of it: the landing is robust once the flight is
 * right, and most samples of (A) fly right and fall. The best motion (CODE and landed, least
 * landing error) is written as a version-3 aerials document to --out (default
 * /tmp/author-jump-CODE-seed<seed>.json); progress goes to stdout.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { AERIALS_ENGINE, type AerialsReport } from '../sports/aerials/engine';
import type { AerialsEnvironment } from '../sports/aerials';
import type { EngineEvent } from '../sports/engine';

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: {
    samples: { type: 'string', default: '250' },
    keep: { type: 'string', default: '8' },
    landings: { type: 'string', default: '50' },
    seed: { type: 'string', default: '1' },
    out: { type: 'string' },
  },
});
const [templateFile, target] = positionals;
if (!templateFile || !target) {
  process.stderr.write(
    'usage: npm run author-jump -- TEMPLATE CODE [--samples N] [--keep K] [--landings M] [--seed S] [--out FILE]\n',
  );
  process.exit(2);
}
const template = readFileSync(templateFile, 'utf8');
const RANGE = /\$(\w+)\{([-\d.]+),([-\d.]+)\}/g;

// a seeded Lehmer generator: the same seed, the same search
let seed = Number(values.seed);
const random = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
const round = (v: number) => Number(v.toFixed(4));

const codeOf = (r: AerialsReport) => r.code ?? 'straight';
/**
 * deg: the somersault that arrives square to the hill. A straight jump that lands turns some 48 deg
 * forward (the kicker sends the skier off leaning back); each somersault adds a turn to that.
 */
const turns = target === 'straight' ? 0 : (target.startsWith('b') ? -1 : 1) * (target.length - 1);
const squareSomersault = 48 + 360 * turns;

/** lower is better: the code first, then landed with its error, then how long it stood (s) */
function score(r: AerialsReport, touchdown: number | null): number {
  const code = codeOf(r) === target ? 0 : 500;
  if (r.landed) return code + (r.landingErrorDeg ?? 0);
  const stood = (r.crashAt ?? 0) - (touchdown ?? r.crashAt ?? 0);
  return code + 1000 - Math.min(500, 200 * stood);
}

/** the best so far (a holder: the searches' closures set it) */
const search: { best: { score: number; environment: AerialsEnvironment; events: EngineEvent[] } | null } = {
  best: null,
};
function consider(
  environment: AerialsEnvironment,
  events: EngineEvent[],
  r: AerialsReport,
  s: number,
  stage: string,
) {
  if (search.best && s >= search.best.score) return;
  search.best = { score: s, environment, events };
  const what = r.landed ? `landed, ${r.landingErrorDeg?.toFixed(1)} deg RMS` : `${r.crash}`;
  process.stdout.write(
    `${stage} ${s.toFixed(1)} ${codeOf(r)} ${what}, somersault ${Math.round(r.read?.somersaultDegrees ?? 0)} deg\n`,
  );
}

// (A) the whole jump
const kept: { rank: number; environment: AerialsEnvironment; events: EngineEvent[] }[] = [];
for (let n = 0; n < Number(values.samples); n++) {
  const text = template.replace(RANGE, (_m, _name, lo: string, hi: string) =>
    String(round(Number(lo) + (Number(hi) - Number(lo)) * random())),
  );
  const events: EngineEvent[] = JSON.parse(text);
  const environment: AerialsEnvironment = { kicker: events[0].action === 'start-big' ? 'big' : 'small' };
  let run;
  try {
    run = AERIALS_ENGINE.simulate(environment, events);
  } catch {
    continue; // a sample the sequence rules refuse
  }
  const r = AERIALS_ENGINE.report(run.simulation.recording, environment, 0, 0);
  const s = score(r, run.simulation.recording.moments.touchdown);
  if (codeOf(r) === target) {
    const rank = r.landed ? s : Math.abs((r.read?.somersaultDegrees ?? 0) - squareSomersault);
    kept.push({ rank, environment, events });
  }
  consider(environment, events, r, s, 'A');
}
kept.sort((a, b) => a.rank - b.rank);
process.stdout.write(`${kept.length} samples read as ${target}\n`);

// (B) the landing of the best of them
for (const { environment, events } of kept.slice(0, Number(values.keep))) {
  const last = events.length - 1;
  const base = AERIALS_ENGINE.simulate(environment, events);
  const simulation = base.simulation;
  const before = base.snapshots[last - 1];
  const touchdown = simulation.recording.moments.touchdown ?? events[last].t + 0.5;
  const from = events[last - 1].t + 0.05;
  for (let n = 0; n < Number(values.landings); n++) {
    const landing = {
      ...events[last],
      t: round(from + (touchdown - from) * random()),
      x: round(random()),
      y: round(random()),
    };
    const tried = [...events.slice(0, last), landing];
    simulation.restore(before);
    AERIALS_ENGINE.runFrom(simulation, tried, last - 1, base.snapshots.slice(0, last - 1), 'finished');
    const r = AERIALS_ENGINE.report(simulation.recording, environment, 0, 0);
    consider(environment, tried, r, score(r, simulation.recording.moments.touchdown), 'B');
  }
}

const found = search.best;
if (!found) process.exit(1);
const out = values.out ?? `/tmp/author-jump-${target}-seed${values.seed}.json`;
const doc = { version: 3, sport: 'aerials', environment: found.environment, events: found.events, meta: {} };
writeFileSync(out, JSON.stringify(doc, null, 1) + '\n');
process.stdout.write(`${out}: score ${found.score.toFixed(1)}\n`);
