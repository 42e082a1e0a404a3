/**
 * The drawn half-pipe reaches where its cameras stand: the pipe's snow is drawn on above the
 * physics' top (src/view/venues/halfpipe.ts UPHILL), so the side camera, which stands above the top
 * at the start, looks down a pipe and not at its open end; and a finish area lies below its end.
 */
import { describe, expect, it } from 'vitest';
import { Box3, Vector3, type BufferAttribute, type Mesh } from 'three';
import { HALFPIPE_PIPES } from '../../src/sports/halfpipe';
import { PIPES } from '../../src/sports/halfpipe/pipe';
import { HALFPIPE_VENUE } from '../../src/view/venues/halfpipe';
import { PALETTE } from '../../src/view/colors';
import { CAMERA_FOV } from '../../src/view/cameraFraming';

describe('the half-pipe venue', () => {
  for (const pipe of HALFPIPE_PIPES) {
    it(`draws the ${pipe} pipe under every camera at the start, and on past its end`, () => {
      const env = { pipe } as const;
      const scenery = HALFPIPE_VENUE.createScenery(env, () => undefined);
      scenery.setPalette(PALETTE);
      const [object] = scenery.pieces();
      object.updateMatrixWorld(true);
      // the pipe's own snow, the first strip: its z is m along the pipe (before its inclination)
      const snow = object.children[0].children[0] as Mesh;
      const drawn = new Box3().setFromBufferAttribute(
        snow.geometry.getAttribute('position') as BufferAttribute,
      );
      const f = HALFPIPE_VENUE.framing;
      const rider = f.standingCentre(env);
      for (const [name, framing] of [
        ['side', f.side(env, 16 / 9, CAMERA_FOV, rider)],
        ['front', f.front(env, 16 / 9, CAMERA_FOV, rider)],
        ['follow', f.follow(env, rider)],
      ] as const) {
        const along = snow.worldToLocal(new Vector3(...framing.position)).z;
        expect(along, name).toBeGreaterThan(drawn.min.z);
        expect(along, name).toBeLessThan(drawn.max.z);
      }
      // the side camera stood above the physics' top (0 along), where nothing was drawn
      expect(
        snow.worldToLocal(new Vector3(...f.side(env, 16 / 9, CAMERA_FOV, rider).position)).z,
      ).toBeLessThan(0);
      // below the pipe's end, the finish area
      const ends = object.children[0].children.map((m) =>
        new Box3().setFromBufferAttribute((m as Mesh).geometry.getAttribute('position') as BufferAttribute),
      );
      expect(Math.max(...ends.map((b) => b.max.z))).toBeGreaterThan(PIPES[pipe].length + 50);
      scenery.dispose();
    });
  }
});
