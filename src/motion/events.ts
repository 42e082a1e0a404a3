/**
 * The events of a motion (which action buttons the user pressed, where and when) and their valibot
 * schema, the same in every document version so far: at most MAX_MOTION_EVENTS, in time order,
 * starting with the diver standing at t = 0.
 */
import * as v from 'valibot';
import { DIVING_ACTION_IDS, type DivingActionId } from '../sports/diving/actionIds';
import { describeValue } from './error';
import { MAX_MOTION_EVENTS, MAX_MOTION_SECONDS } from './limits';
import { got, numberIn, record } from './schema';

/** Actions a motion may (and must) start with: the diver standing on the platform at t = 0. */
export const START_ACTION_IDS = [
  'stand-forward',
  'stand-backward',
] as const satisfies readonly DivingActionId[];

/** One press of an action button. */
export interface MotionEvent {
  /** simulated seconds from the start of the motion, 0..MAX_MOTION_SECONDS */
  readonly t: number;
  readonly action: DivingActionId;
  /** where in the action's 2D button the user pressed, each 0..1 */
  readonly x: number;
  readonly y: number;
}

/** Where a rawCheck issue lies inside the events array: events[index].key. */
function eventPath(
  events: readonly Record<string, unknown>[],
  index: number,
  key: string,
): [v.IssuePathItem, v.IssuePathItem] {
  const event = events[index];
  return [
    { type: 'array', origin: 'value', input: events, key: index, value: event },
    { type: 'object', origin: 'value', input: event, key, value: event[key] },
  ];
}

/**
 * The events array of one sport: bounded, each event one of its actions with a point in [0,1]^2,
 * starting with one of its start actions at t = 0, in time order. `sport` and `athlete` name them
 * in the messages ("is not a diving action", "the diver's start").
 */
export function eventsSchemaFor<const Ids extends readonly string[]>(
  actionIds: Ids,
  startIds: readonly Ids[number][],
  sport: string,
  athlete: string,
) {
  // "a diving action", "an aerials action"
  const article = /^[aeiou]/i.test(sport) ? 'an' : 'a';
  const EventSchema = record(
    {
      t: numberIn(0, MAX_MOTION_SECONDS, 'a number of seconds'),
      action: v.picklist(
        actionIds,
        (issue) => `${describeValue(issue.input)} is not ${article} ${sport} action`,
      ),
      x: numberIn(0, 1, 'a number'),
      y: numberIn(0, 1, 'a number'),
    },
    'an event',
  );
  const STARTS = `"${startIds.join('" or "')}"`;
  return v.pipe(
    // Array and length first, so a huge array is rejected before any of its items is looked at.
    v.custom<unknown[]>(Array.isArray, (issue) => `must be an array ${got(issue)}`),
    v.maxLength(
      MAX_MOTION_EVENTS,
      (issue) => `has ${issue.input.length} entries, more than the ${MAX_MOTION_EVENTS} allowed`,
    ),
    v.array(EventSchema),
    v.rawCheck<v.InferOutput<typeof EventSchema>[]>(({ dataset, addIssue }) => {
      if (!dataset.typed) return;
      const events = dataset.value;
      if (events.length === 0) {
        addIssue({ message: `must start with ${STARTS} at t = 0, the ${athlete}'s start (got no events)` });
        return;
      }
      const first = events[0];
      if (!(startIds as readonly string[]).includes(first.action)) {
        addIssue({
          message: `must be ${STARTS}, the ${athlete}'s start (got "${first.action}")`,
          path: eventPath(events, 0, 'action'),
        });
        return;
      }
      if (first.t !== 0) {
        addIssue({
          message: `must be 0, the ${athlete}'s start (got ${first.t})`,
          path: eventPath(events, 0, 't'),
        });
        return;
      }
      const i = events.findIndex((event, j) => j > 0 && event.t < events[j - 1].t);
      if (i > 0) {
        addIssue({
          message: `${events[i].t} is earlier than events[${i - 1}].t ${events[i - 1].t} (events must be in time order)`,
          path: eventPath(events, i, 't'),
        });
      }
    }),
  );
}

/** The diving events of versions 1 and 2 (frozen: those versions are diving only). */
export const EventsSchema = eventsSchemaFor(DIVING_ACTION_IDS, START_ACTION_IDS, 'diving', 'diver');
