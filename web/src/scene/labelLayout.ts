/**
 * Point labels kept apart and inside their view. The CSS2D renderer puts each label up and to
 * the right of its point; after it has, a label that would leave the view or cover a label
 * placed before it moves to another side of its point (below right, up left, below left,
 * above, below), and when no side is free it is hidden for that frame (the point stays drawn
 * and draggable; its name is in the panel). The labels are taken in order, so an earlier
 * point keeps its place.
 */
import { Vector3, type Camera, type Object3D } from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';

const GAP = 5;
const v = new Vector3();

/** Lays out the labels of `points` (each one's first child is its CSS2D label) in a `width` × `height` view. */
export function spreadLabels(points: readonly Object3D[], camera: Camera, width: number, height: number): void {
  const placed: [number, number, number, number][] = [];
  for (const p of points) {
    const tag = (p.children[0] as CSS2DObject | undefined)?.element;
    if (!tag || tag.style.display === 'none' || !tag.textContent) continue;
    const [w, h] = [tag.offsetWidth, tag.offsetHeight];
    p.getWorldPosition(v).project(camera);
    const [x, y] = [((v.x + 1) / 2) * width, ((1 - v.y) / 2) * height];
    const [dx, dy] = [w / 2 + GAP, h / 2 + GAP];
    // Centres: where the renderer put it, then the other sides of the point.
    const at = /translate\(([-\d.e]+)px, ([-\d.e]+)px\)/.exec(tag.style.transform);
    const first: [number, number] = at ? [Number(at[1]), Number(at[2])] : [x + dx, y - dy];
    const centres: [number, number][] = [first, [x + dx, y + dy], [x - dx, y - dy], [x - dx, y + dy], [x, y - dy - GAP], [x, y + dy + GAP]];
    const free = centres.find(([cx, cy]) => {
      const box: [number, number, number, number] = [cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2];
      if (box[0] < 0 || box[1] < 0 || box[2] > width || box[3] > height) return false;
      return placed.every((b) => box[2] <= b[0] || box[0] >= b[2] || box[3] <= b[1] || box[1] >= b[3]);
    });
    if (!free) {
      tag.style.display = 'none';
      continue;
    }
    placed.push([free[0] - w / 2, free[1] - h / 2, free[0] + w / 2, free[1] + h / 2]);
    if (free !== first) tag.style.transform = `translate(-50%, -50%) translate(${free[0]}px, ${free[1]}px)`;
  }
}
