/**
 * npm run bench: simulation speed, as simulated seconds per wall-clock second, of the diver with its
 * controllers and the recording: standing for 10 s, a 105B from 5 m and a 107C from 10 m; and of
 * the skier: the gallery's bL and bPP, each a whole jump from the start gate to the out-run; and of
 * the snowboarder's gallery back grab from the start to its crash's end; and of the playground's
 * gallery motions (walk then fall over the block; walk, point and go limp), posed while kinematic
 * and simulated once they fall or go limp (the thesis has no figure for them). Each is warmed up
 * (run again until WARM_UP simulated s: V8 optimises for tens of simulated seconds), then run
 * several times; the median is printed beside the thesis's figure (ODE on a 2004 Pentium 4), per
 * wall s and per CPU s of the process (the median run's). Then the wall time of a 21-sample
 * timing optimization of a 5 m dive's last event (101A and 105B) and of bL's landing, on one thread
 * and on the pool of worker threads the app would run on this machine (poolSizeFor), each from the
 * head start the app's simulation worker hands its pool (src/analysis/headStart.ts: the state at
 * the bracket's start, made when the optimizer's panel opens), against the
 * goal of 1.5 s, with the machine's load at the time (the wall times
 * are only as quiet as the machine: with other programs running, the kernel's per-session CPU
 * shares can give the whole process one core's share or less, threads or not), and the same pool
 * replayed on dedicated cores from each simulation's CPU time. The last line is one JSON object.
 *
 * Each sport's rows (and the optimizations) run in a process of their own, one after the other, as
 * a page opened on a link to that sport simulates it: V8 specialises the code the sports share (the
 * solver, the joints, the world's step) to the bodies it has seen, and in one process the sport
 * measured last ran on code shaped by the others' (measured, session 15: the back grab 18.3-20.2
 * simulated s per CPU s alone, 17.1-17.9 after the diver's and the skier's rows). And each sport
 * runs in PROCESSES fresh processes, its rows the median of all their runs beside each process's
 * own: the same code's speed moves with the machine's state, which holds for seconds to minutes
 * (this machine shares its last-level cache with others), and one process's runs, a few seconds,
 * caught one state (session 17, the half-pipe section alone, one after another on the idle machine:
 * 31.2 21.5 30.6 31.5 23.3 31.3; and later 19.7 21.5 29.8 30.2 30.6 19.8 20.0 20.0 20.8 31.1 30.8
 * 21.3). `--only NAME` runs one sport (or `optimize`), `--processes N` sets how many processes;
 * `--section NAME` is the child's own run.
 */
import { settingOf } from '../sports';
import { readFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { parseArgs } from 'node:util';
import { MOTION_VERSION, motionOfSport, parseMotionJson, type MotionDocument } from '../motion/document';
import { simulateMotion } from '../analysis/motionRun';
import type { DivingMotion } from '../sports/diving';
import { simulateDive } from '../sports/diving/simulateDive';
import { diveInput } from '../sports/diving/analysis/report';
import { optimizeEvent, planOptimization } from '../analysis/optimize';
import { advanceHeadStart, headStartOf } from '../analysis/headStart';
import { engineOf } from '../sports/engines';
import { stepOf } from '../sports/runEvents';
import { nodeOptimizerPool } from '../worker/optimizerNode';
import { poolSizeFor } from '../analysis/optimizePool';
import { virtualPoolRun } from '../worker/optimizerVirtual';
import { availableParallelism, loadavg } from 'node:os';

const RUNS = 5;
/** fresh processes each sport's cases run in (see the file comment) */
const PROCESSES = 3;
/** simulated s per wall s, thesis 5.1 */
const THESIS_DIVING = 3.7;
const THESIS_SKIING = 1.68;
const THESIS_SNOWBOARDING = 1.69;
/**
 * s simulated: each case is run until this much is simulated before it is timed. Measured in fresh
 * processes, each successive run's simulated s per CPU s (session 16, the idle machine): the back
 * grab 4.3 5.2 12.0 11.4 11.2 17.5 20.7 20.4 20.6 17.9 17.7 15.5 18.6 17.5 20.9 20.2 19.7 19.8 20.3
 * ... (about 20 from its 15th run, 50 s simulated; and 4.6 5.6 13.6 17.6 13.3 16.3 20.8 ... in a
 * second process), bL 7.8 11.3 17.9 19.5 21.4 20.9 20.3 21.9 (from its 5th, 42 s), 107C 5.4 6.9
 * 15.9 15.0 16.5 18.4 22.4 19.3 21.5 (from its 7th, 26 s): V8 is still optimising (and re-optimising
 * after deoptimisations) over the first tens of simulated seconds. Warmed up by one run (10 s for
 * the back grab), the rows timed that ramp: the back grab's timed runs were its 4th to 8th, and its
 * row read 17.9 where its runs from the 15th on read 18.1-21.8.
 */
const WARM_UP = 50;

/** what a section adds to the last line's JSON object */
type Fields = Record<string, number | boolean>;

interface Case {
  name: string;
  doc: DivingMotion;
  until?: number;
}

const motion = (file: string) =>
  motionOfSport(parseMotionJson(readFileSync(`public/motions/diving/${file}`, 'utf8')), 'diving');
const jump = (file: string) => parseMotionJson(readFileSync(`public/motions/aerials/${file}`, 'utf8'));
const playground = (file: string) =>
  parseMotionJson(readFileSync(`public/motions/playground/${file}`, 'utf8'));

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const fixed = (x: number, digits = 2) => Number(x.toFixed(digits));

const row = (
  name: string,
  simulated: number,
  wall: number,
  cpu: number,
  thesis: number | string,
  perProcess: number[],
) =>
  console.log(
    `| ${name} | ${simulated.toFixed(3)} | ${wall.toFixed(3)} | ${(simulated / wall).toFixed(1)} | ${perProcess.map((x) => x.toFixed(1)).join(' ')} | ${cpu.toFixed(3)} | ${(simulated / cpu).toFixed(1)} | ${thesis} |`,
  );

interface Timed {
  simulated: number;
  wall: number;
  /** s: user and system CPU time of the whole process (V8's compiler threads too) */
  cpu: number;
}

function timed(run: () => number): Timed {
  const start = performance.now();
  const cpu = process.cpuUsage();
  const simulated = run();
  const used = process.cpuUsage(cpu);
  return { simulated, wall: (performance.now() - start) / 1000, cpu: (used.user + used.system) / 1e6 };
}

const timeDive = (c: Case) =>
  timed(
    () => simulateDive(diveInput(c.doc), c.until === undefined ? {} : { until: c.until }).simulation.time,
  );
/** a whole motion through its sport's engine, as the app simulates a document */
const timeMotion = (doc: MotionDocument) => timed(() => simulateMotion(doc).run.simulation.time);

/** one case's timed runs in one process */
interface CaseRuns {
  name: string;
  thesis: number | string;
  runs: Timed[];
}

/** A case warmed up (run until WARM_UP s are simulated, so that V8 has optimised it), then run RUNS times. */
function timedRuns<T>(name: string, input: T, time: (input: T) => Timed, thesis: number | string): CaseRuns {
  for (let warmed = 0; warmed < WARM_UP;) warmed += time(input).simulated;
  return { name, thesis, runs: Array.from({ length: RUNS }, () => time(input)) };
}

/** The diver with its controllers and the recording: standing for 10 s, a 105B from 5 m, a 107C from 10 m. */
function diving(): CaseRuns[] {
  const cases: Case[] = [
    {
      name: 'standing 10 s',
      doc: {
        version: MOTION_VERSION,
        sport: 'diving',
        environment: { platform: 5 },
        events: [{ t: 0, action: 'stand-forward', x: 0.4, y: 0 }],
        meta: {},
      },
      until: 10,
    },
    { name: '105B from 5 m', doc: motion('105b.json') },
    { name: '107C from 10 m', doc: motion('107c.json') },
  ];
  return cases.map((c) => timedRuns(c.name, c, timeDive, THESIS_DIVING));
}

/** The skier: whole jumps from the start gate to the out-run through the aerials engine. */
const aerials = (): CaseRuns[] => [
  timedRuns('bL, small kicker', jump('bl.json'), timeMotion, THESIS_SKIING),
  timedRuns('bPP, big kicker', jump('bpp.json'), timeMotion, THESIS_SKIING),
];

/**
 * The snowboarder: one trick from the start through its engine: the gallery's back grab (crouch,
 * takeoff near the lip, the grab, the landing), to its crash's end.
 */
const halfpipe = (): CaseRuns[] => [
  timedRuns(
    'halfpipe: back grab from the start',
    parseMotionJson(readFileSync('public/motions/halfpipe/back-grab-crash.json', 'utf8')),
    timeMotion,
    THESIS_SNOWBOARDING,
  ),
];

/**
 * The playground: whole gallery motions through its engine. The walk is posed (no physics) until
 * the fall or the rag doll, which is simulated to the end: at rest for 1.5 s, or 5 s after the last
 * press.
 */
const playgroundRows = (): CaseRuns[] => [
  timedRuns('playground: walk, fall over the block', playground('walk-fall-block.json'), timeMotion, 'none'),
  timedRuns('playground: walk, point, go limp', playground('walk-point-limp.json'), timeMotion, 'none'),
];

/**
 * A sport's rows from its cases' runs in PROCESSES processes: each row the median of all of them
 * (wall and CPU apart), beside each process's own median; and the sport's fields: its cases'
 * simulated s over the sum of their median times, and each case's rate.
 */
function report(sport: string, byProcess: CaseRuns[][]): Fields {
  const fields: Fields = {};
  let simulated = 0;
  let wall = 0;
  let cpu = 0;
  byProcess[0].forEach((c, k) => {
    const runs = byProcess.flatMap((cases) => cases[k].runs);
    const w = median(runs.map((r) => r.wall));
    const u = median(runs.map((r) => r.cpu));
    const s = runs[0].simulated;
    const perProcess = byProcess.map((cases) => s / median(cases[k].runs.map((r) => r.wall)));
    simulated += s;
    wall += w;
    cpu += u;
    fields[c.name] = fixed(s / w);
    row(c.name, s, w, u, c.thesis, perProcess);
  });
  return { [sport]: fixed(simulated / wall), [`${sport} (CPU)`]: fixed(simulated / cpu), ...fields };
}

/**
 * The thesis's timing optimization: 21 samples of a 5 m dive's last event, and the thesis's landing
 * optimization of a jump's last event (bL's landing), first on one thread, then on the worker_threads
 * pool the app would run here (poolSizeFor: every core but the page's, and both cores of a 2-core
 * machine, where the page only shows the progress while the workers simulate).
 */
async function optimizations(): Promise<Fields> {
  const OPTIMIZE_RUNS = 5;
  const cores = availableParallelism();
  const workers = poolSizeFor(cores);
  const optimizeCases = ['101a.json', '105b.json'].map((file) => {
    const doc = motion(file);
    return { file, setting: settingOf(doc), events: doc.events, last: doc.events.length - 1 };
  });

  const landing = jump('bl.json');
  const landingCase = {
    file: 'aerials bl.json',
    setting: settingOf(landing),
    events: landing.events,
    last: landing.events.length - 1,
  };
  // The app's pool starts from the simulation worker's run of the motion on screen (a head start,
  // src/analysis/headStart.ts), carried on to the bracket's start when the optimizer's panel was
  // opened; so each case's run and head start are made here first, outside the timing, as the worker
  // made them before the optimization's click. One-thread runs start from it too.
  const allCases = [...optimizeCases, landingCase].map((c) => {
    const engine = engineOf(c.setting.sport);
    const run = engine.simulate(c.setting.environment, c.events);
    const plan = planOptimization(c.setting, c.events, c.last, 't', { samples: 21 });
    const start = stepOf(plan.startTime);
    const head = headStartOf(run, start, c.events.length);
    return {
      ...c,
      head: head && advanceHeadStart(engine, c.setting.environment, c.events, [], head, start),
    };
  });
  const oneThread: Record<string, number> = {};
  for (const c of allCases) {
    optimizeEvent(c.setting, c.events, c.last, 't', { samples: 21, head: c.head }); // warm-up
    oneThread[c.file] = median(
      Array.from({ length: 3 }, () => {
        const start = performance.now();
        optimizeEvent(c.setting, c.events, c.last, 't', { samples: 21, head: c.head });
        return (performance.now() - start) / 1000;
      }),
    );
  }

  const pool = nodeOptimizerPool(workers);
  pool.warm();
  const onPool: Record<string, number> = {};
  const simulations: Record<string, number> = {};
  try {
    for (const c of allCases) {
      // warm: the threads started and their code optimised by one run; each timed run is a new job,
      // so every worker still simulates its own saved state before the event from the head start,
      // as the app's do
      await pool.run(c.setting, c.events, c.last, 't', { samples: 21, head: c.head });
      const walls: number[] = [];
      for (let k = 0; k < OPTIMIZE_RUNS; k++) {
        const start = performance.now();
        const r = await pool.run(c.setting, c.events, c.last, 't', { samples: 21, head: c.head });
        walls.push((performance.now() - start) / 1000);
        simulations[c.file] = r.simulations;
      }
      onPool[c.file] = median(walls);
    }
  } finally {
    pool.close();
  }

  // The same pool on dedicated cores: replayed in virtual time with each simulation's measured CPU
  // time (src/worker/optimizerVirtual.ts), the machine's other programs left out of the figure.
  const replayed: Record<string, number> = {};
  for (const c of allCases) {
    await virtualPoolRun(workers, c.setting, c.events, c.last, 't', { samples: 21, head: c.head }); // warm-up
    const runs: number[] = [];
    for (let k = 0; k < 3; k++)
      runs.push(
        (await virtualPoolRun(workers, c.setting, c.events, c.last, 't', { samples: 21, head: c.head }))
          .seconds,
      );
    replayed[c.file] = median(runs);
  }

  const GOAL = 1.5;
  const load = loadavg()[0];
  const met = (s: number) => (s <= GOAL ? 'met' : 'not met');
  console.log(
    `\n21-sample timing optimization of a 5 m dive's and a jump's last event (median wall s; goal ${GOAL} s; 1-min load ${load.toFixed(1)} on ${cores} cores):`,
  );
  console.log(
    `| motion (metric) | one thread | the app's pool: ${workers} worker thread${workers === 1 ? '' : 's'} (warm) | goal | the pool on ${workers} dedicated core${workers === 1 ? '' : 's'} (CPU-time replay) | goal |`,
  );
  console.log(`|---|---|---|---|---|---|`);
  for (const c of allCases)
    console.log(
      `| ${c.file === landingCase.file ? 'aerials bL (landing cost)' : `${c.file} (entry cost)`} | ${oneThread[c.file].toFixed(2)} | ${onPool[c.file].toFixed(2)} (${simulations[c.file]} simulations) | ${met(onPool[c.file])} | ${replayed[c.file].toFixed(2)} | ${met(replayed[c.file])} |`,
    );
  const worst = Math.max(...allCases.map((c) => onPool[c.file]));
  const worstReplayed = Math.max(...allCases.map((c) => replayed[c.file]));
  return {
    'optimize 21 samples (s, one thread)': fixed(oneThread['101a.json'], 3),
    [`optimize 21 samples (s, ${workers} workers)`]: fixed(onPool['101a.json'], 3),
    'optimize 105B 21 samples (s, one thread)': fixed(oneThread['105b.json'], 3),
    [`optimize 105B 21 samples (s, ${workers} workers)`]: fixed(onPool['105b.json'], 3),
    [`optimize 21 samples (s, ${workers} dedicated cores, replay)`]: fixed(replayed['101a.json'], 3),
    [`optimize 105B 21 samples (s, ${workers} dedicated cores, replay)`]: fixed(replayed['105b.json'], 3),
    'optimize aerials bL 21 samples (s, one thread)': fixed(oneThread[landingCase.file], 3),
    [`optimize aerials bL 21 samples (s, ${workers} workers)`]: fixed(onPool[landingCase.file], 3),
    [`optimize aerials bL 21 samples (s, ${workers} dedicated cores, replay)`]: fixed(
      replayed[landingCase.file],
      3,
    ),
    'optimize goal met (wall, this load)': worst <= GOAL,
    'optimize goal met (dedicated cores)': worstReplayed <= GOAL,
    load: fixed(load),
  };
}

/** each sport's cases, run in a process of its own (PROCESSES times) */
const SPORTS: Record<string, () => CaseRuns[]> = {
  diving,
  aerials,
  halfpipe,
  playground: playgroundRows,
};
const OPTIMIZE = 'optimize';

const { values } = parseArgs({
  options: { section: { type: 'string' }, only: { type: 'string' }, processes: { type: 'string' } },
});

/** this script again in a fresh process, with the loader it was started with (tsx): its last line's JSON */
function inChild(section: string): unknown {
  const child = spawnSync(process.execPath, [...process.execArgv, process.argv[1], '--section', section], {
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'inherit'],
    maxBuffer: 1 << 24,
  });
  if (child.status !== 0) throw new Error(`bench section ${section} failed (exit ${child.status})`);
  const lines = child.stdout.trimEnd().split('\n');
  const last = lines.pop() ?? '{}';
  if (lines.length > 0) console.log(lines.join('\n'));
  return JSON.parse(last);
}

if (values.section !== undefined) {
  // a child: its section's lines, then its results as the last line
  const name = values.section;
  const sport = SPORTS[name];
  if (sport) console.log(JSON.stringify(sport()));
  else if (name === OPTIMIZE) console.log(JSON.stringify(await optimizations()));
  else throw new Error(`no bench section "${name}" (${[...Object.keys(SPORTS), OPTIMIZE].join(', ')})`);
} else {
  const processes = Number(values.processes ?? PROCESSES);
  const only = values.only;
  if (only !== undefined && !SPORTS[only] && only !== OPTIMIZE)
    throw new Error(`no bench section "${only}" (${[...Object.keys(SPORTS), OPTIMIZE].join(', ')})`);
  console.log(
    `| case | simulated s | median wall s | simulated s per wall s | each process's (per wall s) | median CPU s | simulated s per CPU s | thesis (ODE, 2004) |`,
  );
  console.log(`|---|---|---|---|---|---|---|---|`);
  const fields: Fields = {};
  for (const sport of Object.keys(SPORTS)) {
    if (only !== undefined && only !== sport) continue;
    const byProcess = Array.from({ length: processes }, () => inChild(sport) as CaseRuns[]);
    Object.assign(fields, report(sport, byProcess));
  }
  if (only === undefined || only === OPTIMIZE) Object.assign(fields, inChild(OPTIMIZE) as Fields);
  console.log(JSON.stringify(fields));
}
