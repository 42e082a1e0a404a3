/**
 * Diving's challenge goals (the seam: src/sports/challengeGoal.ts): a dive number from the
 * catalogue, and limits on the entry (the angle from vertical at first contact and through the
 * water, deg) and on the take-off's rise (m), each read from the dive's report.
 */
import { diveName, isListedDive, parseDiveCode } from './analysis/diveCatalog';
import type { MotionReport } from './analysis/report';
import type { SportGoals } from '../challengeGoal';

export const DIVING_GOALS: SportGoals<MotionReport> = {
  codeWord: 'dive number',
  codeProblem: (code) =>
    isListedDive(code) ? null : `"${code}" is not a dive number the catalogue lists (e.g. "105B")`,
  codeName: (code) => (isListedDive(code) ? diveName(parseDiveCode(code)) : code),
  limits: [
    {
      id: 'entryAngle',
      label: 'from vertical at first contact',
      unit: '°',
      bound: 'max',
      from: 1,
      to: 90,
      initial: 10,
      measure: (r) => r.entryAngle,
    },
    {
      id: 'entryRmsAngle',
      label: 'RMS through the water',
      unit: '°',
      bound: 'max',
      from: 1,
      to: 90,
      initial: 15,
      measure: (r) => r.entryRmsAngle,
    },
    {
      id: 'rise',
      label: 'rise off the platform',
      unit: ' m',
      bound: 'min',
      from: 0,
      to: 1.5,
      initial: 0.3,
      measure: (r) => r.takeoff?.rise ?? null,
    },
  ],
  unsound: (r) => (r.valid ? null : (r.problem ?? 'not a valid dive')),
};
