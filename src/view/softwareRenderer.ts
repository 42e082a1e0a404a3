/**
 * Whether WebGL is drawn by a software renderer (SwiftShader, llvmpipe, Microsoft's Basic Render
 * Driver: headless browsers, machines without a GPU, blocklisted drivers). On one the sky's
 * prefiltered environment map is not worth its cost: three's PMREM shaders (a 256-sample GGX
 * loop) took 5.5 of the 7.6 s to the first frame in headless Chromium on a 2-core machine
 * (measured: 7.6 s with it, 2.1 s without), while the view stays lit by the hemisphere light.
 */

/** renderer strings of the software rasterizers (lower case) */
const SOFTWARE_RENDERERS = ['swiftshader', 'llvmpipe', 'softpipe', 'software', 'basic render driver'];

/** Whether the renderer string names a software rasterizer. */
export function isSoftwareRendererName(renderer: string): boolean {
  const name = renderer.toLowerCase();
  return SOFTWARE_RENDERERS.some((s) => name.includes(s));
}

/** The unmasked renderer string where the browser gives it, else the masked one. */
export function rendererName(gl: WebGLRenderingContext | WebGL2RenderingContext): string {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name: unknown = gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER);
  return typeof name === 'string' ? name : '';
}
