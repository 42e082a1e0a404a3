/** Motions the browser tests open, read from the gallery's files (public/motions/diving/). */
import { readFileSync } from 'node:fs';
import { motionOfSport, parseMotionJson, type MotionDocument } from '../../src/motion/document';
import type { MotionEventData } from '../../src/worker/protocol';

/** A gallery motion by its file name ("101b.json"). */
export const galleryDive = (file: string): MotionDocument =>
  motionOfSport(parseMotionJson(readFileSync(`public/motions/diving/${file}`, 'utf8')), 'diving');

/** 101B's events (forward dive pike, 5 m) */
export const DIVE_101B: MotionEventData[] = galleryDive('101b.json').events.map((e) => ({ ...e }));
