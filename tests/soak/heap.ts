/**
 * The JavaScript heap of a page and of its dedicated workers (the simulation worker), read over the
 * Chrome DevTools Protocol: Runtime.getHeapUsage in each isolate, optionally after a full garbage
 * collection (HeapProfiler.collectGarbage) so that what is left is what the app still holds. The
 * V8 heap alone does not see the frames: they are Float32Arrays whose bytes live outside it, in
 * array-buffer backing stores, which Runtime.getHeapUsage reports beside it. The figures here count
 * both, so a leak of frames shows; the V8 heap alone is kept too.
 *
 * Playwright's CDP session cannot address the flattened child sessions that
 * Target.setAutoAttach {flatten: true} creates (they have no public handle), so the workers are
 * auto-attached without flattening and spoken to through Target.sendMessageToTarget, which
 * Chromium still supports; the page itself is the session's own target.
 */
import type { BrowserContext, CDPSession, Page } from 'playwright-core';

export const MB = 1024 * 1024;

/** One isolate's heap: V8's used and allocated heap, array buffers' bytes, and Blink's (DOM) heap. */
export interface IsolateHeap {
  usedBytes: number;
  totalBytes: number;
  buffersBytes: number;
  embedderBytes: number;
}

export interface HeapSample {
  /** ms since the probe was attached */
  atMs: number;
  /** a full garbage collection ran in every isolate just before */
  afterGc: boolean;
  page: IsolateHeap;
  /** each dedicated worker of the page (the app has one: the simulation) */
  workers: IsolateHeap[];
  /** MB of JS heap used with its array buffers, page, workers, both: what the 150 MB goal bounds */
  pageMb: number;
  workerMb: number;
  sumMb: number;
  /** MB of the V8 heap alone (without array buffers), page plus workers */
  v8SumMb: number;
  /** MB of array buffers, page plus workers */
  buffersSumMb: number;
}

interface RawHeapUsage {
  usedSize: number;
  totalSize: number;
  embedderHeapUsedSize?: number;
  backingStorageSize?: number;
}

const heapOf = (u: RawHeapUsage): IsolateHeap => ({
  usedBytes: u.usedSize,
  totalBytes: u.totalSize,
  buffersBytes: u.backingStorageSize ?? 0,
  embedderBytes: u.embedderHeapUsedSize ?? 0,
});

const jsBytes = (h: IsolateHeap) => h.usedBytes + h.buffersBytes;

const mb = (bytes: number) => Math.round((bytes / MB) * 100) / 100;

/** ms a worker may take to answer (it steps the simulation between messages) */
const WORKER_ANSWER_MS = 30_000;

export class HeapProbe {
  private readonly workers = new Set<string>();
  private readonly pending = new Map<number, { resolve: (v: unknown) => void; reject: (e: Error) => void }>();
  private nextId = 1;
  private readonly startedAt = Date.now();

  private constructor(private readonly cdp: CDPSession) {
    cdp.on('Target.attachedToTarget', (e) => {
      if (e.targetInfo.type === 'worker') this.workers.add(e.sessionId);
    });
    cdp.on('Target.detachedFromTarget', (e) => {
      if (e.sessionId) this.workers.delete(e.sessionId);
    });
    cdp.on('Target.receivedMessageFromTarget', (e) => {
      const m = JSON.parse(e.message) as { id?: number; result?: unknown; error?: { message: string } };
      const p = m.id === undefined ? undefined : this.pending.get(m.id);
      if (!p || m.id === undefined) return;
      this.pending.delete(m.id);
      if (m.error) p.reject(new Error(m.error.message));
      else p.resolve(m.result);
    });
  }

  /** Attaches to the page and (now and later) to its workers. */
  static async attach(context: BrowserContext, page: Page): Promise<HeapProbe> {
    const probe = new HeapProbe(await context.newCDPSession(page));
    await probe.cdp.send('Target.setAutoAttach', {
      autoAttach: true,
      waitForDebuggerOnStart: false,
      flatten: false,
    });
    return probe;
  }

  /** Waits until `count` workers are attached (the app's worker starts with the page). */
  async waitForWorkers(count = 1, timeoutMs = 10_000): Promise<void> {
    const until = Date.now() + timeoutMs;
    while (this.workers.size < count) {
      if (Date.now() > until) throw new Error(`${this.workers.size} workers attached, ${count} expected`);
      await new Promise((r) => setTimeout(r, 50));
    }
  }

  get workerCount(): number {
    return this.workers.size;
  }

  private inWorker<T>(sessionId: string, method: string): Promise<T> {
    const id = this.nextId++;
    return new Promise<T>((resolve, reject) => {
      const timer = setTimeout(() => {
        this.pending.delete(id);
        reject(new Error(`worker did not answer ${method} within ${WORKER_ANSWER_MS} ms`));
      }, WORKER_ANSWER_MS);
      this.pending.set(id, {
        resolve: (v) => {
          clearTimeout(timer);
          resolve(v as T);
        },
        reject: (e) => {
          clearTimeout(timer);
          reject(e);
        },
      });
      void this.cdp
        .send('Target.sendMessageToTarget', { sessionId, message: JSON.stringify({ id, method }) })
        .catch((e: Error) => this.pending.get(id)?.reject(e));
    });
  }

  /** The heap of the page and of every worker; with gc, after a full collection in each. */
  async sample(gc: boolean): Promise<HeapSample> {
    const workers = [...this.workers];
    if (gc) {
      await Promise.all([
        this.cdp.send('HeapProfiler.collectGarbage'),
        ...workers.map((w) => this.inWorker(w, 'HeapProfiler.collectGarbage')),
      ]);
    }
    const [page, ...inWorkers] = await Promise.all([
      this.cdp.send('Runtime.getHeapUsage') as Promise<RawHeapUsage>,
      ...workers.map((w) => this.inWorker<RawHeapUsage>(w, 'Runtime.getHeapUsage')),
    ]);
    const pageHeap = heapOf(page);
    const workerHeaps = inWorkers.map(heapOf);
    const all = [pageHeap, ...workerHeaps];
    const total = (f: (h: IsolateHeap) => number) => all.reduce((sum, h) => sum + f(h), 0);
    const workerBytes = workerHeaps.reduce((sum, w) => sum + jsBytes(w), 0);
    return {
      atMs: Date.now() - this.startedAt,
      afterGc: gc,
      page: pageHeap,
      workers: workerHeaps,
      pageMb: mb(jsBytes(pageHeap)),
      workerMb: mb(workerBytes),
      sumMb: mb(total(jsBytes)),
      v8SumMb: mb(total((h) => h.usedBytes)),
      buffersSumMb: mb(total((h) => h.buffersBytes)),
    };
  }

  async detach(): Promise<void> {
    for (const p of this.pending.values()) p.reject(new Error('probe detached'));
    this.pending.clear();
    await this.cdp.detach().catch(() => undefined);
  }
}
