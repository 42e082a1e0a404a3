/**
 * Before the browser tests: builds the app (vite build into test-results/app), measures its initial
 * JavaScript gzipped, and serves it with vite preview on a free local port, provided to the tests
 * as `appUrl`.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build, preview } from 'vite';
import { freePort } from './freePort';
import type { TestProject } from 'vitest/node';
import { recordMeasurement } from './measurements';

declare module 'vitest' {
  export interface ProvidedContext {
    appUrl: string;
  }
}

const OUT_DIR = 'test-results/app';

/** kB gzipped of the scripts index.html loads (entry and module preloads), and of the worker. */
function measureBundle(): { initialJsGzipKb: number; workerJsGzipKb: number } {
  const html = readFileSync(join(OUT_DIR, 'index.html'), 'utf8');
  const initial = [...html.matchAll(/(?:src|href)="\.?\/?(assets\/[^"]+\.js)"/g)].map((m) => m[1]);
  const gz = (file: string) => gzipSync(readFileSync(join(OUT_DIR, file)), { level: 9 }).length / 1024;
  const initialJsGzipKb = initial.reduce((sum, f) => sum + gz(f), 0);
  const worker = initial
    .flatMap((f) => [...readFileSync(join(OUT_DIR, f), 'utf8').matchAll(/[\w.-]*worker[\w.-]*\.js/g)])
    .map((m) => join('assets', m[0]));
  const workerJsGzipKb = [...new Set(worker)].reduce((sum, f) => sum + gz(f), 0);
  return {
    initialJsGzipKb: Math.round(initialJsGzipKb * 10) / 10,
    workerJsGzipKb: Math.round(workerJsGzipKb * 10) / 10,
  };
}

export default async function setup(project: TestProject) {
  await build({ logLevel: 'error', build: { outDir: OUT_DIR, emptyOutDir: true } });
  const bundle = measureBundle();
  recordMeasurement('bundle', bundle);
  console.log(
    `initial JS ${bundle.initialJsGzipKb} kB gzipped (goal < 400 kB); the simulation worker ${bundle.workerJsGzipKb} kB more`,
  );
  const server = await preview({
    logLevel: 'error',
    build: { outDir: OUT_DIR },
    preview: { host: '127.0.0.1', port: await freePort(), strictPort: true },
  });
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('vite preview gave no URL');
  project.provide('appUrl', url);
  return async () => {
    await server.close();
  };
}
