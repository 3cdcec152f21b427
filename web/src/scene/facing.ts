/**
 * The direction to look at a set of points from so that their shape shows: the normal of
 * their best-fitting plane (the eigenvector of the smallest eigenvalue of their covariance),
 * so that a curve lying nearly in a plane is seen face-on, not edge-on. Used by the S³ view's
 * framing (scene/s3view.ts `frame` with `aim`).
 */

type V3 = [number, number, number];

const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const mul = (m: number[][], v: V3): V3 => [dot(m[0] as V3, v), dot(m[1] as V3, v), dot(m[2] as V3, v)];
const unit = (v: V3): V3 => {
  const n = Math.hypot(v[0], v[1], v[2]);
  return n > 0 ? [v[0] / n, v[1] / n, v[2] / n] : [0, 0, 0];
};

/** The largest eigenpair of the symmetric `m` on the complement of `away` (power iteration). */
function dominant(m: number[][], away?: V3): [number, V3] {
  let v: V3 = unit([0.58, 0.61, 0.54]);
  for (let k = 0; k < 100; k++) {
    if (away) {
      const d = dot(v, away);
      v = [v[0] - d * away[0], v[1] - d * away[1], v[2] - d * away[2]];
    }
    const w = unit(mul(m, v));
    if (w[0] === 0 && w[1] === 0 && w[2] === 0) break;
    v = w;
  }
  if (away) {
    const d = dot(v, away);
    v = unit([v[0] - d * away[0], v[1] - d * away[1], v[2] - d * away[2]]);
  }
  return [dot(v, mul(m, v)), v];
}

/**
 * The unit normal of the best-fitting plane of `xyz` (x, y, z triples), turned towards
 * `towards`; undefined when the points do not span a plane (fewer than three, or on a line)
 * or hardly prefer one (the thinnest spread more than half the middle one).
 */
export function planeNormal(xyz: readonly number[], towards: V3): V3 | undefined {
  const n = Math.floor(xyz.length / 3);
  if (n < 3) return undefined;
  const c: V3 = [0, 0, 0];
  for (let i = 0; i < n; i++) for (let a = 0; a < 3; a++) c[a] = c[a]! + xyz[3 * i + a]! / n;
  const m = [
    [0, 0, 0],
    [0, 0, 0],
    [0, 0, 0],
  ];
  for (let i = 0; i < n; i++) {
    const d = [0, 1, 2].map((a) => xyz[3 * i + a]! - c[a]!);
    for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) m[a]![b]! += (d[a]! * d[b]!) / n;
  }
  const [l1, e1] = dominant(m);
  const [l2, e2] = dominant(m, e1);
  if (!(l1 > 0) || l2 < 1e-9 * l1) return undefined;
  const normal = unit([e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]);
  const l3 = dot(normal, mul(m, normal));
  if (l3 > 0.5 * l2) return undefined;
  return dot(normal, towards) < 0 ? [-normal[0], -normal[1], -normal[2]] : normal;
}
