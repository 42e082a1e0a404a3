/**
 * The result card at the end of a dive: the recognized dive number and name, DD, entry angle,
 * flight time, and in words what went wrong on a bad entry; while a motion is refined, the
 * previous take's outcome beside this one (TakeComparison). It folds to its title line, so the
 * entry it reports can be watched again without the card over it.
 */
import { useState } from 'react';
import { useDriver, useSession } from './driverContext';
import { entryFaults } from './entryVerdict';
import { TakeComparison } from './TakeComparison';

const fixed = (v: number | null, digits: number, unit: string) =>
  v === null ? '–' : `${v.toFixed(digits)} ${unit}`;

export function ResultCard() {
  const driver = useDriver();
  const { report, entryPose, facing } = useSession((s) => ({
    report: s.report,
    entryPose: s.entryPose,
    facing: s.facing,
  }));
  const [folded, setFolded] = useState(false);
  if (!report) return null;
  const faults = entryFaults(report, entryPose, facing);
  const clean = report.valid && faults.length === 0;
  return (
    <section className="result-card" aria-label="result" data-valid={report.valid} data-folded={folded}>
      <h2>
        <span className="dive-code" data-testid="dive-code">
          {report.code ?? 'no dive number'}
        </span>{' '}
        <span className="dive-name">{report.name}</span>
        <button
          type="button"
          className="fold"
          aria-expanded={!folded}
          aria-controls="result-details"
          title={folded ? 'Show the result' : 'Fold the result to its title'}
          onClick={() => setFolded(!folded)}
        >
          {folded ? 'Show' : 'Fold'}
        </button>
      </h2>
      <div id="result-details" hidden={folded}>
        <dl>
          <div>
            <dt>DD</dt>
            <dd>{report.dd === null ? '–' : report.dd.toFixed(1)}</dd>
          </div>
          <div>
            <dt>entry angle</dt>
            <dd>{report.entryAngle === null ? '–' : `${Math.round(report.entryAngle)}°`}</dd>
          </div>
          <div>
            <dt>flight time</dt>
            <dd>{fixed(report.flightTime, 2, 's')}</dd>
          </div>
          <div>
            <dt>peak COM height</dt>
            <dd>{fixed(report.maxHeight, 2, 'm')}</dd>
          </div>
        </dl>
        {clean ? (
          <p className="verdict verdict-good">A clean entry.</p>
        ) : (
          <ul className="verdict verdict-bad" aria-label="what went wrong">
            {faults.map((f) => (
              <li key={f.kind} data-fault={f.kind}>
                {f.words}
              </li>
            ))}
            {faults.length === 0 && report.problem && <li>{report.problem}</li>}
          </ul>
        )}
        <TakeComparison />
        <button type="button" className="primary" onClick={() => void driver.restart()}>
          Dive again
        </button>
      </div>
    </section>
  );
}
