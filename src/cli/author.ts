/**
 * npm run author -- FILE.json [--code 101A] [--platform 5|10] [--evals 1500] [--workers 2]
 * [--seed 1] [--lambda 8] [--sigma 0.2] [--until-met] [--out FILE]: re-authors a gallery dive by
 * search so that it meets the gallery's targets (src/sports/diving/analysis/galleryTargets.ts: its own dive
 * number and valid, a takeoff from the feet, a rise of 0.3 m, at most 10° at first contact and 10°
 * RMS through the water). The file's actions stay, in their order; the search moves their times, x
 * and y (src/analysis/search.ts, a seeded (1+lambda) evolution strategy whose generations run on
 * --workers threads, the same result for any number). Progress goes to stderr, one JSON summary to
 * stdout; the best motion, re-simulated after rounding to confirm it, is written as a version-1
 * file to --out (default /tmp/author-<code>-seed<seed>.json). Bad options exit with code 2.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { MotionError, motionOfSport, parseMotionJson } from '../motion/document';
import type { DivingMotion } from '../sports/diving';
import {
  codeFromFile,
  decodeEvents,
  encodeEvents,
  evaluateMotion,
  searchSpace,
  variablesOf,
  versionOneText,
  withEvents,
  type Evaluation,
} from '../sports/diving/analysis/authoring';
import { parseDiveCode } from '../sports/diving/analysis/galleryTargets';
import { minimize } from '../analysis/search';
import { authorPool } from '../worker/authorPool';

const USAGE =
  'usage: npm run author -- FILE.json [--code 101A] [--platform 5|10] [--evals N] [--workers N] [--seed N] [--lambda N] [--sigma S] [--hold 2.y,3.gap] [--until-met] [--out FILE]';

function fail(message: string): never {
  process.stderr.write(`author: ${message}\n`);
  process.exit(2);
}

let parsed;
try {
  parsed = parseArgs({
    allowPositionals: true,
    options: {
      code: { type: 'string' },
      platform: { type: 'string' },
      evals: { type: 'string', default: '1500' },
      workers: { type: 'string', default: '1' },
      seed: { type: 'string', default: '1' },
      lambda: { type: 'string', default: '8' },
      sigma: { type: 'string', default: '0.2' },
      'until-met': { type: 'boolean', default: false },
      hold: { type: 'string', default: '' },
      out: { type: 'string' },
    },
  });
} catch (e) {
  fail(`${(e as Error).message}\n${USAGE}`);
}
const { positionals, values } = parsed;
const file = positionals[0];
if (!file || positionals.length > 1) fail(USAGE);

const integer = (name: string, text: string, lo: number, hi: number): number => {
  const n = Number(text);
  if (!Number.isInteger(n) || n < lo || n > hi)
    fail(`--${name} must be an integer ${lo}..${hi} (got ${text})`);
  return n;
};
const evals = integer('evals', values.evals, 1, 100_000);
const workers = integer('workers', values.workers, 1, 64);
const seed = integer('seed', values.seed, 0, 2 ** 32 - 1);
const lambda = integer('lambda', values.lambda, 1, 256);
const sigma0 = Number(values.sigma);
if (!(sigma0 > 0 && sigma0 <= 2)) fail(`--sigma must be a number in (0, 2] (got ${values.sigma})`);
let platform: 5 | 10 | undefined;
if (values.platform !== undefined) {
  if (values.platform !== '5' && values.platform !== '10')
    fail(`--platform must be 5 or 10 (got ${values.platform})`);
  platform = Number(values.platform) as 5 | 10;
}

let doc: DivingMotion;
try {
  doc = motionOfSport(parseMotionJson(readFileSync(file, 'utf8')), 'diving');
} catch (e) {
  fail(e instanceof MotionError ? `${file}: ${e.message}` : `cannot read ${file}: ${(e as Error).message}`);
}
const code = (values.code ?? codeFromFile(file, doc.meta.title))?.toUpperCase();
if (!code) fail(`cannot tell the dive number from ${file}: give --code`);
if (!parseDiveCode(code)) fail(`--code must be a dive number such as 101A or 5132D (got ${code})`);
const out = values.out ?? `/tmp/author-${code}-seed${seed}.json`;

// --hold keeps variables as the file has them (event index and gap, x or y), e.g. a takeoff's
// effort at 100 %: a search left free trades the jump's height for the rotation it wants
const held = new Set(values.hold.split(',').filter((h) => h !== ''));
for (const h of held)
  if (!/^\d+\.(gap|x|y)$/.test(h))
    fail(`--hold takes event.gap, event.x or event.y, comma-separated (got ${h})`);
const vars = variablesOf(doc.events).filter((v) => !held.has(`${v.index}.${v.kind}`));
const space = searchSpace(vars);
const start = encodeEvents(doc.events, vars);
const docOf = (vector: readonly number[]) =>
  withEvents(doc, decodeEvents(doc.events, vars, vector), platform);

const round = (v: number | null | undefined, digits = 2) =>
  v === null || v === undefined ? null : Number(v.toFixed(digits));
/** The figures of an evaluation worth printing. */
const summary = (e: Evaluation) => ({
  met: e.targets.met,
  score: round(e.targets.score, 4),
  failures: e.targets.failures,
  code: e.code,
  valid: e.valid,
  problem: e.problem,
  fromFeet: e.takeoff?.fromFeet ?? false,
  takeoffProblem: e.takeoff?.problem ?? e.error ?? null,
  rise: round(e.takeoff?.rise, 3),
  peakForce: round(e.takeoff?.peakForce),
  verticalSpeed: round(e.takeoff?.verticalSpeed),
  entryAngle: round(e.entryAngle, 1),
  entryRms: round(e.entryRms, 1),
  entryCost: round(e.entryCost, 4),
  flightTime: round(e.flightTime, 3),
  maxHeight: round(e.maxHeight, 2),
});
const line = (e: Evaluation) =>
  `${e.code ?? '-'}${e.valid ? '' : ' invalid'}, ${e.takeoff?.fromFeet ? 'from the feet' : `takeoff: ${e.takeoff?.problem ?? e.error}`}, ` +
  `rise ${e.takeoff ? e.takeoff.rise.toFixed(2) : '?'} m, entry ${e.entryAngle?.toFixed(1) ?? '?'}°, ${e.entryRms?.toFixed(1) ?? '?'}° RMS`;

const pool = authorPool(workers);
const wallStart = performance.now();
let first: Evaluation | null = null;
let best: Evaluation | null = null;
let latest: Evaluation[] = [];
const log = (text: string) => process.stderr.write(`${text}\n`);
log(
  `author: ${file} as ${code}, ${platform ?? doc.environment.platform} m, ${vars.length} variables, ${evals} evaluations, ${workers} worker${workers > 1 ? 's' : ''}, seed ${seed}`,
);

let result;
try {
  result = await minimize(
    start,
    space,
    async (candidates) => {
      latest = await pool.evaluate(candidates.map(docOf), code);
      for (const e of latest) {
        first ??= e;
        if (!best || e.targets.score < best.targets.score) best = e;
      }
      return latest.map((e) => e.targets.score);
    },
    {
      seed,
      budget: evals,
      lambda,
      sigma0,
      target: values['until-met'] ? 0 : -Infinity,
      onGeneration: (p) => {
        const seconds = ((performance.now() - wallStart) / 1000).toFixed(0);
        log(
          `gen ${p.generation} evals ${p.evaluations} ${seconds}s sigma ${p.sigma.toFixed(3)} restarts ${p.restarts} ` +
            `best ${p.bestValue.toFixed(4)}${p.improved ? ' +' : ''} | ${best ? line(best) : ''}`,
        );
      },
    },
  );
} finally {
  pool.close();
}
const searchSeconds = (performance.now() - wallStart) / 1000;

// Confirm: the best document, rounded as written, simulated again here and read back from its text.
const bestDoc = docOf(result.best);
const text = versionOneText(bestDoc);
const confirmed = evaluateMotion(motionOfSport(parseMotionJson(text), 'diving'), code);
writeFileSync(out, text);
log(`author: ${confirmed.targets.met ? 'targets met' : 'targets not met'}: ${line(confirmed)}; wrote ${out}`);

process.stdout.write(
  JSON.stringify({
    file,
    code,
    platform: bestDoc.environment.platform,
    seed,
    workers,
    variables: vars.length,
    evaluations: result.evaluations,
    bestAt: result.bestAt,
    generations: result.generations,
    restarts: result.restarts,
    wallSeconds: Number(searchSeconds.toFixed(1)),
    met: confirmed.targets.met,
    confirmedScore: confirmed.targets.score,
    searchScore: result.bestValue,
    start: first ? summary(first) : null,
    best: summary(confirmed),
    trajectoryHash: confirmed.trajectoryHash,
    out,
    events: bestDoc.events,
  }) + '\n',
);
