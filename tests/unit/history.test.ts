import { describe, expect, it } from 'vitest';
import { History } from '../../web/src/figure/history';

interface S {
  points: number[][];
  sets: { global: number[] }[];
  active: number;
  point: number;
  camera: { position: number[] };
  t?: number;
}
const s0 = (): S => ({ points: [[0, 0, 0], [1, 0, 0], [2, 0, 0]], sets: [{ global: [1, 0] }], active: 0, point: -1, camera: { position: [0, 0, 5] } });

describe('History (undo / redo as diffs)', () => {
  it('undoes and redoes a change, keeping the camera where it is', () => {
    const h = new History<S>();
    const a = s0();
    h.reset(a);
    const b = structuredClone(a);
    b.points[1] = [1, 2, 0];
    b.point = 1;
    expect(h.commit(b)).toBe(true);
    const moved = { ...structuredClone(b), camera: { position: [9, 9, 9] } };
    expect(h.commit(moved)).toBe(false); // a camera move is not a step
    const back = h.undo(moved)!;
    expect(back.points).toEqual(a.points);
    expect(back.point).toBe(-1);
    expect(back.camera.position).toEqual([9, 9, 9]);
    h.settle(back);
    const again = h.redo(back)!;
    expect(again.points).toEqual(b.points);
    expect(h.canRedo).toBe(false);
  });

  it('a selection change alone is not a step; a new step clears the redo list', () => {
    const h = new History<S>();
    h.reset(s0());
    expect(h.commit({ ...s0(), point: 2 })).toBe(false);
    const b = { ...s0(), point: 2, sets: [{ global: [2, 0] }] };
    expect(h.commit(b)).toBe(true);
    h.settle(h.undo(b)!);
    expect(h.canRedo).toBe(true);
    expect(h.commit({ ...s0(), sets: [{ global: [3, 0] }] })).toBe(true);
    expect(h.canRedo).toBe(false);
  });

  it('arrays of a new length are stored whole (add and remove a set)', () => {
    const h = new History<S>();
    h.reset(s0());
    const two = { ...s0(), sets: [{ global: [1, 0] }, { global: [1, 0] }], active: 1 };
    h.commit(two);
    const back = h.undo(two)!;
    expect(back.sets.length).toBe(1);
    expect(back.active).toBe(0);
    expect(h.redo(back)!.sets.length).toBe(2);
  });

  it('keeps at least 200 steps, each only what changed', () => {
    const h = new History<S>();
    let s = s0();
    h.reset(s);
    for (let i = 2; i <= 251; i++) {
      s = structuredClone(s);
      s.sets[0]!.global[0] = i;
      h.commit(s);
    }
    expect(h.size.undo).toBe(250);
    const steps = (h as unknown as { undos: { path: unknown[] }[][] }).undos;
    expect(steps.every((st) => st.length === 1 && st[0]!.path.join('.') === 'sets.0.global.0')).toBe(true);
    for (let i = 0; i < 200; i++) s = h.undo(s)!;
    expect(s.sets[0]!.global[0]).toBe(51);
  });
});
