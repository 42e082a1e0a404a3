/** The motion files shipped for demo links and the gallery: every JSON file there but the gallery's manifest. */
import { readdirSync } from 'node:fs';
import { manifestFile } from '../../src/cli/galleryBuild';
import { sportOf } from '../../src/sports';

const GALLERY_DIR = sportOf('diving').gallery.dir;
const MANIFEST_FILE = manifestFile('diving');

export const SHIPPED_MOTION_DIR = GALLERY_DIR;
export const shippedMotionFiles = (): string[] =>
  readdirSync(GALLERY_DIR).filter((f) => f.endsWith('.json') && `${GALLERY_DIR}/${f}` !== MANIFEST_FILE);
