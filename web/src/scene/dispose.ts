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

function disposeMaterial(m: Material): void {
  for (const v of Object.values(m)) if (v && typeof v === 'object' && (v as Texture).isTexture) (v as Texture).dispose();
  m.dispose();
}

/** Disposes the geometries, materials and textures of every object under `root`. */
export function disposeObjects(root: Object3D): void {
  root.traverse((o) => {
    const g = (o as { geometry?: { dispose(): void } }).geometry;
    g?.dispose();
    const m = (o as { material?: Material | Material[] }).material;
    if (m) for (const x of [m].flat()) disposeMaterial(x);
  });
}

/**
 * Disposes the scene's resources, reads what the renderer still holds, then disposes the
 * renderer, releases its context and removes its canvas.
 */
export function releaseRenderer(renderer: WebGLRenderer, ...scenes: Object3D[]): GpuMemory {
  for (const s of scenes) disposeObjects(s);
  const left = { geometries: renderer.info.memory.geometries, textures: renderer.info.memory.textures };
  renderer.renderLists.dispose();
  renderer.dispose();
  renderer.forceContextLoss();
  renderer.domElement.remove();
  return left;
}
