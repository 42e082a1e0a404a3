/**
 * The skier's links the seam names (src/sports/sport.ts Landmarks) and the dofs its balance drives,
 * in one place, as diving's landmarks.ts: the simulation, the recognizer and the definition read
 * them from here.
 */
import type { BalanceDofs } from '../../sim/control/balance';
import type { Landmarks } from '../sport';
import { BOOT_CENTER, SKI_BASE } from './skier';

/** The skis carry the skier: each is its welded lower leg, boot and ski (skier.ts). */
export const SKIER_LANDMARKS: Landmarks = { root: 'pelvis', head: 'head', supports: ['skiL', 'skiR'] };

/**
 * The ankles are fixed in the boots, so the lean is the hips' (balance.ts hipLean), measured over
 * the middle of the boots on the skis' running surface, perpendicular to the skis; the lateral
 * balance is the hips' roll, as the diver's (thesis 4.2.2).
 */
export const SKIER_BALANCE: BalanceDofs = {
  anklesPitch: null,
  hipsPitch: ['hipL.x', 'hipR.x'],
  hipsRoll: ['hipL.z', 'hipR.z'],
  feet: ['skiL', 'skiR'],
  supportPoint: [BOOT_CENTER[0], SKI_BASE, BOOT_CENTER[2]],
  upright: 'supports',
};
