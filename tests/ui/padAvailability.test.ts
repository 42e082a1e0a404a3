/** The allowed-transition rules as the palette shows them: which pads are enabled, and why not. */
import { describe, expect, it } from 'vitest';
import { padAvailability } from '../../src/ui/padAvailability';
import { DIVING_ACTION_IDS, type DivingActionId } from '../../src/sports/diving/actionIds';

const enabled = (a: Record<DivingActionId, string | null>) =>
  DIVING_ACTION_IDS.filter((id) => a[id] === null);
const AERIALS_AND_EXTENSIONS = ['pike', 'open-pike', 'tuck', 'twist', 'lateral-extend', 'straight-extend'];

describe('padAvailability', () => {
  it('a diver standing ready takes only the stands: a dive starts with a stand', () => {
    const a = padAvailability('ready', 'stand-forward', 'forward');
    expect(enabled(a)).toEqual(['stand-forward', 'stand-backward']);
    expect(a.pike).toMatch(/starts with a stand/);
  });

  it('after a stand: the same stand again or a crouch; the diver cannot turn round', () => {
    const a = padAvailability('running', 'stand-forward', 'forward');
    expect(enabled(a)).toEqual(['stand-forward', 'crouch-arms-up', 'crouch-arms-down']);
    expect(a['stand-backward']).toMatch(/cannot turn round/);
    expect(a['takeoff-forward']).toMatch(/cannot follow "stand forward"/);
    const back = padAvailability('paused', 'stand-backward', 'backward');
    expect(back['stand-forward']).toMatch(/faces the platform and cannot turn round/);
  });

  it('after a crouch: a crouch, a stand or a takeoff', () => {
    expect(enabled(padAvailability('running', 'crouch-arms-up', 'forward'))).toEqual([
      'stand-forward',
      'crouch-arms-up',
      'crouch-arms-down',
      'takeoff-forward',
      'takeoff-backward',
    ]);
  });

  it('in the air: any aerial position or extension, never back to the platform', () => {
    for (const current of ['takeoff-backward', 'tuck', 'straight-extend'] as const) {
      const a = padAvailability('running', current, 'backward');
      expect(enabled(a)).toEqual(AERIALS_AND_EXTENSIONS);
      expect(a['crouch-arms-down']).toMatch(/cannot follow/);
    }
  });

  it('nothing while the session starts or after the dive, with the reason', () => {
    const loading = padAvailability('loading', null, null);
    expect(enabled(loading)).toEqual([]);
    expect(loading['stand-forward']).toMatch(/starting/);
    const over = padAvailability('finished', 'straight-extend', 'forward');
    expect(enabled(over)).toEqual([]);
    expect(over.pike).toMatch(/over.*restart/);
  });
});
