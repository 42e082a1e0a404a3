/**
 * The half-pipe on the view's seam (./venue.ts): the pipe's snow drawn from the physics' own section
 * (src/sports/halfpipe/pipe.ts buildPipe: floor, transitions, the vertical at each lip, the decks),
 * extruded down its length (and on above its top, and a finish area below its end, where only the
 * cameras go) and inclined as the physics inclines it, the hillside beyond the decks,
 * a blue line along each lip (the coping riders read), snow spray where the rider comes back into
 * the pipe, and cameras framed for it: from up the pipe along its length, following the rider,
 * and from the left deck across the pipe.
 *
 * Frames: the section's s across (+ the right wall riding down), y up from the floor; the world's
 * x is -s, its z down the pipe's length, the whole turned about x by the inclination (pipeFrame in
 * pipe.ts: the same turn, here by three.js's rotation.x).
 */
import {
  BufferAttribute,
  BufferGeometry,
  DoubleSide,
  Group,
  Mesh,
  MeshStandardMaterial,
  type Material,
} from 'three';
import type { HalfpipeEnvironment, HalfpipePipe } from '../../sports/halfpipe';
import { buildPipe, PIPES, type HalfPipe } from '../../sports/halfpipe/pipe';
import { START_PLACE } from '../../sports/halfpipe/start';
import { fitDistance, type Framing, type Vec3 } from '../cameraFraming';
import type { Palette } from '../colors';
import { SnowSpray } from '../snowSpray';
import { disposeGroup } from './disposeGroup';
import type { SportVenue, VenueGhost, VenueScenery } from './venue';

const DEG = Math.PI / 180;
/** m: the greatest step between samples of an arc of the section */
const ARC_STEP = 0.15;
/** m: the hillside beyond each deck, and how far under the deck it lies */
const HILL_WIDTH = 60;
const HILL_DROP = 0.3;
/**
 * m: the pipe drawn on above its top (the physics' pipe starts at 0 along it, and the rider at
 * START_PLACE's 5 m, going down: no rider reaches above it), where the side camera stands at the
 * start, some 11 m above the top at 16:9 (tests/view/halfpipeVenue.test.ts), and saw the section's
 * open end; and the finish area drawn below its end, where the far end showed as a hole in the snow
 */
const UPHILL = 60;
const RUN_OUT = 100;
/** m: the lip line's width along the wall, and its lift off the snow */
const LIP_LINE = 0.12;
const LINE_LIFT = 0.02;

const PIPE_OF: Readonly<Record<HalfpipePipe, HalfPipe>> = {
  thesis: buildPipe(PIPES.thesis),
  fis22: buildPipe(PIPES.fis22),
};

/** The section as points (s, y) from the left deck's outer edge to the right's, arcs sampled. */
function sectionPoints(pipe: HalfPipe): [number, number][] {
  const out: [number, number][] = [];
  for (const piece of pipe.chain.pieces) {
    if (out.length === 0) out.push([piece.start[0], piece.start[1]]);
    if (piece.curvature !== 0) {
      const [cs, cy] = piece.centre;
      const r = 1 / Math.abs(piece.curvature);
      const a0 = Math.atan2(piece.start[1] - cy, piece.start[0] - cs);
      let a1 = Math.atan2(piece.end[1] - cy, piece.end[0] - cs);
      if (a1 - a0 > Math.PI) a1 -= 2 * Math.PI;
      if (a0 - a1 > Math.PI) a1 += 2 * Math.PI;
      const n = Math.max(1, Math.ceil(piece.length / ARC_STEP));
      for (let i = 1; i < n; i++) {
        const a = a0 + ((a1 - a0) * i) / n;
        out.push([cs + r * Math.cos(a), cy + r * Math.sin(a)]);
      }
    }
    out.push([piece.end[0], piece.end[1]]);
  }
  return out;
}

/**
 * A strip of snow along the pipe's length, m from `from` to `to` along it, through the section
 * points (world x = -s).
 */
function strip(
  points: readonly (readonly [number, number])[],
  [from, to]: readonly [number, number],
  material: Material,
): Mesh {
  const position = new Float32Array(points.length * 2 * 3);
  const index: number[] = [];
  points.forEach(([s, y], i) => {
    position.set([-s, y, from, -s, y, to], i * 6);
    if (i > 0) {
      const a = 2 * (i - 1);
      // anticlockwise seen from above the snow: its face is its top
      index.push(a, a + 2, a + 1, a + 1, a + 2, a + 3);
    }
  });
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(position, 3));
  geometry.setIndex(index);
  geometry.computeVertexNormals();
  const mesh = new Mesh(geometry, material);
  mesh.receiveShadow = true;
  return mesh;
}

function createPipe(initial: HalfpipeEnvironment): VenueScenery<HalfpipeEnvironment> {
  let environment = initial;
  const object = new Group();
  object.name = 'half-pipe';
  let palette: Palette | null = null;
  let drawn: Group | null = null;
  const build = (p: Palette): Group => {
    const pipe = PIPE_OF[environment.pipe];
    const { spec } = pipe;
    // both sides: the near-vertical at each lip is seen from the deck too
    const snow = new MeshStandardMaterial({ color: p.snow, roughness: 0.9, side: DoubleSide });
    const hill = new MeshStandardMaterial({ color: p.snowHill, roughness: 1 });
    const line = new MeshStandardMaterial({ color: p.landingMarking, roughness: 0.9 });
    const points = sectionPoints(pipe);
    const edge = points[points.length - 1][0];
    const deck = pipe.lipHeight - HILL_DROP;
    // drawn from UPHILL above the pipe's top, where the cameras stand at the start, to its end
    const drawn: [number, number] = [-UPHILL, spec.length];
    const group = new Group();
    group.add(
      strip(points, drawn, snow),
      strip(
        [
          [-edge - HILL_WIDTH, deck - HILL_WIDTH * 0.2],
          [-edge, deck],
        ],
        drawn,
        hill,
      ),
      strip(
        [
          [edge, deck],
          [edge + HILL_WIDTH, deck - HILL_WIDTH * 0.2],
        ],
        drawn,
        hill,
      ),
      // the finish area below the pipe's end, level with its floor
      strip(
        [
          [-edge - HILL_WIDTH, 0],
          [edge + HILL_WIDTH, 0],
        ],
        [spec.length, spec.length + RUN_OUT],
        hill,
      ),
      // a line on each deck along the lip
      ...[-1, 1].map((side) =>
        strip(
          [
            [side < 0 ? -pipe.lip - LIP_LINE : pipe.lip, pipe.lipHeight + LINE_LIFT],
            [side < 0 ? -pipe.lip : pipe.lip + LIP_LINE, pipe.lipHeight + LINE_LIFT],
          ],
          drawn,
          line,
        ),
      ),
    );
    group.rotation.x = spec.inclinationDeg * DEG;
    return group;
  };
  const redraw = () => {
    if (drawn) {
      object.remove(drawn);
      disposeGroup(drawn);
    }
    drawn = palette ? build(palette) : null;
    if (drawn) object.add(drawn);
  };
  return {
    pieces: () => [object],
    setEnvironment(next) {
      if (next.pipe === environment.pipe) return;
      environment = next;
      redraw();
    },
    setPalette(p) {
      palette = p;
      redraw();
    },
    dispose() {
      if (drawn) disposeGroup(drawn);
      drawn = null;
    },
  };
}

/** A point of a pipe in the world from m along its length, across (s) and up from its floor. */
function world(pipe: HalfPipe, along: number, across: number, up: number): Vec3 {
  const a = pipe.spec.inclinationDeg * DEG;
  return [-across, up * Math.cos(a) - along * Math.sin(a), up * Math.sin(a) + along * Math.cos(a)];
}

/** m along the pipe's length of a world point (its z and y turned back) */
function alongOf(pipe: HalfPipe, [, y, z]: Vec3): number {
  const a = pipe.spec.inclinationDeg * DEG;
  return z * Math.cos(a) - y * Math.sin(a);
}

/**
 * The lip's level under world z (the plane through both lips): the impact watch sees the rider come
 * back down past it into the pipe, where the spray rises. A pipe's snow is no height over z alone.
 */
const lipLevel = (pipe: HalfPipe) => {
  const a = pipe.spec.inclinationDeg * DEG;
  return (z: number) => pipe.lipHeight / Math.cos(a) - z * Math.tan(a);
};

/** m: the box the side camera frames, the follow camera's offset (left, up, uphill) */
const SIDE_BOX = { halfWidth: 10, halfHeight: 5.5 };
const FOLLOW_OFFSET: Vec3 = [0, 3, -7];

/**
 * The previous take's rider, 1.5 m beside the rider along x: across the pipe on the same floor;
 * a mid blue that reads on white snow (the aerials ghost's).
 */
export const HALFPIPE_GHOST: VenueGhost = { offsetX: -1.5, look: { color: 0x3f6fb5, opacity: 0.45 } };

export const HALFPIPE_VENUE: SportVenue<HalfpipeEnvironment> = {
  id: 'halfpipe',
  createScenery: (environment) => createPipe(environment),
  createImpact: () => new SnowSpray(lipLevel(PIPE_OF.thesis)),
  impactSurface: ({ pipe }) => ({ level: false, heightAt: lipLevel(PIPE_OF[pipe]), clearance: 0.3 }),
  framing: {
    tracking: true,
    // up the pipe along its length, above the floor's centre line, the whole section in view
    side: ({ pipe }, aspect, fov, athlete): Framing => {
      const p = PIPE_OF[pipe];
      const d = fitDistance(SIDE_BOX.halfWidth, SIDE_BOX.halfHeight, fov, aspect);
      const along = alongOf(p, athlete) - d;
      return { position: world(p, along, 0, p.lipHeight * 0.7), target: athlete };
    },
    // from the left deck, 2 m back from its lip at the rider's place along the pipe, looking across
    front: ({ pipe }, _aspect, _fov, athlete): Framing => {
      const p = PIPE_OF[pipe];
      return { position: world(p, alongOf(p, athlete) - 2, -p.lip - 2, p.lipHeight + 1.7), target: athlete };
    },
    follow: (_env, athlete): Framing => ({
      position: [athlete[0] + FOLLOW_OFFSET[0], athlete[1] + FOLLOW_OFFSET[1], athlete[2] + FOLLOW_OFFSET[2]],
      target: athlete,
    }),
    orbitStart: ({ pipe }, aspect, fov) => {
      const p = PIPE_OF[pipe];
      const d = fitDistance(12, 8, fov, aspect);
      return {
        position: world(p, START_PLACE.along - 0.6 * d, -0.5 * d, p.lipHeight + 0.4 * d),
        target: world(p, START_PLACE.along + 3, 0, 1),
      };
    },
    standingCentre: ({ pipe }) => world(PIPE_OF[pipe], START_PLACE.along, START_PLACE.across, 1),
    // the shadows are cast round the floor and walls where the rider rides
    lightHeight: () => 0,
  },
  ghost: HALFPIPE_GHOST,
};
