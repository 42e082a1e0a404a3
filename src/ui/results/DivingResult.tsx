/**
 * Diving's part of the result card: the DD, the entry's two angles, each named for when it is
 * measured (at first contact; through the water, RMS, with the largest angle reached), one verdict
 * on the entry from both, flight time, peak height and the takeoff's figures; what else made it no
 * valid dive; what to try, and the one change most likely to help as a button (Coaching). In the
 * vocabulary of src/sports/diving/analysis/entryWords.ts, from the report alone.
 */
import type { MotionReport } from '../../sports/diving/analysis/report';
import { isEntryFault } from '../../sports/diving/analysis/entryVerdict';
import {
  ENTRY_LABELS,
  contactText,
  maxText,
  verdictText,
  waterText,
} from '../../sports/diving/analysis/entryWords';
import { Coaching } from '../Coaching';
import { diveExplained, diveOutcomeText } from './divingOutcome';
import { fixed, type ResultView } from './resultView';

function DivingDetails({ report }: { report: MotionReport }) {
  const verdict = report.entryVerdict;
  return (
    <>
      <dl>
        <div>
          <dt>DD</dt>
          <dd>{report.dd === null ? '–' : report.dd.toFixed(1)}</dd>
        </div>
        <div data-entry="contact">
          <dt>{ENTRY_LABELS.contact}</dt>
          <dd>{contactText(report.entryAngle, report.entryContactSense)}</dd>
        </div>
        <div data-entry="water">
          <dt>{ENTRY_LABELS.water}</dt>
          <dd>{waterText(report.entryRmsAngle, report.entrySense)}</dd>
        </div>
        <div data-entry="max">
          <dt>{ENTRY_LABELS.max}</dt>
          <dd>{maxText(report.entryMaxAngle)}</dd>
        </div>
        <div>
          <dt>flight time</dt>
          <dd>{fixed(report.flightTime, 2, 's')}</dd>
        </div>
        <div>
          <dt>peak COM height</dt>
          <dd>{fixed(report.maxHeight, 2, 'm')}</dd>
        </div>
        {report.takeoff && (
          <div className="takeoff-figures" data-testid="takeoff-figures">
            <dt>takeoff</dt>
            <dd>
              {`${report.takeoff.verticalSpeed.toFixed(1)} m/s up, rose ${report.takeoff.rise.toFixed(2)} m; `}
              {`peak push ${report.takeoff.peakForce.toFixed(1)} body weights, `}
              {`${Math.round(report.takeoff.soleVerticalShare * 100)} % from the soles`}
            </dd>
          </div>
        )}
      </dl>
      <p
        className={`verdict ${isEntryFault(verdict) || verdict === null ? 'verdict-bad' : 'verdict-good'}`}
        data-testid="entry-verdict"
        data-verdict={verdict ?? 'none'}
      >
        {verdict === null ? 'No water entry.' : verdictText(verdict)}
      </p>
    </>
  );
}

export const DIVING_RESULT: ResultView<MotionReport> = {
  valid: (report) => report.valid,
  title: (report) => (report.valid ? report.name : 'not a valid dive'),
  Details: DivingDetails,
  // beside the entry's verdict: a takeoff that was none (src/sports/diving/analysis/takeoff.ts), and the
  // analysis's reason the dive is no valid one (e.g. "flat on the front" names the side)
  faults: (report) => {
    const takeoff = report.takeoff?.problem ?? null;
    return [
      ...(takeoff ? [{ key: 'takeoff', words: takeoff }] : []),
      ...(report.problem && report.problem !== takeoff ? [{ key: 'problem', words: report.problem }] : []),
    ];
  },
  Advice: Coaching,
  outcome: diveOutcomeText,
  explain: diveExplained,
};
