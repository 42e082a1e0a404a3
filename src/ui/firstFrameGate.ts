/**
 * Keeps the 3D canvas hidden until the GPU has finished drawing its first frame. A software
 * renderer (SwiftShader: headless browsers, blocklisted GPUs) compiles its drawing routines while
 * it draws that frame, for seconds; a visible canvas makes the page wait for it to be composited,
 * a hidden one lets the page answer presses meanwhile. A WebGL2 fence says when the frame is done;
 * on a GPU that is the next animation frame.
 */

/** ms: show the canvas after this long even if the fence never says so */
const MAX_WAIT = 20_000;

export class FirstFrameGate {
  open = false;
  private sync: WebGLSync | null = null;
  private drawnAt = 0;

  constructor(
    private readonly gl: WebGLRenderingContext | WebGL2RenderingContext,
    private readonly canvas: HTMLCanvasElement,
  ) {
    canvas.style.visibility = 'hidden';
  }

  /** The first frame has been drawn (its commands are queued) at `now` (ms). */
  drawn(now: number): void {
    if (this.open || this.sync) return;
    this.drawnAt = now;
    const gl = this.gl;
    if (!('fenceSync' in gl)) return this.show();
    this.sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl.flush();
    if (!this.sync) this.show();
  }

  /** Whether the first frame was drawn and is done; opens the gate (shows the canvas) when it is. */
  poll(now: number): boolean {
    if (this.open) return true;
    const gl = this.gl as WebGL2RenderingContext;
    if (!this.sync) return false;
    if (gl.getSyncParameter(this.sync, gl.SYNC_STATUS) === gl.SIGNALED || now - this.drawnAt > MAX_WAIT) {
      gl.deleteSync(this.sync);
      this.sync = null;
      this.show();
    }
    return this.open;
  }

  /** Whether the first frame has been drawn (done or not). */
  get waiting(): boolean {
    return this.sync !== null;
  }

  private show(): void {
    this.open = true;
    this.canvas.style.visibility = '';
  }
}
