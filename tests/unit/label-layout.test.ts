/**
 * The point labels' layout (scene/labelLayout.ts) on a 200 × 100 view through an orthographic
 * camera (x, y ∈ [−1, 1] map onto the view): labels of coincident points end up apart, a
 * label at the view's edge moves inside, a label with no free side is hidden, and the result
 * is read from the boxes the labels end up in (not from the function's own arithmetic).
 */
import { Object3D, OrthographicCamera } from 'three';
import { describe, expect, it } from 'vitest';
import { spreadLabels } from '../../web/src/scene/labelLayout';

const [W, H] = [200, 100];
const LABEL = { w: 24, h: 14 };

interface Tag {
  textContent: string;
  offsetWidth: number;
  offsetHeight: number;
  style: { display: string; transform: string };
}

/** A point at view pixel (x, y), its label put up and to the right as the CSS2D renderer does. */
function point(name: string, x: number, y: number): Object3D & { tag: Tag } {
  const p = new Object3D() as Object3D & { tag: Tag };
  p.position.set((x / W) * 2 - 1, 1 - (y / H) * 2, 0);
  p.updateMatrixWorld();
  const tag: Tag = { textContent: name, offsetWidth: LABEL.w, offsetHeight: LABEL.h, style: { display: '', transform: `translate(-50%, -50%) translate(${x + 14}px, ${y - 10}px) rotate(0rad)` } };
  const label = new Object3D() as Object3D & { element: Tag };
  label.element = tag;
  p.add(label);
  p.tag = tag;
  return p;
}

/** The box a label is drawn in (from its transform), or undefined when hidden. */
function box(t: Tag): [number, number, number, number] | undefined {
  if (t.style.display === 'none') return undefined;
  const m = /translate\(([-\d.e]+)px, ([-\d.e]+)px\)/.exec(t.style.transform)!;
  const [cx, cy] = [Number(m[1]), Number(m[2])];
  return [cx - t.offsetWidth / 2, cy - t.offsetHeight / 2, cx + t.offsetWidth / 2, cy + t.offsetHeight / 2];
}

const apart = (a: number[], b: number[]): boolean => a[2]! <= b[0]! || b[2]! <= a[0]! || a[3]! <= b[1]! || b[3]! <= a[1]!;
const inside = (a: number[]): boolean => a[0]! >= 0 && a[1]! >= 0 && a[2]! <= W && a[3]! <= H;

describe('point labels', () => {
  const camera = new OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
  camera.position.set(0, 0, 5);
  camera.updateMatrixWorld();

  it('labels of two coincident points do not overlap; both stay inside', () => {
    const ps = [point('P0', 100, 50), point('P1', 100, 50)];
    spreadLabels(ps, camera, W, H);
    const [a, b] = ps.map((p) => box(p.tag));
    expect(a && b).toBeTruthy();
    expect(apart(a!, b!)).toBe(true);
    expect(inside(a!) && inside(b!)).toBe(true);
  });

  it('a label that would leave the view at its right edge moves inside, next to its point', () => {
    const p = point('q0', 195, 50);
    spreadLabels([p], camera, W, H);
    const b = box(p.tag)!;
    expect(inside(b)).toBe(true);
    expect(Math.min(Math.abs(b[0] - 195), Math.abs(b[2] - 195))).toBeLessThan(LABEL.w);
  });

  it('eight coincident points: labels never overlap; those with no free side are hidden', () => {
    const ps = Array.from({ length: 8 }, (_, i) => point(`P${i}`, 100, 50));
    spreadLabels(ps, camera, W, H);
    const shown = ps.map((p) => box(p.tag)).filter((b) => b !== undefined);
    expect(shown.length).toBeGreaterThanOrEqual(4);
    expect(shown.length).toBeLessThan(8);
    shown.forEach((a, i) => shown.slice(i + 1).forEach((b) => expect(apart(a, b)).toBe(true)));
  });

  it('a label keeps clear of a joint badge when another side of its point is free', () => {
    const p = point('P1', 100, 50);
    const layer = { getBoundingClientRect: () => ({ left: 10, top: 20, right: 210, bottom: 120 }) };
    (p.tag as Tag & { parentElement: unknown }).parentElement = layer;
    // A badge over the label's first place (up and to the right of its point), in page px.
    const badge: [number, number, number, number] = [100, 30, 140, 55];
    const el = { style: { display: '' }, isConnected: true, getBoundingClientRect: () => ({ left: badge[0] + 10, top: badge[1] + 20, right: badge[2] + 10, bottom: badge[3] + 20 }) };
    expect(apart(box(p.tag)!, badge)).toBe(false);
    spreadLabels([p], camera, W, H, [el as never]);
    const b = box(p.tag)!;
    expect(apart(b, badge)).toBe(true);
    expect(inside(b)).toBe(true);
  });

  it('a label already hidden (behind the camera) stays hidden and takes no room', () => {
    const [a, b] = [point('P0', 100, 50), point('P1', 100, 50)];
    a.tag.style.display = 'none';
    const before = b.tag.style.transform;
    spreadLabels([a, b], camera, W, H);
    expect(a.tag.style.display).toBe('none');
    expect(b.tag.style.transform).toBe(before);
  });
});
