/**
 * The optimizer pool on dedicated cores, replayed in virtual time (for the bench, on a machine
 * other programs keep busy): the real pool logic drives in-process workers whose every simulation
 * really runs and is timed in CPU time; each answer is delivered when that worker, had it a core
 * to itself, would have finished. The virtual time at the end is the pool's wall time on `size`
 * free cores, message passing aside (tens of microseconds a message). Node only (process.cpuUsage).
 */
import type { SportSetting } from '../sports';
import {
  OptimizerPool,
  serveOptimizer,
  type FromOptimizer,
  type OptimizerPort,
  type PoolOptions,
  type PoolResult,
} from '../analysis/optimizePool';
import type { Parameter } from '../analysis/optimize';
import type { EngineEvent } from '../sports/engine';

/** ms of CPU time (this thread's process: nothing else runs in it meanwhile) */
const cpuMs = () => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
};

class VirtualClock {
  now = 0;
  private readonly due: { at: number; deliver: () => void }[] = [];

  at(time: number, deliver: () => void): void {
    this.due.push({ at: time, deliver });
  }

  /** Delivers the answers in time order, each once the pool has done all it can before it. */
  async runUntil(done: () => boolean): Promise<void> {
    for (;;) {
      await new Promise((resolve) => setImmediate(resolve));
      if (done()) return;
      if (this.due.length === 0) throw new Error('the virtual pool is stuck: nothing due');
      this.due.sort((a, b) => a.at - b.at);
      const next = this.due.shift()!;
      this.now = Math.max(this.now, next.at);
      next.deliver();
    }
  }
}

function virtualPort(clock: VirtualClock): OptimizerPort {
  let receive: (m: FromOptimizer) => void = () => undefined;
  let freeAt = 0;
  let answer: FromOptimizer | null = null;
  const handle = serveOptimizer((m) => (answer = m));
  return {
    post(m) {
      const start = cpuMs();
      answer = null;
      handle(m);
      const took = cpuMs() - start;
      const begin = Math.max(clock.now, freeAt);
      freeAt = begin + took;
      const reply = answer as FromOptimizer | null;
      if (reply) clock.at(freeAt, () => receive(reply));
    },
    listen(r) {
      receive = r;
    },
    terminate() {
      receive = () => undefined;
    },
  };
}

/** One run of the pool on `size` virtual cores: its result and its wall time there (s). */
export async function virtualPoolRun(
  size: number,
  setting: SportSetting,
  events: readonly EngineEvent[],
  index: number,
  parameter: Parameter,
  options: PoolOptions = {},
): Promise<{ result: PoolResult; seconds: number }> {
  const clock = new VirtualClock();
  const pool = new OptimizerPool(() => virtualPort(clock), size);
  let result: PoolResult | null = null;
  let failure: unknown = null;
  pool.run(setting, events, index, parameter, options).then(
    (r) => (result = r),
    (e) => (failure = e),
  );
  await clock.runUntil(() => result !== null || failure !== null);
  pool.close();
  if (failure) throw failure;
  return { result: result!, seconds: clock.now / 1000 };
}
