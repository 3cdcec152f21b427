/**
 * The R³ view's reference frame: the grid of the z = 0 plane (where the thesis's planar
 * figures live), the three coordinate axes across it with their names at the positive ends,
 * and tick values every {@link TICK_STEP} units, so that a reader can tell where a control
 * point is and which way is up (issue 18: "no axis names or tick values; the coloured axis
 * stubs at the origin look like artefacts").
 *
 * The axes are neutral grey on the negative side and a muted tint of the usual x/y/z colours
 * on the positive one; they and the grid are drawn first and without depth writes, so that a
 * planar curve in z = 0 does not z-fight them.
 */
import { BufferGeometry, Float32BufferAttribute, GridHelper, Group, LineBasicMaterial, LineSegments, Vector3, type Camera } from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';

/** Half the side of the grid (the grid spans [−GRID_HALF, GRID_HALF]² in z = 0). */
export const GRID_HALF = 6;
/** The z axis spans [−Z_HALF, Z_HALF]. */
export const Z_HALF = 4;
/** Distance between two tick values. */
export const TICK_STEP = 2;

const HALVES = [GRID_HALF, GRID_HALF, Z_HALF];
const NEGATIVE = [0.62, 0.65, 0.7];
const POSITIVE = [
  [0.72, 0.33, 0.33],
  [0.3, 0.56, 0.35],
  [0.31, 0.43, 0.69],
];

function label(text: string, className: string, x: number, y: number, z: number): CSS2DObject {
  const el = document.createElement('div');
  el.className = className;
  el.textContent = text;
  // The numbers are read from the axes themselves; for a screen reader the canvas's label says what it is.
  el.setAttribute('aria-hidden', 'true');
  const o = new CSS2DObject(el);
  o.position.set(x, y, z);
  return o;
}

/** The tick values of an axis of half-length `half`: ±step, ±2 step, … (0 is the origin's). */
export function ticks(half: number, step = TICK_STEP): number[] {
  const out: number[] = [];
  for (let v = -Math.floor(half / step) * step; v <= half + 1e-9; v += step) if (Math.abs(v) > 1e-9) out.push(v);
  return out;
}

/** Screen distance (px) two neighbouring tick values of an axis need, or the axis's are hidden. */
const MIN_TICK_GAP = 28;
/** Margin (px) an axis name keeps from the view's edge. */
const NAME_MARGIN = 14;

/**
 * The grid, the axes and their labels (`object`, added to the scene once). `update` before
 * each render: an axis seen nearly end-on (its ticks closer than {@link MIN_TICK_GAP} on
 * screen, e.g. z in the head-on view of a planar figure) hides its ticks and name, and each
 * name sits at the farthest point of its positive half-axis that is on screen. No allocation
 * per frame.
 */
export class R3Axes {
  readonly object = new Group();
  private readonly names: CSS2DObject[] = [];
  private readonly tickLabels: CSS2DObject[][] = [[], [], []];
  private readonly a = new Vector3();
  private readonly b = new Vector3();

  constructor() {
    const group = this.object;
    group.name = 'r3-axes';
    const grid = new GridHelper(2 * GRID_HALF, 2 * GRID_HALF, 0xc4cad3, 0xe2e6ec);
    grid.rotation.x = Math.PI / 2;
    const pos: number[] = [];
    const col: number[] = [];
    for (let k = 0; k < 3; k++) {
      const end = (s: number): number[] => [0, 1, 2].map((i) => (i === k ? s * HALVES[k]! : 0));
      pos.push(...end(-1), 0, 0, 0, 0, 0, 0, ...end(1));
      col.push(...NEGATIVE, ...NEGATIVE, ...POSITIVE[k]!, ...POSITIVE[k]!);
    }
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new Float32BufferAttribute(pos, 3));
    geometry.setAttribute('color', new Float32BufferAttribute(col, 3));
    const axes = new LineSegments(geometry, new LineBasicMaterial({ vertexColors: true }));
    for (const helper of [grid, axes]) {
      helper.renderOrder = -1;
      for (const m of [helper.material].flat()) m.depthWrite = false;
    }
    group.add(grid, axes);
    const fmt = (v: number) => (v < 0 ? `−${-v}` : String(v));
    for (let k = 0; k < 3; k++) {
      const name = label('xyz'[k]!, 'r3-axis-label', 0, 0, 0);
      this.names.push(name);
      for (const v of ticks(HALVES[k]!)) {
        // Beside the axis: x's below it, y's and z's to its left.
        const o = label(fmt(v), 'r3-tick', k === 0 ? v : -0.3, k === 1 ? v : k === 0 ? -0.3 : 0, k === 2 ? v : 0);
        this.tickLabels[k]!.push(o);
      }
      group.add(name, ...this.tickLabels[k]!);
    }
    group.add(label('0', 'r3-tick', -0.3, -0.3, 0));
  }

  /** Screen position (px) of the world point `p` (overwritten in place). */
  private screen(p: Vector3, camera: Camera, w: number, h: number): Vector3 {
    p.project(camera);
    return p.set(((p.x + 1) / 2) * w, ((1 - p.y) / 2) * h, p.z);
  }

  /** Brings the labels to the camera (before the label renderer draws). */
  update(camera: Camera, w: number, h: number): void {
    for (let k = 0; k < 3; k++) {
      this.a.set(0, 0, 0);
      this.b.set(k === 0 ? TICK_STEP : 0, k === 1 ? TICK_STEP : 0, k === 2 ? TICK_STEP : 0);
      const a = this.screen(this.a, camera, w, h);
      const b = this.screen(this.b, camera, w, h);
      const visible = Math.hypot(b.x - a.x, b.y - a.y) >= MIN_TICK_GAP;
      for (const o of this.tickLabels[k]!) o.visible = visible;
      const name = this.names[k]!;
      name.visible = false;
      if (!visible) continue;
      // The farthest on-screen point of the positive half-axis, from its end inwards.
      for (let i = 24; i >= 1; i--) {
        const s = (HALVES[k]! * i) / 24 + 0.45;
        this.a.set(k === 0 ? s : 0, k === 1 ? s : 0, k === 2 ? s : 0);
        const p = this.screen(this.a, camera, w, h);
        if (p.z < 1 && p.x > NAME_MARGIN && p.x < w - NAME_MARGIN && p.y > NAME_MARGIN && p.y < h - NAME_MARGIN) {
          name.position.set(k === 0 ? s : 0, k === 1 ? s : 0, k === 2 ? s : 0);
          name.visible = true;
          break;
        }
      }
    }
  }
}
