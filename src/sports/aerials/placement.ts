/**
 * Stands the skier on a surface: a pose's joint angles, the skis flat on a plane through a point,
 * the middle of the boots over that point (the start of an in-run, a test's flat or inclined
 * ground). The pose fixes each body relative to the pelvis; the pelvis's orientation is chosen so
 * the skis' table frame is the surface's (their forward axis down its fall line when the surface's
 * frame says so), then the whole body is moved so the skis' running surface lies on the plane.
 */
import { Quaternion, Vec3 } from 'cannon-es';
import { placeCharacter, tableOrientation, type Character, type PoseAngles } from '../../sim/character/build';
import { BOOT_CENTER, SKI_BASE } from './skier';

/** m: the skis' running surface is put this far above the plane, so the first step starts touching */
const GAP = 0.0005;

/**
 * Places `character` (the skier) in `angles`. `surface` is the plane's orientation in the world
 * (its y the plane's normal, its z the way the skier faces), `point` a world point on the plane
 * the middle of the boots stands over (m).
 */
export function placeSkier(character: Character, angles: PoseAngles, surface: Quaternion, point: Vec3): void {
  placeCharacter(character, new Vec3(), new Quaternion(), angles);
  const ski = character.linkByName.get('skiL')!;
  // the skis' frame relative to the pelvis, with the pelvis unturned: q_ski = q_rel
  const rel = tableOrientation(ski, new Quaternion());
  const pelvis = surface.mult(rel.conjugate());
  placeCharacter(character, new Vec3(), pelvis, angles);
  // the middle of the boots on the running surface, between the skis (the table's x = 0)
  const onSki = new Vec3(BOOT_CENTER[0] - ski.com[0], SKI_BASE - ski.com[1], BOOT_CENTER[2] - ski.com[2]);
  if (ski.frame) ski.frame.conjugate().vmult(onSki, onSki);
  const left = ski.body.pointToWorldFrame(onSki);
  const right = character.linkByName.get('skiR')!;
  const onRight = new Vec3(
    -BOOT_CENTER[0] - right.com[0],
    SKI_BASE - right.com[1],
    BOOT_CENTER[2] - right.com[2],
  );
  if (right.frame) right.frame.conjugate().vmult(onRight, onRight);
  const mid = left.vadd(right.body.pointToWorldFrame(onRight)).scale(0.5);
  const normal = surface.vmult(new Vec3(0, 1, 0));
  const shift = point.vsub(mid).vadd(normal.scale(GAP));
  for (const link of character.links) link.body.position.vadd(shift, link.body.position);
}
