/**
 * Freestyle aerial skiing's part of the result card: the DD (marked when it comes from the fitted
 * rule rather than the list, or why none is known), landed or the crash and why (what touched the
 * snow first, and when), air time, the centre of mass's height above the table, the landing error
 * (the thesis's landing metric as an RMS angle) and the take-off speed, from the report alone
 * (src/sports/aerials/engine.ts AerialsReport); then the coaching (what to try, and the one change
 * most likely to help as a button).
 */
import type { AerialsReport } from '../../sports/aerials/engine';
import { Coaching } from '../Coaching';
import { fixed, type ResultView } from './resultView';

function ddText(report: AerialsReport): string {
  if (report.dd === null) return report.ddNote ? `– (${report.ddNote})` : '–';
  return report.ddSource === 'fitted rule'
    ? `${report.dd.toFixed(3)} (from the fitted rule)`
    : report.dd.toFixed(3);
}

/** "Landed.", "Crash: back-slap: the trunk touched the snow at 3.21 s" */
const landingText = (report: AerialsReport): string =>
  report.landed ? 'Landed.' : `Crash: ${report.problem ?? report.crash ?? 'not landed'}`;

function AerialsDetails({ report }: { report: AerialsReport }) {
  return (
    <>
      <dl>
        <div>
          <dt>DD</dt>
          <dd data-testid="jump-dd">{ddText(report)}</dd>
        </div>
        <div>
          <dt>air time</dt>
          <dd>{fixed(report.airTime, 2, 's')}</dd>
        </div>
        <div>
          <dt>height above the table</dt>
          <dd>{fixed(report.heightAboveTable, 2, 'm')}</dd>
        </div>
        <div>
          <dt>landing error</dt>
          <dd>{report.landingErrorDeg === null ? '–' : `${report.landingErrorDeg.toFixed(1)}° RMS`}</dd>
        </div>
        <div>
          <dt>take-off speed</dt>
          <dd>{fixed(report.takeoffSpeedKmh, 1, 'km/h')}</dd>
        </div>
      </dl>
      <p
        className={`verdict ${report.landed ? 'verdict-good' : 'verdict-bad'}`}
        data-testid="landing-verdict"
        data-landed={report.landed}
        data-crash={report.crash ?? 'none'}
      >
        {landingText(report)}
      </p>
    </>
  );
}

export const AERIALS_RESULT: ResultView<AerialsReport> = {
  valid: (report) => report.landed,
  title: (report) => report.name,
  Details: AerialsDetails,
  // the crash is told in the verdict line; a jump that never took off has only its problem
  faults: (report) =>
    report.problem && report.problemKind !== 'crash' ? [{ key: 'problem', words: report.problem }] : [],
  // what an aerials coach says of it (src/sports/aerials/coaching.ts), and the change most likely to help
  Advice: Coaching,
  outcome: (report) =>
    `${report.code ?? 'no jump code'}, ${report.landed ? 'landed' : (report.crash ?? 'not landed')}` +
    (report.landingErrorDeg === null ? '' : `, landing error ${report.landingErrorDeg.toFixed(1)}° RMS`),
};
