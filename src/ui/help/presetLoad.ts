/**
 * Fetches a preset ("try this", the guided first motion) of a sport from its definition's preset
 * folder (public/<presets.dir>/NAME.json: presets/diving/, presets/aerials/) and reads it with the
 * preset reader (src/motion/preset.ts): a preset that cannot be read says why, and one whose motion
 * is of another sport than the one it is listed for is refused.
 */
import { parsePresetJson, type MotionPreset } from '../../motion/preset';
import { messageOf } from '../../motion/error';
import { sportOf, type SportId } from '../../sports';
import type { SportPreset } from '../../sports/sport';

/** A preset of a sport, as the guide and the "Try this" menu name it. */
export interface PresetRef {
  readonly sport: SportId;
  readonly name: string;
}

/** A sport's presets, in the order the "Try this" menu lists them. */
export const presetsOf = (sport: SportId): readonly SportPreset[] => sportOf(sport).presets.list;

export const presetUrl = (base: string, { sport, name }: PresetRef): string =>
  `${base}${sportOf(sport).presets.dir}/${name}.json`;

export async function loadPreset(base: string, ref: PresetRef): Promise<MotionPreset> {
  try {
    if (!presetsOf(ref.sport).some((p) => p.name === ref.name))
      throw new Error(`${sportOf(ref.sport).title} has no preset "${ref.name}"`);
    const response = await fetch(presetUrl(base, ref));
    if (!response.ok) throw new Error(`there is no preset "${ref.name}"`);
    const preset = parsePresetJson(await response.text());
    if (preset.motion.sport !== ref.sport)
      throw new Error(`its motion is ${preset.motion.sport}, not ${ref.sport}`);
    return preset;
  } catch (err) {
    throw new Error(`The preset "${ref.name}" cannot be opened: ${messageOf(err)}`);
  }
}
