import { describe, expect, it } from 'vitest';
import { isSoftwareRendererName } from '../../src/view/softwareRenderer';

describe('software renderer detection', () => {
  it('knows the software rasterizers by the names browsers report', () => {
    for (const name of [
      'ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)',
      'llvmpipe (LLVM 15.0.6, 256 bits)',
      'ANGLE (Microsoft, Microsoft Basic Render Driver Direct3D11 vs_5_0 ps_5_0, D3D11)',
      'Google SwiftShader',
    ])
      expect(isSoftwareRendererName(name), name).toBe(true);
  });
  it('takes GPUs for GPUs', () => {
    for (const name of [
      'ANGLE (NVIDIA, NVIDIA GeForce RTX 3060 Direct3D11 vs_5_0 ps_5_0, D3D11)',
      'Apple M2',
      'Mali-G78',
      'ANGLE (Intel, Mesa Intel(R) UHD Graphics 620 (KBL GT2), OpenGL 4.6)',
      'WebKit WebGL',
    ])
      expect(isSoftwareRendererName(name), name).toBe(false);
  });
});
