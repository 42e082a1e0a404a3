/**
 * What the result card needs of a sport (src/ui/ResultCard.tsx): whether the motion counts, the
 * words of its title line, its details, what went wrong, and optionally the coaching under it.
 * One of these per sport (./index.ts), each reading only its own sport's report.
 */
import type { ComponentType } from 'react';

export interface ResultFault {
  readonly key: string;
  readonly words: string;
}

export interface ResultView<Report> {
  /** the motion counts (the sport's own rule) */
  readonly valid: (report: Report) => boolean;
  /** the words after the code: its name, or why it is none */
  readonly title: (report: Report) => string;
  readonly Details: ComponentType<{ report: Report }>;
  /** what made it no valid motion, each once */
  readonly faults: (report: Report) => readonly ResultFault[];
  /** what to try next, under the list (none for a sport without coaching) */
  readonly Advice?: ComponentType<{ report: Report }>;
  /** the take's outcome in a few words, for the previous take beside this one */
  readonly outcome: (report: Report) => string;
  /**
   * the card explained in a few sentences, at the end of the guided first motion, with the
   * preset's own sentence about its result
   */
  readonly explain: (report: Report, presetResult: string) => readonly string[];
}

/** "1.23 s", or "–" when the figure is not known */
export const fixed = (v: number | null, digits: number, unit: string): string =>
  v === null ? '–' : `${v.toFixed(digits)} ${unit}`;
