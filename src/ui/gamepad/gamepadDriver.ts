/**
 * The gamepad in the app: polls the browser's Gamepad API once an animation frame (the API has no
 * events for buttons), turns each poll into commands (gamepadMapping.ts) and applies them as the
 * pointer and keyboard would: a press goes where a click on the pad goes (online now, offline at
 * the cursor), the speed and play/pause where the time controls' buttons go. The first connected
 * gamepad is used; the gamepad store says which, and what each face button presses.
 */
import { sportOf } from '../../sports';
import { SPEEDS, type PadPoint } from '../../state/sessionStore';
import { gamepadStore, type GamepadStore } from '../../state/gamepadStore';
import { padPreviewed } from '../../state/sessionUpdates';
import type { OnlineSessionDriver } from '../onlineSession';
import type { OfflineRefiner } from '../offlineRefiner';
import { paletteAvailability } from '../padAvailability';
import { PAD_CENTRE } from '../padMath';
import { pressPad } from '../padPress';
import {
  GamepadMapping,
  faceAssignments,
  faceGlyphs,
  keptFocus,
  type GamepadReading,
} from './gamepadMapping';

/** s: the longest poll interval counted for the stick (after a hidden tab) */
const MAX_DT = 0.1;

const sameGlyphs = (a: Readonly<Record<string, string>>, b: Readonly<Record<string, string>>) => {
  const ka = Object.keys(a);
  return ka.length === Object.keys(b).length && ka.every((k) => a[k] === b[k]);
};

export class GamepadDriver {
  private readonly mapping = new GamepadMapping<string>();
  /** the pads in palette order: the sport's actions on screen */
  private get order(): readonly string[] {
    return sportOf(this.driver.store.getState().setting.sport).actions.map((a) => a.id);
  }
  private frame = 0;
  private last = 0;

  constructor(
    private readonly driver: OnlineSessionDriver,
    private readonly refiner: OfflineRefiner,
    readonly store: GamepadStore = gamepadStore,
    private readonly gamepads: () => readonly (GamepadReading | null)[] = () =>
      typeof navigator.getGamepads === 'function' ? navigator.getGamepads() : [],
  ) {}

  start(): void {
    const loop = (now: number) => {
      this.frame = requestAnimationFrame(loop);
      this.poll(now);
    };
    this.frame = requestAnimationFrame(loop);
  }

  stop(): void {
    cancelAnimationFrame(this.frame);
  }

  /** One poll at `now` (ms): exposed for tests that drive time themselves. */
  poll(now: number): void {
    const dt = this.last ? Math.min(MAX_DT, (now - this.last) / 1000) : 0;
    this.last = now;
    const pad = [...this.gamepads()].find(
      (p): p is GamepadReading => !!p && (p as Gamepad).connected !== false,
    );
    const state = this.store.getState();
    if (!pad) {
      if (state.connected !== null) this.store.setState({ connected: null, glyphs: {} });
      return;
    }
    if (state.connected !== pad.id) this.store.setState({ connected: pad.id, hintDismissed: false });
    const session = this.driver.store.getState();
    const sport = sportOf(session.setting.sport);
    const available = paletteAvailability(sport, session, this.refiner.store.getState().active);
    const pressable = this.order.filter((a) => available[a] === null);
    const pointOf = (a: string): PadPoint =>
      this.store.getState().points[a] ?? session.lastPressed[a] ?? PAD_CENTRE;
    for (const c of this.mapping.poll(pad, this.order, pressable, state.focus as string | null, pointOf, dt))
      this.apply(c);
    const focus = keptFocus(this.order, pressable, this.store.getState().focus as string | null);
    const glyph = faceGlyphs(pad.id);
    const glyphs = Object.fromEntries([...faceAssignments(pressable, focus)].map(([a, b]) => [a, glyph[b]]));
    if (!sameGlyphs(glyphs, this.store.getState().glyphs)) this.store.setState({ glyphs });
  }

  private apply(c: ReturnType<GamepadMapping<string>['poll']>[number]): void {
    const { driver, refiner } = this;
    switch (c.type) {
      case 'focus': {
        // the pad shows the point a face button would press it at from the moment it has the focus
        const point =
          this.store.getState().points[c.action] ??
          driver.store.getState().lastPressed[c.action] ??
          PAD_CENTRE;
        this.store.setState((s) => ({ focus: c.action, points: { ...s.points, [c.action]: point } }));
        driver.store.setState(padPreviewed(c.action, point));
        return;
      }
      case 'move':
        this.store.setState((s) => ({ points: { ...s.points, [c.action]: c.point } }));
        driver.store.setState(padPreviewed(c.action, c.point));
        return;
      case 'press':
        void pressPad(driver, refiner, c.action, c.point);
        return;
      case 'speed': {
        // the time controls' speeds run fast to slow: a step up is towards the start
        const i = SPEEDS.indexOf(driver.store.getState().speed);
        const next = SPEEDS[Math.min(SPEEDS.length - 1, Math.max(0, i - c.step))];
        if (next !== undefined) driver.setSpeed(next);
        return;
      }
      case 'togglePlay':
        if (refiner.store.getState().active) refiner.togglePlay();
        else driver.togglePlay();
        return;
    }
  }
}
