//! Evaluation at caller-given parameters, in batch: the S³ curves of chapter 3 at many t at
//! once, on the fast kernels of the uniform sampler ([`super::fast_slerp`],
//! [`super::fast_trig`], [`super::lanes`]) wherever the formula allows.
//!
//! - **Algorithm 1 (3.1.2)**, [`SphereBezier::points_at`]: with the elevated points Q⁰ of the
//!   curve (hoisted once per curve),
//!   `Q¹_j(t) = FixedArc(Q⁰_j, Q⁰_{j+1})(t)`, `Q^{r+1}_j = Slerp(Q^r_j, Q^r_{j+1}, t)`,
//!   `q(t) = Q^{n+1}_0` — the first level's arcs have fixed end points (their frame and angle
//!   are computed once, one sine/cosine pair per t), every later level is the chord-angle
//!   slerp of [`fast_slerp::slerp`]; blocks of `BLOCK` lane groups, level by level, as in
//!   [`SphereBezier::sample_uniform`]. Parameters outside [0, 1] (extrapolation) and lanes
//!   that meet near-antipodal points are recomputed by the exact [`SphereBezier::point`].
//! - **The G¹ spline (3.2)**, [`SphereSpline::points_at`]: the global chord-length parameter u
//!   is located incrementally (sorted u stay in one segment for a run: no search), and each
//!   run is mapped to the segment's local τ = (u − t_i)/(t_{i+1} − t_i) and evaluated by its
//!   cubic Algorithm-1 segment in one call of the kernel above. Unsorted u are correct too,
//!   only in shorter runs.
//! - **Derivatives** dq/dt (Algorithm 1, the spline: dq/du = (dq/dτ)/span) and the
//!   **cumulative curve (3.4)** q0·Π exp(ω_i B̃_i(t)) with q′, q″ run the exact formulas per t
//!   with the per-curve work hoisted (the curve is built once; the spline's segment is found
//!   incrementally as for points).
//!
//! Every value agrees with the one-t-at-a-time path to 1e-13 and is unit to 1e-14 (tested).

use glam::DQuat;

use super::bezier::{first_level_arcs, reduce_levels, write_block, Levels, SphereBezier, BLOCK};
use super::cumulative::CumulativeCurve;
use super::curve::S3Curve;
use super::fast_slerp;
use super::kinds::{check_params, Kind};
use super::lanes::{Lanes, Wide};
use super::quat::to_wxyz;
use super::quat::unit_points_from_wxyz;
use super::spline::SphereSpline;
use crate::error::CurveError;

/// Most elevated points Q⁰_0..Q⁰_{n+1} (degree 10).
const MAX_ELEVATED: usize = super::bezier::MAX_DEGREE + 2;

fn write(out: &mut [f64], i: usize, q: DQuat) {
    out[4 * i..4 * i + 4].copy_from_slice(&to_wxyz(q));
}

/// Algorithm 1 at τ_i = `tau(ts[i])` (each in [0, 1]) on the elevated points `q`, wxyz into
/// `out`; whether a lane met near-antipodal points (then its value is meaningless).
#[inline(always)]
fn points_kernel<L: Lanes>(
    q: &[DQuat],
    ts: &[f64],
    tau: impl Fn(f64) -> f64,
    out: &mut [f64],
) -> Result<bool, CurveError> {
    let m = q.len() - 1;
    let arcs = first_level_arcs::<L>(q)?;
    let k = fast_slerp::constants::<L>();
    let mut bad = L::none();
    let mut level: Levels<L> = [[[L::splat(0.0); 4]; BLOCK]; MAX_ELEVATED - 1];
    let mut tl = [L::splat(0.0); BLOCK];
    let n = ts.len();
    for start in (0..n).step_by(L::LANES * BLOCK) {
        let groups = (n - start).div_ceil(L::LANES).min(BLOCK);
        // Lanes past the end repeat the last parameter (computed, never written).
        for (g, t) in tl.iter_mut().enumerate().take(groups) {
            let base = start + g * L::LANES;
            *t = L::from_fn(|l| tau(ts[(base + l).min(n - 1)]));
        }
        for (row, arc) in level.iter_mut().zip(arcs.iter().flatten()) {
            for (p, t) in row.iter_mut().zip(&tl).take(groups) {
                *p = arc.point(*t, &k);
            }
        }
        reduce_levels(&mut level, m, groups, &tl, &mut bad, &k);
        write_block(&level[0], start, groups, n, out);
    }
    Ok(L::any(bad))
}

impl SphereBezier {
    /// q(τ_i), τ_i = `tau(ts[i])` ∈ [0, 1], by the fast kernel (see the module doc); where a
    /// level comes near antipodal, the whole run by the exact path.
    fn points_mapped(
        &self,
        ts: &[f64],
        tau: impl Fn(f64) -> f64 + Copy,
        out: &mut [f64],
    ) -> Result<(), CurveError> {
        if ts.is_empty() {
            return Ok(());
        }
        if points_kernel::<Wide>(self.elevated_points(), ts, tau, out)? {
            for (i, &t) in ts.iter().enumerate() {
                write(out, i, self.point(tau(t))?);
            }
        }
        Ok(())
    }

    /// Algorithm 1 (3.1.2) at each t of `ts`: q(t) wxyz into `out` (4 per t, `out.len() ≥
    /// 4·ts.len()`), on the fast kernel for t ∈ [0, 1] and by [`SphereBezier::point`] beyond
    /// (extrapolation along the great circles). Errors as [`SphereBezier::point`].
    pub fn points_at(&self, ts: &[f64], out: &mut [f64]) -> Result<(), CurveError> {
        self.points_mapped(ts, |t| t.clamp(0.0, 1.0), out)?;
        for (i, &t) in ts.iter().enumerate() {
            if !(0.0..=1.0).contains(&t) {
                write(out, i, self.point(t)?);
            }
        }
        Ok(())
    }

    /// dq/dt at each t of `ts` (wxyz, 4 per t) by the differentiated recursion (3.1.2).
    pub fn derivatives_at(&self, ts: &[f64], out: &mut [f64]) -> Result<(), CurveError> {
        for (i, &t) in ts.iter().enumerate() {
            write(out, i, self.point_and_derivative(t)?.1);
        }
        Ok(())
    }
}

impl SphereSpline {
    /// Splits `us` into runs that lie in one segment and calls `f(segment, range, knot,
    /// span)` for each: the segment's local τ = (u − knot)/span (clamped to [0, 1]) as in
    /// [`SphereSpline::locate`]. The segment of the next run is found by `locate` only when
    /// the run ends (sorted u: once per segment).
    fn runs(
        &self,
        us: &[f64],
        mut f: impl FnMut(usize, core::ops::Range<usize>, f64, f64) -> Result<(), CurveError>,
    ) -> Result<(), CurveError> {
        let knots = self.knots();
        let m = self.segment_count();
        let end = knots[m];
        let mut start = 0;
        while start < us.len() {
            let (seg, _, span) = self.locate(us[start])?;
            let (lo, hi) = (knots[seg], knots[seg + 1]);
            let inside = |u: f64| {
                let u = u.max(0.0).min(end);
                span == 0.0 || (u >= lo && (u < hi || seg == m - 1))
            };
            let mut stop = start + 1;
            while stop < us.len() && us[stop].is_finite() && inside(us[stop]) {
                stop += 1;
            }
            f(seg, start..stop, lo, span)?;
            start = stop;
        }
        Ok(())
    }

    /// The G¹ spline (3.2) at each global chord-length parameter u of `us` (clamped to
    /// [0, t_m]): q(u) wxyz into `out` (4 per u), each run of one segment by the fast kernel
    /// of Algorithm 1. Sorted u are fastest. Errors: [`CurveError::NotFinite`] for a u.
    pub fn points_at(&self, us: &[f64], out: &mut [f64]) -> Result<(), CurveError> {
        let end = self.knots()[self.segment_count()];
        self.runs(us, |seg, r, lo, span| {
            let inv = if span > 0.0 { 1.0 / span } else { 0.0 };
            let tau = move |u: f64| ((u.max(0.0).min(end) - lo) * inv).clamp(0.0, 1.0);
            self.segments()[seg].points_mapped(&us[r.clone()], tau, &mut out[4 * r.start..])
        })
    }

    /// dq/du at each u of `us` (wxyz, 4 per u): the segment's dq/dτ divided by its span (zero
    /// if all data points coincide), as [`SphereSpline::derivative_global`].
    pub fn derivatives_at(&self, us: &[f64], out: &mut [f64]) -> Result<(), CurveError> {
        let end = self.knots()[self.segment_count()];
        self.runs(us, |seg, r, lo, span| {
            let c = &self.segments()[seg];
            for i in r {
                let d = if span > 0.0 {
                    let tau = ((us[i].max(0.0).min(end) - lo) / span).clamp(0.0, 1.0);
                    c.point_and_derivative(tau)?.1 * (1.0 / span)
                } else {
                    DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)
                };
                write(out, i, d);
            }
            Ok(())
        })
    }
}

impl CumulativeCurve {
    /// The cumulative curve (3.4) or its first or second derivative (`order` 0, 1, 2) at
    /// each t of `ts` (wxyz, 4 per t).
    pub fn values_at(&self, ts: &[f64], order: usize, out: &mut [f64]) -> Result<(), CurveError> {
        for (i, &t) in ts.iter().enumerate() {
            let q = match order {
                0 => self.point(t)?,
                1 => self.first_derivative(t)?,
                _ => self.second_derivative(t)?,
            };
            write(out, i, q);
        }
        Ok(())
    }
}

/// Largest sample count of the uniform Algorithm-1 samplers ([`sample_bezier`]).
pub const MAX_UNIFORM_SAMPLES: u32 = 1_000_000;

/// `samples` in 2..=[`MAX_UNIFORM_SAMPLES`].
pub fn check_uniform_samples(samples: u32) -> Result<usize, CurveError> {
    if !(2..=MAX_UNIFORM_SAMPLES).contains(&samples) {
        return Err(CurveError::CountOutOfRange {
            what: "samples",
            value: samples as i64,
            min: 2,
            max: MAX_UNIFORM_SAMPLES as usize,
        });
    }
    Ok(samples as usize)
}

impl SphereBezier {
    /// Algorithm 1 on flat wxyz control points (normalised here) and λ1..λn, every input
    /// validated: the points, then the parameters against their hard range, then the curve.
    pub fn from_flat(points: &[f64], params: &[f64]) -> Result<SphereBezier, CurveError> {
        let pts = unit_points_from_wxyz(points, "control points")?;
        check_params(Kind::Bezier, pts.len(), params)?;
        SphereBezier::new(&pts, params)
    }
}

/// The Algorithm-1 curve on flat wxyz `points` and λ1..λn at `samples` uniform t ∈ [0, 1]
/// ([`SphereBezier::sample_uniform`]), wxyz per sample into `out`.
pub fn sample_bezier(
    points: &[f64],
    params: &[f64],
    samples: u32,
    out: &mut Vec<f64>,
) -> Result<(), CurveError> {
    let samples = check_uniform_samples(samples)?;
    SphereBezier::from_flat(points, params)?.sample_uniform(samples, out)
}

/// The curve of kind `kind` at each t of `ts` in one batch ([`S3Curve::values_at`]): 4
/// values (wxyz) per t, validated as `s3Evaluate` ([`super::flat::curve_at`]). The fast
/// form of [`super::flat::evaluate`], which stays as the exact reference it is tested against.
pub fn evaluate(
    kind: &str,
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
    ts: &[f64],
    order: u32,
) -> Result<Vec<f64>, CurveError> {
    let c = super::flat::curve_at(kind, points, params, tangent_scale, ts)?;
    let mut out = vec![0.0; 4 * ts.len()];
    c.values_at(ts, order, &mut out)?;
    Ok(out)
}

impl S3Curve {
    /// Points (0), first (1) or second (2, cumulative only) derivatives at each t of `ts`
    /// (already checked), wxyz into `out` (4 per t): Algorithm 1 and the spline's points on
    /// the fast kernel, the rest by the hoisted exact formulas (see the module doc).
    pub fn values_at(&self, ts: &[f64], order: u32, out: &mut [f64]) -> Result<(), CurveError> {
        match (self, order) {
            (S3Curve::Bezier(b), 0) => b.points_at(ts, out),
            (S3Curve::Bezier(b), 1) => b.derivatives_at(ts, out),
            (S3Curve::Spline(s), 0) => s.points_at(ts, out),
            (S3Curve::Spline(s), 1) => s.derivatives_at(ts, out),
            (S3Curve::Cumulative(q), 0..=2) => q.values_at(ts, order as usize, out),
            _ => Err(CurveError::CountOutOfRange {
                what: "derivative order (2 is available for the cumulative curve only)",
                value: order as i64,
                min: 0,
                max: if matches!(self, S3Curve::Cumulative(_)) {
                    2
                } else {
                    1
                },
            }),
        }
    }
}
