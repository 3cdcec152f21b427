/**
 * Where things are on the screen, for the scripting handle (figure/scripting.ts): a scene
 * position projected into a view's canvas, the box of the curves a view draws, and the point
 * labels a user sees. CSS pixels, relative to the canvas's top left corner.
 */
import type { Camera, Matrix4, Object3D } from 'three';

/** A screen position in CSS pixels, relative to the top left corner of a canvas. */
export interface ScreenPoint {
  x: number;
  y: number;
}

/** A box on the screen in CSS pixels, relative to the top left corner of a canvas. */
export interface ScreenBox {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

/** A point label as the user sees it: its text, where its point is drawn, and the label's box (CSS px of the canvas). */
export interface ScreenLabel {
  text: string;
  point: ScreenPoint;
  box: ScreenBox;
}

/** Projects a scene position through a view's camera into its canvas (CSS px). */
export function toScreen(p: { clone(): { project(c: unknown): { x: number; y: number; z: number } } }, camera: unknown, canvas: HTMLCanvasElement): ScreenPoint | undefined {
  const v = p.clone().project(camera);
  if (v.z > 1) return undefined;
  return { x: ((v.x + 1) / 2) * canvas.clientWidth, y: ((1 - v.y) / 2) * canvas.clientHeight };
}

/** What `curveBox` and `labels` read of a view: its curves, its handles, its camera and canvas. */
interface ScreenView {
  curves: readonly { object: unknown }[];
  objects(): Object3D[];
  camera: Camera;
  renderer: { domElement: HTMLCanvasElement };
}
type CurveObject = Object3D & { matrixWorld: Matrix4; geometry: { instanceCount?: number; attributes: { instanceStart?: { data: { array: ArrayLike<number> } } } } };

/** The product a · b of two column-major 4 × 4 matrices. */
const times = (a: ArrayLike<number>, b: ArrayLike<number>): number[] =>
  Array.from({ length: 16 }, (_, i) => {
    const [col, row] = [Math.floor(i / 4), i % 4];
    let sum = 0;
    for (let k = 0; k < 4; k++) sum += a[4 * k + row]! * b[4 * col + k]!;
    return sum;
  });

/** Whether an object and all its ancestors are shown. */
const shown = (o: Object3D | null): boolean => {
  for (let x = o; x; x = x.parent) if (!x.visible) return false;
  return true;
};

/** The screen box of a view's shown curves (both ends of every drawn segment, projected; clamped to the canvas). */
export function curveBox(view: ScreenView): ScreenBox | undefined {
  const canvas = view.renderer.domElement;
  const [w, h] = [canvas.clientWidth, canvas.clientHeight];
  // Model → clip space (column-major 4 × 4, as three's elements), without three's classes
  // (imported here, they would cost the page's entry a chunk split).
  let box: ScreenBox | undefined;
  for (const c of view.curves) {
    const o = c.object as CurveObject;
    const a = o.geometry.attributes.instanceStart?.data.array;
    const n = o.geometry.instanceCount ?? 0;
    if (!shown(o) || !a || !Number.isFinite(n)) continue;
    const m = times(times(view.camera.projectionMatrix.elements, view.camera.matrixWorldInverse.elements), o.matrixWorld.elements);
    // Segment layout: start xyz, end xyz; both ends of each drawn segment.
    for (let k = 0; k < Math.min(2 * n, a.length / 3); k++) {
      const [px, py, pz] = [a[3 * k]!, a[3 * k + 1]!, a[3 * k + 2]!];
      const c = [0, 1, 2, 3].map((r) => m[r]! * px + m[4 + r]! * py + m[8 + r]! * pz + m[12 + r]!);
      const [nx, ny, nz] = [c[0]! / c[3]!, c[1]! / c[3]!, c[2]! / c[3]!];
      if (!(Math.abs(nz) <= 1)) continue;
      const x = Math.min(w, Math.max(0, ((nx + 1) / 2) * w));
      const y = Math.min(h, Math.max(0, ((1 - ny) / 2) * h));
      box = box ? { left: Math.min(box.left, x), top: Math.min(box.top, y), right: Math.max(box.right, x), bottom: Math.max(box.bottom, y) } : { left: x, top: y, right: x, bottom: y };
    }
  }
  return box;
}

/** The shown point labels of the handles whose names match `name`. */
export function labels(view: ScreenView, name: RegExp): ScreenLabel[] {
  const canvas = view.renderer.domElement;
  const c = canvas.getBoundingClientRect();
  const out: ScreenLabel[] = [];
  for (const o of view.objects()) {
    const tag = (o.children[0] as { element?: HTMLElement } | undefined)?.element;
    if (!name.test(o.name) || !shown(o) || !tag || !tag.textContent || tag.style.display === 'none') continue;
    const p = toScreen(o.position, view.camera, canvas);
    if (!p) continue;
    const r = tag.getBoundingClientRect();
    out.push({ text: tag.textContent, point: p, box: { left: r.left - c.left, top: r.top - c.top, right: r.right - c.left, bottom: r.bottom - c.top } });
  }
  return out;
}

