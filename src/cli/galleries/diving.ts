/**
 * Diving's part of its gallery's build: the 28 platform dives the thesis authored with its
 * interface and its deliberately bad entry (figure 5.6, an inward 1½ pike extended too early), each
 * with the official name and DD of the number it is meant to be for the file's platform, what was
 * recognized, the entry angle, the rise and the flight time; the diver's stick figure.
 */
import { degreeOfDifficulty, diveName, parseDiveCode } from '../../sports/diving/analysis/diveCatalog';
import type { DivingGalleryEntry } from '../../ui/gallery/sports/diving';
import { HUMAN_FIGURE, round, type SportGalleryBuild } from '../galleryBuild';

export const DIVING_GALLERY_BUILD: SportGalleryBuild<'diving', DivingGalleryEntry> = {
  about:
    "The thesis's platform dives and its deliberately bad entry (figure 5.6), simulated from their motion files; written by npm run gallery",
  figure: {
    points: [
      ...HUMAN_FIGURE.points,
      ['hipL', 'hipL', 'pivot'],
      ['kneeL', 'kneeL', 'pivot'],
      ['ankleL', 'ankleL', 'pivot'],
      ['toeL', 'ankleL', 'end'],
      ['hipR', 'hipR', 'pivot'],
      ['kneeR', 'kneeR', 'pivot'],
      ['ankleR', 'ankleR', 'pivot'],
      ['toeR', 'ankleR', 'end'],
    ],
    bones: [
      ...HUMAN_FIGURE.bones,
      ['waist', 'hipL'],
      ['hipL', 'kneeL'],
      ['kneeL', 'ankleL'],
      ['ankleL', 'toeL'],
      ['waist', 'hipR'],
      ['hipR', 'kneeR'],
      ['kneeR', 'ankleR'],
      ['ankleR', 'toeR'],
    ],
  },
  summary: (d) => {
    const angle = d.entryAngle === null ? 'no entry' : `entry ${d.entryAngle} deg`;
    const bad = d.bad ? `: ${d.bad === 'entry' ? d.verdict : d.takeoff}` : '';
    return angle + bad;
  },
  fields: (slot, doc, report) => {
    const platform = doc.environment.platform;
    const bad = slot.bad as DivingGalleryEntry['bad'];
    return {
      code: slot.code,
      name: diveName(parseDiveCode(slot.code)),
      dd: degreeOfDifficulty(slot.code, platform),
      platform,
      recognized: report.code,
      valid: report.valid,
      entryAngle: round(report.entryAngle, 1),
      entryRms: round(report.entryRmsAngle, 1),
      rise: round(report.takeoff?.rise ?? null, 2),
      flightTime: round(report.flightTime, 3),
      bad,
      // the result card's words for the entry, e.g. "first contact 47° over; ...: flat"
      verdict: bad === 'entry' ? report.entrySummary : null,
      takeoff: report.takeoff?.problem ?? null,
      trajectoryHash: report.trajectoryHash,
    };
  },
};
