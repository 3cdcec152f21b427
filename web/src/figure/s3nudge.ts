/**
 * Keyboard steps of a point of S³ in the projection view: turn the unit quaternion q by a
 * fixed angle along the great circle whose projected direction is a given direction of the
 * view (the camera's right, up or viewing axis), so that the point stays exactly on S³.
 *
 * The tangent space of S³ at q is spanned by the orthonormal q·i, q·j, q·k (right
 * multiplication by the pure units; each is ⊥ q). The projection's differential J on that
 * basis (3×3) is measured by central differences along the great circles q cos h + b sin h;
 * the tangent direction is the least-squares solution c of J c = e (regularised, so that a
 * direction the view cannot show — in the w = 0 view, the radial one for a point with no
 * hidden component — gives no step instead of a huge one), and the step is the exact
 * great-circle turn q cos δ + v̂ sin δ.
 */
import { qconj, qmul } from '../core/quat';

export type Vec3 = [number, number, number];
type Q = [number, number, number, number];

/** q·i, q·j, q·k for q = (w, x, y, z): an orthonormal basis of the tangent space at a unit q. */
export function tangentBasis([w, x, y, z]: readonly number[]): [Q, Q, Q] {
  return [
    [-x!, w!, z!, -y!],
    [-y!, -z!, w!, x!],
    [-z!, y!, -x!, w!],
  ];
}

const turn = (q: readonly number[], b: readonly number[], a: number): Q => {
  const c = Math.cos(a);
  const s = Math.sin(a);
  return [c * q[0]! + s * b[0]!, c * q[1]! + s * b[1]!, c * q[2]! + s * b[2]!, c * q[3]! + s * b[3]!];
};

const det3 = (m: readonly number[]): number =>
  m[0]! * (m[4]! * m[8]! - m[5]! * m[7]!) - m[1]! * (m[3]! * m[8]! - m[5]! * m[6]!) + m[2]! * (m[3]! * m[7]! - m[4]! * m[6]!);

/** Solves the 3×3 system A c = r (A row-major) by Cramer's rule; undefined when singular. */
function solve3(a: readonly number[], r: readonly number[]): Vec3 | undefined {
  const d = det3(a);
  if (!(Math.abs(d) > 0) || !Number.isFinite(d)) return undefined;
  const col = (k: number): number[] => a.map((v, i) => (i % 3 === k ? r[Math.floor(i / 3)]! : v));
  return [det3(col(0)) / d, det3(col(1)) / d, det3(col(2)) / d];
}

/**
 * q turned by `angle` (radians) along the tangent direction of S³ whose projected image points
 * along `dir`; undefined when the view shows no such direction at q (its image would be less
 * than a fifth of `dir`'s length in that direction). `project` maps a quaternion to the view's
 * R³ and may throw (at the projection pole): the error is passed on.
 */
export function turnAlongView(q: readonly number[], dir: Vec3, angle: number, project: (q: readonly number[]) => Vec3): Q | undefined {
  const n = Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
  const u: Q = [q[0]! / n, q[1]! / n, q[2]! / n, q[3]! / n];
  const basis = tangentBasis(u);
  const h = 1e-6;
  // J[r][c]: component r of the projected velocity along basis vector c.
  const cols = basis.map((b) => {
    const p = project(turn(u, b, h));
    const m = project(turn(u, b, -h));
    return [(p[0] - m[0]) / (2 * h), (p[1] - m[1]) / (2 * h), (p[2] - m[2]) / (2 * h)];
  });
  const J = (r: number, c: number): number => cols[c]![r]!;
  const e = Math.hypot(...dir);
  if (!(e > 0)) return undefined;
  const d: Vec3 = [dir[0] / e, dir[1] / e, dir[2] / e];
  // Normal equations (JᵀJ + εI) c = Jᵀd, ε relative to JᵀJ's scale.
  const jtj: number[] = [];
  for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) jtj.push(J(0, a) * J(0, b) + J(1, a) * J(1, b) + J(2, a) * J(2, b));
  const eps = 1e-6 * (jtj[0]! + jtj[4]! + jtj[8]!);
  jtj[0]! += eps;
  jtj[4]! += eps;
  jtj[8]! += eps;
  const rhs = [0, 1, 2].map((a) => J(0, a) * d[0] + J(1, a) * d[1] + J(2, a) * d[2]);
  const c = solve3(jtj, rhs);
  if (!c) return undefined;
  const image = [0, 1, 2].map((r) => J(r, 0) * c[0] + J(r, 1) * c[1] + J(r, 2) * c[2]);
  const along = image[0]! * d[0] + image[1]! * d[1] + image[2]! * d[2];
  if (!(along > 0.2 * Math.hypot(...image)) || !(Math.hypot(...image) > 0.2)) return undefined;
  const v: Q = [0, 0, 0, 0];
  basis.forEach((b, k) => b.forEach((x, i) => (v[i] = v[i]! + c[k]! * x)));
  const vn = Math.hypot(...v);
  if (!(vn > 0)) return undefined;
  return turn(u, v.map((x) => x / vn), angle);
}

/**
 * The w = 0 view's turn, which keeps the hidden coordinate, as a drag there does (the thesis's
 * data have z = 0, and the view is exact only while they keep it). With u = l q r (the 4D
 * rotation) the view shows p = (u_w, u_x, u_y) on the sphere |p| = ρ = √(1 − u_z²); p turns
 * on that sphere towards `dir` (its part tangent to the sphere) by the angle α with
 * ρ² cos α + u_z² = cos `angle`, so that q moves by exactly `angle` on S³; then q' = l̄ u' r̄.
 * Undefined where the view shows no such direction (`dir` radial, or ρ ≈ 0).
 */
export function turnKeepingHidden(q: readonly number[], dir: Vec3, angle: number, rotation: { left: readonly number[]; right: readonly number[] }): Q | undefined {
  const n = Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
  const l = rotation.left as unknown as [number, number, number, number];
  const r = rotation.right as unknown as [number, number, number, number];
  const u = qmul(qmul(l, [q[0]! / n, q[1]! / n, q[2]! / n, q[3]! / n]), r);
  const p: Vec3 = [u[0], u[1], u[2]];
  const rho = Math.hypot(...p);
  const e = Math.hypot(...dir);
  if (!(rho > 1e-6) || !(e > 0)) return undefined;
  const pn: Vec3 = [p[0] / rho, p[1] / rho, p[2] / rho];
  const d: Vec3 = [dir[0] / e, dir[1] / e, dir[2] / e];
  const radial = d[0] * pn[0] + d[1] * pn[1] + d[2] * pn[2];
  const tan: Vec3 = [d[0] - radial * pn[0], d[1] - radial * pn[1], d[2] - radial * pn[2]];
  const tn = Math.hypot(...tan);
  if (!(tn > 0.2)) return undefined;
  const cosA = (Math.cos(angle) - u[3] * u[3]) / (rho * rho);
  if (!(cosA >= -1 && cosA <= 1)) return undefined;
  const a = Math.acos(cosA);
  const c = Math.cos(a);
  const s = Math.sin(a) * rho;
  const moved: Q = [c * p[0] + (s * tan[0]) / tn, c * p[1] + (s * tan[1]) / tn, c * p[2] + (s * tan[2]) / tn, u[3]];
  const back = qmul(qmul(qconj(l), moved), qconj(r));
  return [back[0], back[1], back[2], back[3]];
}
