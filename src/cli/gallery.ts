/**
 * npm run gallery: simulates every registered sport's gallery motions that have their motion file
 * and writes each sport's manifest into its gallery dir (public/motions/diving/gallery.json,
 * public/motions/aerials/gallery.json), which the app's gallery panel lists for the sport on
 * screen. The slots whose file is not there yet, and each sport's pending codes, are named on stderr.
 */
import { writeFileSync } from 'node:fs';
import { SPORT_IDS, sportOf } from '../sports';
import { galleryBuildOf } from './galleries';
import { buildGallery, manifestFile, manifestText } from './galleryBuild';

for (const sport of SPORT_IDS) {
  const start = performance.now();
  const build = galleryBuildOf(sport);
  const { manifest, missing } = buildGallery(sport, build);
  const file = manifestFile(sport);
  writeFileSync(file, manifestText(sport, manifest));
  for (const e of manifest.entries) {
    const mark = e.bad ? ` (bad ${e.bad})` : e.recognized === e.code ? '' : ' (NOT RECOGNIZED)';
    const recognized = `${e.code} recognized as ${e.recognized ?? 'nothing'}`;
    process.stdout.write(`${sport} ${e.file}: ${recognized}, ${build.summary(e)}${mark}\n`);
  }
  const seconds = ((performance.now() - start) / 1000).toFixed(1);
  const words = sportOf(sport).words.motion;
  process.stdout.write(`${file}: ${manifest.entries.length} ${words}s in ${seconds} s\n`);
  if (missing.length > 0)
    process.stderr.write(`${sport} gallery: no motion file yet for ${missing.join(', ')}\n`);
  const unauthored = sportOf(sport).gallery.pending.filter(
    (code) => !manifest.entries.some((e) => e.code === code && !e.bad),
  );
  if (unauthored.length > 0)
    process.stderr.write(`${sport} gallery: not authored yet: ${unauthored.join(', ')}\n`);
}
