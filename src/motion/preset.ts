/**
 * A preset ("try this"): a motion to make by pressing the pads, with how to make it: the speed to
 * make it at and, for each event, a sentence saying what that stage of the motion does. Each sport
 * lists its own (its definition's `presets`, files in public/presets/<sport>/); the guided first
 * motion is one, so it can be retuned as data. Its motion is a motion document like any other, checked by the same reader (parseMotion, any known
 * version); the rest is checked here. Throws only MotionError.
 *
 *   { "preset": 1, "speed": 0.25, "motion": { ...a motion document... },
 *     "say": ["one sentence per event", ...], "result": "what the result card will show" }
 */
import * as v from 'valibot';
import { MotionError, messageOf } from './error';
import { MAX_MOTION_JSON_LENGTH } from './limits';
import { parseMotion, type MotionDocument } from './document';
import { got, record, runSchema, stringUpTo } from './schema';

/** the playback speeds a preset may ask for (the time controls' own) */
export const PRESET_SPEEDS = [1, 0.5, 0.25, 0.1] as const;
/** characters in one sentence of a preset */
export const MAX_PRESET_SENTENCE = 400;

export interface MotionPreset {
  readonly speed: (typeof PRESET_SPEEDS)[number];
  readonly motion: MotionDocument;
  /** one per event of the motion: what pressing that pad does */
  readonly say: readonly string[];
  /** what to look for on the result card */
  readonly result: string;
}

const PresetSchema = record(
  {
    preset: v.literal(1, (issue) => `must be 1, the preset format's version ${got(issue)}`),
    speed: v.picklist(PRESET_SPEEDS, (issue) => `must be one of ${PRESET_SPEEDS.join(', ')} ${got(issue)}`),
    motion: v.unknown(),
    say: v.array(stringUpTo(MAX_PRESET_SENTENCE), (issue) => `must be a list of sentences ${got(issue)}`),
    result: stringUpTo(MAX_PRESET_SENTENCE),
  },
  'a preset',
);

/** A preset from its parsed JSON: the motion as any motion is read, one sentence per event. */
export function parsePreset(input: unknown): MotionPreset {
  const { speed, motion, say, result } = runSchema(PresetSchema, input);
  const doc = parseMotion(motion);
  if (say.length !== doc.events.length)
    throw new MotionError(
      `say must have one sentence per event: ${doc.events.length} events, ${say.length} sentences`,
    );
  return { speed, motion: doc, say, result };
}

/** A preset from JSON text, at most as long as a motion's may be. */
export function parsePresetJson(text: string): MotionPreset {
  if (text.length > MAX_MOTION_JSON_LENGTH)
    throw new MotionError(
      `the preset is ${text.length} characters long, more than the ${MAX_MOTION_JSON_LENGTH} allowed`,
    );
  let parsed: unknown;
  try {
    parsed = JSON.parse(text);
  } catch (error) {
    throw new MotionError(`not JSON: ${messageOf(error)}`);
  }
  return parsePreset(parsed);
}
