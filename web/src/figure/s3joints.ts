/**
 * Which joints of a G¹ spline on S³ are measurably not G¹, and why (thesis 3.2, Theorem 1;
 * MATH.md "Joining and interpolation on S³"). The core measures every interior joint's
 * residual — the angle between the incoming and outgoing tangents, −1 where a tangent
 * vanishes — and this module turns the measurements into warnings:
 *
 * - *cusp*: λ3 of the incoming or λ1 of the outgoing segment is ≤ −3, so that tangent is
 *   reversed (Theorem 1 needs λ1, λ3 > −3) and the joint is a cusp (angle π);
 * - *wrapped*: λ1, λ3 > −3, yet the angle exceeds the tolerance: an end leg of the elevated
 *   polygon, (3 + λ)/4 times the tangent arc, was extrapolated past π and the slerp took the
 *   other way round (large λ with a long tangent arc; see wasm/src/sphere/bezier.rs).
 *
 * A vanishing tangent (residual −1: λ = −3 exactly, or s = 0) is not listed here.
 */

/** A joint is G¹ when its measured residual is at most this many radians. */
export const G1_TOLERANCE = 1e-9;

/** One non-G¹ joint: its data point index (1..m−1), the angle, and the cause. */
export interface BrokenJoint {
  point: number;
  angle: number;
  cause: 'cusp' | 'wrapped';
}

/**
 * The joints whose residual exceeds {@link G1_TOLERANCE}. `residuals[j]` belongs to the
 * joint at data point j + 1, between segment j and segment j + 1; `segments[i]` is segment
 * i's [λ1, λ2, λ3].
 */
export function brokenJoints(residuals: ArrayLike<number>, segments: readonly (readonly number[])[]): BrokenJoint[] {
  const out: BrokenJoint[] = [];
  for (let j = 0; j < residuals.length; j++) {
    const angle = residuals[j]!;
    if (!(angle > G1_TOLERANCE)) continue; // G¹, or undefined (−1), or NaN
    const lambda3In = segments[j]?.[2] ?? 0;
    const lambda1Out = segments[j + 1]?.[0] ?? 0;
    out.push({ point: j + 1, angle, cause: lambda3In <= -3 || lambda1Out <= -3 ? 'cusp' : 'wrapped' });
  }
  return out;
}
