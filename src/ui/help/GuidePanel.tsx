/**
 * The guided first motion's panel over the view, in the words of the sport on screen: the offer
 * on a first visit, then the stage to press (its number, the pad's name and why), what is
 * happening while the clock runs, and at the end the result card explained. Skip or Done ends it
 * and is remembered.
 */
import { actionOf, sportOf } from '../../sports';
import { useSession } from '../driverContext';
import { useGuide, useGuideState } from './guideContext';

export function GuidePanel() {
  const guide = useGuide();
  const step = useGuideState((s) => s.step);
  const sport = useSession((s) => s.setting.sport);
  if (!step) return null;
  const { words, presets } = sportOf(sport);
  const motion = words.motion;
  const name = `guided first ${motion}`;
  const skip = (
    <button type="button" onClick={() => guide.end('skipped')}>
      Skip the guide
    </button>
  );
  if (step.kind === 'offer')
    return (
      <section className="guide-panel" aria-label={name} data-guide="offer">
        <p>
          <strong>New here?</strong> Make your first {motion} in a few minutes: the guide shows which pad to
          press and when, {presets.guidedNote}.
        </p>
        <button type="button" className="primary" onClick={() => void guide.begin()}>
          Guide my first {motion}
        </button>{' '}
        <button type="button" onClick={() => guide.end('skipped')}>
          Not now
        </button>
      </section>
    );
  if (step.kind === 'press') {
    const label = actionOf(sport, step.action)?.label ?? step.action;
    return (
      <section className="guide-panel" aria-label={name} data-guide="press" aria-live="polite">
        <p className="guide-stage">
          Step {step.index + 1} of {step.of}: press <strong data-testid="guide-pad">{label}</strong> at the
          highlighted mark
          {step.index > 0 ? ` (the clock is stopped at ${step.at.toFixed(2)} s, the moment to press it)` : ''}
          .
        </p>
        <p>{step.say}</p>
        {step.other && <p className="guide-other">That was another pad: the guide waits for {label}.</p>}
        <p className="muted">
          For this first {motion} the guide presses at the mark wherever on the pad you press.
        </p>
        {skip}
      </section>
    );
  }
  if (step.kind === 'watch')
    return (
      <section className="guide-panel" aria-label={name} data-guide="watch" aria-live="polite">
        <p>{step.say}</p>
        {skip}
      </section>
    );
  if (step.kind === 'problem')
    return (
      <section className="guide-panel" aria-label={name} data-guide="problem" role="alert">
        <p>{step.say}</p>
        <button type="button" onClick={() => void guide.begin()}>
          Start the guided {motion} again
        </button>{' '}
        {skip}
      </section>
    );
  return (
    <section className="guide-panel guide-result" aria-label={name} data-guide="result">
      <h2>Your {motion}, explained</h2>
      <ul data-testid="guide-result">
        {step.lines.map((l) => (
          <li key={l}>{l}</li>
        ))}
      </ul>
      <button type="button" className="primary" onClick={() => guide.end('done')}>
        Done
      </button>
    </section>
  );
}
