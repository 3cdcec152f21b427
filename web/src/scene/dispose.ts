/**
 * Releasing a view's GPU side (a figure's `destroy()` and `suspend()`, see figure/contract.ts):
 * every geometry, material and texture of its scene is disposed, then the renderer itself,
 * and its WebGL context is given back to the browser at once (`forceContextLoss`) rather than
 * when the canvas is garbage-collected — Chromium keeps about 16 contexts alive per page.
 */
import type { Material, Object3D, Texture, WebGLRenderer } from 'three';

/** What a renderer still held when it was released (both 0 when nothing leaked). */
export interface GpuMemory {
  geometries: number;
  textures: number;
}

function disposeMaterial(m: Material, renderer?: WebGLRenderer): void {
  for (const v of Object.values(m)) if (isTexture(v)) v.dispose();
  // Textures the renderer itself bound to the material's program: three's shared DFG lookup
  // table of the physically based materials. Disposing it frees this renderer's copy; a live
  // renderer uploads it again when it next draws such a material.
  const uniforms = renderer ? (renderer.properties.get(m) as { uniforms?: Record<string, { value: unknown }> }).uniforms : undefined;
  for (const u of Object.values(uniforms ?? {})) if (isTexture(u?.value)) u.value.dispose();
  m.dispose();
}

const isTexture = (v: unknown): v is Texture => !!v && typeof v === 'object' && (v as Texture).isTexture === true;

/** Disposes the geometries, materials and textures of every object under `root` (with the
 * renderer that drew them: also the textures it bound to their programs). */
export function disposeObjects(root: Object3D, renderer?: WebGLRenderer): void {
  root.traverse((o) => {
    const g = (o as { geometry?: { dispose(): void } }).geometry;
    g?.dispose();
    const m = (o as { material?: Material | Material[] }).material;
    if (m) for (const x of [m].flat()) disposeMaterial(x, renderer);
  });
}

/**
 * Disposes the scene's resources, reads what the renderer still holds, then disposes the
 * renderer, releases its context and removes its canvas.
 */
export function releaseRenderer(renderer: WebGLRenderer, ...scenes: Object3D[]): GpuMemory {
  for (const s of scenes) disposeObjects(s, renderer);
  const left = { geometries: renderer.info.memory.geometries, textures: renderer.info.memory.textures };
  renderer.renderLists.dispose();
  renderer.dispose();
  renderer.forceContextLoss();
  renderer.domElement.remove();
  return left;
}
