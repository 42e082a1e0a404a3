/** The browser tests' measurements (bundle size, time to first press, clock drift), kept in test-results/measurements.json. */
import { existsSync, mkdirSync, readFileSync, renameSync, writeFileSync } from 'node:fs';

export const RESULTS_DIR = 'test-results';
const FILE = `${RESULTS_DIR}/measurements.json`;

export function recordMeasurement(name: string, value: unknown): void {
  mkdirSync(RESULTS_DIR, { recursive: true });
  const all = existsSync(FILE) ? (JSON.parse(readFileSync(FILE, 'utf8')) as Record<string, unknown>) : {};
  all[name] = value;
  // written whole and renamed into place: two test files running at once never read half a file
  const written = `${FILE}.${process.pid}.${Math.random().toString(36).slice(2)}.tmp`;
  writeFileSync(written, JSON.stringify(all, null, 2) + '\n');
  renameSync(written, FILE);
}
