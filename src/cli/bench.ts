/**
 * npm run bench: simulation speed, as simulated seconds per wall-clock second, of the diver with its
 * controllers and the recording: standing for 10 s, a 105B from 5 m and a 107C from 10 m. Each is
 * warmed up (V8 needs a few simulated seconds to optimise), then run several times; the median is
 * printed beside the thesis's figure (ODE on a 2004 Pentium 4). Then the wall time of a 21-sample
 * timing optimization. The last line is one JSON object.
 */
import { readFileSync } from 'node:fs';
import { parseMotionJson, type MotionDocument } from '../motion/document';
import { simulateDive } from '../sports/diving/simulateDive';
import { diveInput } from '../analysis/report';
import { optimizeEvent } from '../analysis/optimize';

const RUNS = 5;
/** simulated s per wall s, thesis 5.1 */
const THESIS_DIVING = 3.7;

interface Case {
  name: string;
  doc: MotionDocument;
  until?: number;
}

const motion = (file: string) => parseMotionJson(readFileSync(`public/motions/diving/${file}`, 'utf8'));

const CASES: Case[] = [
  {
    name: 'standing 10 s',
    doc: {
      version: 2,
      sport: 'diving',
      environment: { platform: 5 },
      events: [{ t: 0, action: 'stand-forward', x: 0.4, y: 0 }],
      meta: {},
    },
    until: 10,
  },
  { name: '105B from 5 m', doc: motion('105b.json') },
  { name: '107C from 10 m', doc: motion('107c-10m.json') },
];

function timeOnce(c: Case): { simulated: number; wall: number } {
  const start = performance.now();
  const run = simulateDive(diveInput(c.doc), c.until === undefined ? {} : { until: c.until });
  return { simulated: run.simulation.time, wall: (performance.now() - start) / 1000 };
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const results: Record<string, number> = {};
let totalSimulated = 0;
let totalWall = 0;
console.log(`| case | simulated s | median wall s | simulated s per wall s | thesis (ODE, 2004) |`);
console.log(`|---|---|---|---|---|`);
for (const c of CASES) {
  timeOnce(c); // warm-up
  const runs = Array.from({ length: RUNS }, () => timeOnce(c));
  const wall = median(runs.map((r) => r.wall));
  const simulated = runs[0].simulated;
  totalSimulated += simulated;
  totalWall += wall;
  results[c.name] = Number((simulated / wall).toFixed(2));
  console.log(
    `| ${c.name} | ${simulated.toFixed(3)} | ${wall.toFixed(3)} | ${(simulated / wall).toFixed(1)} | ${THESIS_DIVING} |`,
  );
}

// The thesis's timing optimization: 21 samples of a 5 m dive's last event, single-threaded (the
// app's worker pool splits the samples; on 2 cores it runs about twice as fast).
const dive = motion('101a.json');
const { platform, events } = diveInput(dive);
const last = events.length - 1;
optimizeEvent(platform, events, last, 't', { samples: 21 }); // warm-up
const optimizeWall = median(
  Array.from({ length: 3 }, () => {
    const start = performance.now();
    optimizeEvent(platform, events, last, 't', { samples: 21 });
    return (performance.now() - start) / 1000;
  }),
);
console.log(
  `\n21-sample timing optimization of 101A's last event (5 m), one thread: ${optimizeWall.toFixed(2)} s`,
);
console.log(
  JSON.stringify({
    diving: Number((totalSimulated / totalWall).toFixed(2)),
    ...results,
    'optimize 21 samples (s, one thread)': Number(optimizeWall.toFixed(3)),
  }),
);
