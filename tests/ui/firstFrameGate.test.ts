/** The first-frame gate: the canvas stays hidden until the GPU fence of the first frame signals. */
import { describe, expect, it } from 'vitest';
import { FirstFrameGate } from '../../src/ui/firstFrameGate';

const SIGNALED = 0x9119;
const UNSIGNALED = 0x9118;

function fakeGl(webgl2: boolean) {
  const gl = {
    status: UNSIGNALED,
    fences: 0,
    deleted: 0,
    SYNC_GPU_COMMANDS_COMPLETE: 0x9117,
    SYNC_STATUS: 0x9114,
    SIGNALED,
    flush() {},
    fenceSync() {
      gl.fences++;
      return {} as WebGLSync;
    },
    getSyncParameter() {
      return gl.status;
    },
    deleteSync() {
      gl.deleted++;
    },
  };
  if (!webgl2) return { gl: { flush() {} } as unknown as WebGLRenderingContext, state: gl };
  return { gl: gl as unknown as WebGL2RenderingContext, state: gl };
}

const canvas = () => ({ style: { visibility: '' } }) as unknown as HTMLCanvasElement;

describe('FirstFrameGate', () => {
  it('hides the canvas until the first frame is done on the GPU', () => {
    const { gl, state } = fakeGl(true);
    const c = canvas();
    const gate = new FirstFrameGate(gl, c);
    expect(c.style.visibility).toBe('hidden');
    expect(gate.poll(0)).toBe(false);
    gate.drawn(100);
    gate.drawn(120); // one fence only
    expect(state.fences).toBe(1);
    expect(gate.waiting).toBe(true);
    expect(gate.poll(200)).toBe(false);
    state.status = SIGNALED;
    expect(gate.poll(3000)).toBe(true);
    expect(c.style.visibility).toBe('');
    expect(state.deleted).toBe(1);
    expect(gate.waiting).toBe(false);
  });

  it('gives up waiting after a while, and opens at once without fences (WebGL 1)', () => {
    const { gl } = fakeGl(true);
    const gate = new FirstFrameGate(gl, canvas());
    gate.drawn(0);
    expect(gate.poll(19_000)).toBe(false);
    expect(gate.poll(21_000)).toBe(true);
    const old = new FirstFrameGate(fakeGl(false).gl, canvas());
    old.drawn(0);
    expect(old.open).toBe(true);
  });
});
