/**
 * The .glb of a simulated dive, written in Node by the same code as in the browser (three's
 * GLTFExporter; Node lacks only FileReader, given here from Blob), read back with three's
 * GLTFLoader: one animation as long as the recording, whose links are where the recording has
 * them; and, where `blender` (with its numpy) is on the PATH, read by Blender's own importer.
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { AnimationMixer, Vector3 } from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { GLB_CLIP_NAME, motionGlb } from '../../src/view/export/glb';
import { createTower } from '../../src/view/venues/diving/tower';
import { createPool } from '../../src/view/venues/diving/pool';
import { recordedLength } from '../../src/export/recording';
import { STATE_STRIDE } from '../../src/sim/recording';
import { shippedRecording } from './recordings';

if (typeof globalThis.FileReader === 'undefined') {
  // what GLTFExporter uses of FileReader: readAsArrayBuffer and onloadend
  globalThis.FileReader = class {
    result: ArrayBuffer | null = null;
    onloadend: (() => void) | null = null;
    readAsArrayBuffer(blob: Blob) {
      void blob.arrayBuffer().then((b) => {
        this.result = b;
        this.onloadend?.();
      });
    }
  } as unknown as typeof FileReader;
}

const blenderReady =
  spawnSync('blender', ['-b', '--factory-startup', '--python-expr', 'import numpy'], { encoding: 'utf8' })
    .status === 0;

describe('glTF export', () => {
  const rec = shippedRecording('101b');
  let bytes: ArrayBuffer;
  let gltf: GLTF;
  beforeAll(async () => {
    bytes = await motionGlb(rec, [createTower(5).object, createPool().object]);
    gltf = await new GLTFLoader().parseAsync(bytes, '');
  });

  it('loads back with one animation as long as the recording, a node per link and the venue', () => {
    expect(gltf.animations).toHaveLength(1);
    expect(gltf.animations[0].name).toBe(GLB_CLIP_NAME);
    expect(gltf.animations[0].duration).toBeCloseTo(recordedLength(rec), 5);
    for (const b of rec.bodies) expect(gltf.scene.getObjectByName(b.name), b.name).toBeDefined();
    expect(gltf.scene.getObjectByName('tower')).toBeDefined();
    expect(gltf.scene.getObjectByName('pool')).toBeDefined();
    console.log(`glb of 101B: ${bytes.byteLength} bytes`);
  });

  it('moves every link as the recording did, frame by frame', () => {
    const mixer = new AnimationMixer(gltf.scene);
    mixer.clipAction(gltf.animations[0]).play();
    const p = new Vector3();
    let worst = 0;
    for (let k = 0; k < rec.frameCount; k += 17) {
      mixer.setTime(k * rec.frameInterval);
      gltf.scene.updateMatrixWorld(true);
      rec.bodies.forEach((body, b) => {
        gltf.scene.getObjectByName(body.name)!.getWorldPosition(p);
        const o = (k * rec.bodies.length + b) * STATE_STRIDE;
        worst = Math.max(
          worst,
          Math.hypot(p.x - rec.states[o], p.y - rec.states[o + 1], p.z - rec.states[o + 2]),
        );
      });
    }
    // single precision, as glTF stores it
    expect(worst).toBeLessThan(1e-5);
  });

  it.skipIf(!blenderReady)(
    'Blender imports it: the links animated over the recording, where the recording has them',
    () => {
      const dir = mkdtempSync(join(tmpdir(), 'ap-glb-'));
      try {
        const file = join(dir, '101b.glb');
        writeFileSync(file, Buffer.from(bytes));
        const t = 1;
        const output = execFileSync(
          'blender',
          [
            '-b',
            '--factory-startup',
            '--python',
            'scripts/blender/glbAnimation.py',
            '--',
            file,
            String(t),
            'pelvis',
            'head',
          ],
          { encoding: 'utf8', timeout: 120_000 },
        );
        const line = output.split('\n').find((l) => l.startsWith('GLB-ANIMATION '));
        expect(line, output.slice(-2000)).toBeDefined();
        const result = JSON.parse(line!.slice('GLB-ANIMATION '.length)) as {
          objects: string[];
          fps: number;
          actions: Record<string, [number, number]>;
          positions: Record<string, [number, number, number]>;
        };
        for (const b of rec.bodies) expect(result.objects).toContain(b.name);
        // Blender keeps an action per animated object, each over the whole recording
        const ranges = Object.values(result.actions);
        expect(ranges.length).toBe(rec.bodies.length);
        for (const [, end] of ranges) expect(end / result.fps).toBeCloseTo(recordedLength(rec), 2);
        // at a whole frame of Blender's, the pelvis where the recording has it (its frames are 8 ms apart)
        const frame = Math.round(t * result.fps) / result.fps;
        const k = Math.round(frame / rec.frameInterval);
        const names = rec.bodies.map((b) => b.name);
        const o = (k * rec.bodies.length + names.indexOf('pelvis')) * STATE_STRIDE;
        const expected = [rec.states[o], rec.states[o + 1], rec.states[o + 2]];
        const got = result.positions.pelvis;
        const off = Math.hypot(...got.map((c, i) => c - expected[i]));
        console.log(
          `Blender: the pelvis at ${frame} s within ${(off * 1000).toFixed(3)} mm of the recording`,
        );
        expect(off).toBeLessThan(1e-3);
      } finally {
        rmSync(dir, { recursive: true, force: true });
      }
    },
  );
});
