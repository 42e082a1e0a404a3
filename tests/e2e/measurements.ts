/** The browser tests' measurements (bundle size, time to first press, clock drift), kept in test-results/measurements.json. */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';

export const RESULTS_DIR = 'test-results';
const FILE = `${RESULTS_DIR}/measurements.json`;

export function recordMeasurement(name: string, value: unknown): void {
  mkdirSync(RESULTS_DIR, { recursive: true });
  const all = existsSync(FILE) ? (JSON.parse(readFileSync(FILE, 'utf8')) as Record<string, unknown>) : {};
  all[name] = value;
  writeFileSync(FILE, JSON.stringify(all, null, 2) + '\n');
}
