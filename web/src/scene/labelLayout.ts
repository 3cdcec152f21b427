/**
 * Point labels kept apart and inside their view. The CSS2D renderer puts each label up and to
 * the right of its point; after it has, a label that would leave the view or cover a label
 * placed before it moves to another side of its point (below right, up left, below left,
 * above, below), and when no side is free it is hidden for that frame (the point stays drawn
 * and draggable; its name is in the panel). The labels are taken in order, so an earlier
 * point keeps its place. Other tags of the view (the R³ joint badges) are kept clear of when
 * a free side allows it.
 */
import { Vector3, type Camera, type Object3D } from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';

const GAP = 5;
const v = new Vector3();

type Box = [number, number, number, number];
const apart = (a: Box, b: Box): boolean => a[2] <= b[0] || a[0] >= b[2] || a[3] <= b[1] || a[1] >= b[3];

/**
 * Lays out the labels of `points` (each one's first child is its CSS2D label) in a `width` ×
 * `height` view. `avoid`: other tags of the view (the joint badges), which a label keeps clear
 * of when a side of its point allows it.
 */
export function spreadLabels(points: readonly Object3D[], camera: Camera, width: number, height: number, avoid: readonly HTMLElement[] = []): void {
  const placed: Box[] = [];
  let others: Box[] | undefined;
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
    others ??= boxesOf(avoid, tag.parentElement);
    const fits = (c: [number, number], clear: readonly Box[]): boolean => {
      const box: Box = [c[0] - w / 2, c[1] - h / 2, c[0] + w / 2, c[1] + h / 2];
      if (box[0] < 0 || box[1] < 0 || box[2] > width || box[3] > height) return false;
      return placed.every((b) => apart(box, b)) && clear.every((b) => apart(box, b));
    };
    const free = centres.find((c) => fits(c, others!)) ?? centres.find((c) => fits(c, []));
    if (!free) {
      tag.style.display = 'none';
      continue;
    }
    placed.push([free[0] - w / 2, free[1] - h / 2, free[0] + w / 2, free[1] + h / 2]);
    if (free !== first) tag.style.transform = `translate(-50%, -50%) translate(${free[0]}px, ${free[1]}px)`;
  }
}

/** The boxes of the shown `tags`, relative to `origin` (the labels' layer). */
function boxesOf(tags: readonly HTMLElement[], origin: HTMLElement | null): Box[] {
  const shown = tags.filter((t) => t.style.display !== 'none' && t.isConnected);
  if (!origin || shown.length === 0) return [];
  const o = origin.getBoundingClientRect();
  return shown.map((t) => {
    const r = t.getBoundingClientRect();
    return [r.left - o.left, r.top - o.top, r.right - o.left, r.bottom - o.top];
  });
}
