/**
 * A gallery dive's pose strip: its side-view stick figures from takeoff to the first water
 * contact, left to right, drawn from the manifest's points (mm from the centre of mass, y up, the
 * water to the right). The far side's limbs (the right, named ...R) are drawn lighter.
 */
import type { GalleryManifest, GalleryPose } from './galleryManifest';

/** mm of the strip per pose: room for a straight body (up to 1.1 m each side of the centre of mass) */
const CELL = 2200;
/** mm left round the farthest point, so a ski's tip does not touch the next pose */
const MARGIN = 100;

/**
 * mm per pose for a whole gallery: a straight body's room, or more where a figure reaches further
 * (a skier's skis); one size for every row, so the rows compare at one scale.
 */
export function stripCell(poses: readonly GalleryPose[]): number {
  let reach = 0;
  for (const pose of poses)
    for (const [z, y] of pose.points) reach = Math.max(reach, Math.abs(z), Math.abs(y));
  return Math.max(CELL, 2 * reach + MARGIN);
}

export function PoseStrip({
  figure,
  poses,
  label,
  cell = CELL,
}: {
  figure: GalleryManifest['figure'];
  poses: readonly GalleryPose[];
  label: string;
  /** mm per pose (stripCell) */
  cell?: number;
}) {
  const far = (i: number) => figure.points[i].endsWith('R');
  return (
    <svg
      className="pose-strip"
      viewBox={`0 0 ${cell * poses.length} ${cell}`}
      role="img"
      aria-label={label}
      data-poses={poses.length}
    >
      {poses.map((pose, k) => {
        const [hx, hy] = pose.points[figure.head];
        return (
          <g key={k} transform={`translate(${cell * (k + 0.5)} ${cell / 2}) scale(1 -1)`}>
            {figure.bones.map(([a, b], i) => (
              <line
                key={i}
                className={far(a) || far(b) ? 'bone bone-far' : 'bone'}
                x1={pose.points[a][0]}
                y1={pose.points[a][1]}
                x2={pose.points[b][0]}
                y2={pose.points[b][1]}
              />
            ))}
            <circle className="bone-head" cx={hx} cy={hy} r={figure.headRadius} />
          </g>
        );
      })}
    </svg>
  );
}
