/**
 * The documented caps of a motion document, shared by every version's schema. (The caps of the
 * ways a motion travels are with them: MAX_MOTION_LINK_LENGTH and MAX_MOTION_LINK_INFLATED_BYTES in
 * link.ts, MAX_MOTION_FILE_BYTES in file.ts, MAX_RECENT_MOTIONS in library.ts.)
 */

/** Latest event time: simulated seconds from the start of the motion. */
export const MAX_MOTION_SECONDS = 60;
/** Most events one document may hold (more is refused before any event is looked at). */
export const MAX_MOTION_EVENTS = 200;
/** Longest title, in UTF-16 code units (String.length). */
export const MAX_TITLE_LENGTH = 200;
/** Longest author name, in UTF-16 code units. */
export const MAX_AUTHOR_LENGTH = 100;
/** Longest simulator description ("animation-palette 0.1.0 / cannon-es 0.20.0"), in UTF-16 code units. */
export const MAX_SIMULATOR_LENGTH = 100;
/** Longest JSON text parseMotionJson reads, in UTF-16 code units (1 MB of ASCII). */
export const MAX_MOTION_JSON_LENGTH = 1_000_000;
