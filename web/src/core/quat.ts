/** Quaternions (w, x, y, z) as plain tuples: the few operations the front end composes itself. */
export type Q = readonly [number, number, number, number];

/** The Hamilton product a·b. */
export function qmul(a: Q, b: Q): Q {
  return [
    a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
    a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
    a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
    a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
  ];
}

/** The conjugate q̄ (the inverse of a unit q). */
export const qconj = (q: Q): Q => [q[0], -q[1], -q[2], -q[3]];
