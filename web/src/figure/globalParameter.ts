/**
 * The global parameter of a spline's samples (thesis 2.1.2): segment j spans [u_j, u_j + Δ_j]
 * of the global parameter u, with u_0 = 0 and u_{j+1} = u_j + Δ_j (Δ_j is a Gamma-spline's
 * spacing, 1 for the other families). The sampler takes `per` samples on each segment at local
 * t = k/(per − 1), so sample k of segment j lies at u = u_j + t·Δ_j.
 */

/** u at each of `per · spans.length` samples, written into `out` (reused when its length fits). */
export function globalParameter(per: number, spans: readonly number[], out?: Float32Array): Float32Array {
  const n = per * spans.length;
  const u = out && out.length === n ? out : new Float32Array(n);
  let start = 0;
  spans.forEach((span, j) => {
    for (let k = 0; k < per; k++) u[j * per + k] = start + (per > 1 ? k / (per - 1) : 0) * span;
    start += span;
  });
  return u;
}
