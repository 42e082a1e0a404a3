/**
 * The 3D view's public surface: the scene (createSportScene), frame interpolation for the render
 * loop (FrameBuffer, PlaybackClock, interpolateFrames) and the palettes.
 */
export { createSportScene, type CameraPreset, type SportScene, type SportSceneOptions } from './scene';
export { FrameBuffer, interpolateFrames, slerpQuaternion } from './interpolate';
export { PlaybackClock } from './playbackClock';
export { CAMERA_PRESETS } from './cameraFraming';
export type { ImpactSurface } from './venues/venue';
export { venueOf } from './venues';
export { HIGH_CONTRAST_PALETTE, PALETTE, linkColor, type Palette } from './colors';
