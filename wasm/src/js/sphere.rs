//! The S³ half of the wasm facade: curves of unit quaternions (thesis chapter 3) for JS.
//!
//! Conventions at this boundary (MATH.md): quaternions are flat scalar-first arrays
//! `[w0, x0, y0, z0, w1, …]` (f64), normalised on entry; points of S³ are not orientations
//! (no hemisphere flip; antipodal neighbours are a typed error). Curve kinds (`kind`):
//!
//! - `bezier` — Algorithm 1 (3.1.2) of degree n = points − 1 (1..10), parameters λ1..λn;
//! - `spline` — the G¹ interpolating spline (3.2) through the points, three parameters
//!   (λ1, λ2, λ3) per segment (flat, segment after segment) and a tangent scale s ∈ [0, 4];
//!   its parameter is the global chord-length u ∈ [0, t_m];
//! - `cumulative` — the cumulative-basis curve (3.4) on four points with (λ, μ).
//!
//! *Parameter ranges.* Every parameter has its non-negativity box (generalized Bernstein box
//! for λ1..λn, [−3, 1] for λ, μ) and a *hard range*, the box widened by twice its width on
//! each side ([−11, 9] for [−3, 1]): wide enough for every set of the thesis's examples (the
//! caption of Example 1 B has λ3 = 6). Values in the hard range but outside the box are
//! computed (their slerp weights extrapolate, MATH.md) and warned about; values beyond it,
//! NaN or ±∞ are refused with a `param-out-of-range` error naming the parameter and the range.
//!
//! *Projections* are named by [`Projection::id`]: `stereo-neg` (default, from −1), `stereo-pos`
//! (from +1), `w0` (drop the fourth component: the thesis's figures). A 4D rotation p ↦ l p r
//! (two unit quaternions, 8 f64: l then r, each wxyz) is applied before projecting. The
//! stereographic projection from any unit pole P is `stereo-neg` after that rotation followed
//! by the one sending the rotated P to −1 ([`Rotation4::with_pole`]; the front end composes
//! it, web/src/core/s3pole.ts, so that it costs the wasm module nothing).
//!
//! [`S3Sampler`] is the viewer's allocation-free path (its buffers are reused; they grow only
//! with the sample or point count): inputs (quaternions, parameters) and outputs (projected
//! polylines in `Line2` segment layout, projected control points, sampled quaternions, |ω|,
//! joint residuals, reference grid) live in wasm memory and are read through typed-array views.
//! The core's curve constructors allocate their few small vectors on every rebuild (freed
//! again; wasm memory does not grow in steady state).

use glam::{DQuat, DVec3};
use std::f64::consts::TAU;
use wasm_bindgen::prelude::*;

use super::error::to_js;
use crate::basis::gen_bernstein::{range as gb_range, MAX_DEGREE};
use crate::basis::GenBernstein;
use crate::display::{f32s, push_segment};
use crate::error::CurveError;
use crate::sphere::bezier::SphereBezier;
use crate::sphere::cumulative::CumulativeCurve;
use crate::sphere::examples;
use crate::sphere::projection::{Projection, Rotation4, SampleOptions};
use crate::sphere::quat::{conj, from_wxyz, mul, normalize, to_wxyz, unit_points_from_wxyz};
use crate::sphere::slerp::{check_parameter, slerp_orientations, slerp_points, GreatArc};
use crate::sphere::spline::{SphereSpline, MAX_DATA_POINTS, MAX_TANGENT_SCALE};
use crate::sphere::SphereCurve;

/// Most quaternions an [`S3Sampler`] takes (data points of a spline).
pub const MAX_S3_POINTS: usize = 64;
/// Parameter slots of an [`S3Sampler`] (three per spline segment).
pub const MAX_S3_PARAMS: usize = 3 * MAX_S3_POINTS;
/// Sample counts accepted by [`S3Sampler::update`].
pub const MIN_S3_SAMPLES: usize = 2;
/// Largest sample count of [`S3Sampler::update`].
pub const MAX_S3_SAMPLES: usize = 8192;
/// f64 values of the probe (see [`S3Sampler::probe_ptr`]).
pub const PROBE_LEN: usize = 10;
/// f32 values per projected control point: x, y, z, visible (1 or 0).
pub const CONTROL_STRIDE: usize = 4;

/// Invisible intervals are halved while their ends are farther apart than this on S³ (as in
/// [`crate::sphere::projection::sample_projected`]).
const HIDDEN_STEP: f64 = 0.05;
/// Initial samples of one arc of a control polygon or net.
const ARC_SAMPLES: usize = 24;
/// Initial samples of one reference great circle.
const CIRCLE_SAMPLES: usize = 96;
/// Segments of one circle of the w = 0 wireframe sphere (each 2π/216 ≈ 0.029 long: shorter
/// than the default chord, like every other drawn line).
const WIREFRAME_SEGMENTS: usize = 216;

// ---------------------------------------------------------------------------------------
// Curve kinds, parameters and their ranges
// ---------------------------------------------------------------------------------------

/// The three kinds of curve on S³.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Algorithm 1 (3.1.2), any degree 1..10.
    Bezier,
    /// The G¹ interpolating spline (3.2).
    Spline,
    /// The cumulative-basis curve (3.4).
    Cumulative,
}

impl Kind {
    /// The kind with that id (`bezier`, `spline`, `cumulative`).
    pub fn from_id(id: &str) -> Result<Kind, CurveError> {
        match id {
            "bezier" => Ok(Kind::Bezier),
            "spline" => Ok(Kind::Spline),
            "cumulative" => Ok(Kind::Cumulative),
            _ => Err(CurveError::UnknownFamily { id: id.to_owned() }),
        }
    }

    /// The id of this kind.
    pub fn id(self) -> &'static str {
        match self {
            Kind::Bezier => "bezier",
            Kind::Spline => "spline",
            Kind::Cumulative => "cumulative",
        }
    }

    fn family(self) -> &'static str {
        match self {
            Kind::Bezier => "sphere-bezier",
            Kind::Spline => "sphere-spline",
            Kind::Cumulative => "sphere-cumulative",
        }
    }

    fn what(self) -> &'static str {
        match self {
            Kind::Spline => "spline data points",
            _ => "control points",
        }
    }

    /// An error unless `count` points (at most `max_spline` for a spline) suit this kind.
    pub fn check_points(self, count: usize, max_spline: usize) -> Result<(), CurveError> {
        let ok = match self {
            Kind::Bezier => (2..=MAX_DEGREE + 1).contains(&count),
            Kind::Spline => (2..=max_spline).contains(&count),
            Kind::Cumulative => count == 4,
        };
        if ok {
            return Ok(());
        }
        Err(CurveError::PointCount {
            family: self.family(),
            given: count,
            expected: match self {
                Kind::Bezier => format!("2 to {} (degree 1 to {MAX_DEGREE})", MAX_DEGREE + 1),
                Kind::Spline => format!("2 to {max_spline} data points"),
                Kind::Cumulative => "exactly 4".to_owned(),
            },
        })
    }

    /// The number of shape parameters for `count` points.
    pub fn param_count(self, count: usize) -> usize {
        match self {
            Kind::Bezier => count.saturating_sub(1),
            Kind::Spline => 3 * count.saturating_sub(1),
            Kind::Cumulative => 2,
        }
    }
}

/// The ranges of one shape parameter: the non-negativity box and the hard range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamRange {
    /// Lower end of the box where the basis is non-negative (all slerp weights in [0, 1]).
    pub min: f64,
    /// Upper end of that box.
    pub max: f64,
    /// Lower end of the accepted values.
    pub hard_min: f64,
    /// Upper end of the accepted values.
    pub hard_max: f64,
}

fn widen((lo, hi): (f64, f64)) -> ParamRange {
    let w = hi - lo;
    ParamRange {
        min: lo,
        max: hi,
        hard_min: lo - 2.0 * w,
        hard_max: hi + 2.0 * w,
    }
}

/// The ranges of flat parameter `k` of a curve of `kind` on `count` points.
pub fn param_range(kind: Kind, count: usize, k: usize) -> ParamRange {
    match kind {
        Kind::Bezier => widen(gb_range(count.saturating_sub(1).max(1), k + 1)),
        Kind::Spline => widen(gb_range(3, k % 3 + 1)),
        Kind::Cumulative => widen((-3.0, 1.0)),
    }
}

/// The label of flat parameter `k` (`λ2`, `segment 3 λ1`, `μ`).
pub fn param_label(kind: Kind, k: usize) -> String {
    match kind {
        Kind::Bezier => format!("λ{}", k + 1),
        Kind::Spline => format!("segment {} λ{}", k / 3, k % 3 + 1),
        Kind::Cumulative => (if k == 0 { "λ" } else { "μ" }).to_owned(),
    }
}

/// Checks the parameter count and that every value is finite and in its hard range.
pub fn check_params(kind: Kind, count: usize, params: &[f64]) -> Result<(), CurveError> {
    let expected = kind.param_count(count);
    if params.len() != expected {
        return Err(CurveError::WrongLength {
            what: "shape parameters",
            expected,
            given: params.len(),
        });
    }
    for (k, &v) in params.iter().enumerate() {
        let r = param_range(kind, count, k);
        if !(v.is_finite() && v >= r.hard_min && v <= r.hard_max) {
            return Err(CurveError::ParamOutOfRange {
                param: param_label(kind, k),
                value: v,
                min: r.hard_min,
                max: r.hard_max,
            });
        }
    }
    Ok(())
}

fn outside_box(kind: Kind, count: usize, k: usize, v: f64) -> bool {
    let r = param_range(kind, count, k);
    v < r.min || v > r.max
}

/// The number of (valid) parameters outside their non-negativity box.
pub fn warning_count(kind: Kind, count: usize, params: &[f64]) -> usize {
    params
        .iter()
        .enumerate()
        .filter(|(k, v)| outside_box(kind, count, *k, **v))
        .count()
}

/// A (valid) parameter outside its non-negativity box: what the warning says.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamWarning {
    /// The parameter's label ([`param_label`]).
    pub label: String,
    /// Its value.
    pub value: f64,
    /// The box where the basis is non-negative.
    pub min: f64,
    /// Upper end of the box.
    pub max: f64,
    /// For Algorithm 1 (Bézier and spline segments): the slerp weight w_i the parameter moves
    /// out of [0, 1] (its index i and value, rounded to 6 decimals).
    pub weight: Option<(usize, f64)>,
}

/// The parameters outside their non-negativity box, with what the warnings say of them; for
/// a spline one entry per run of consecutive segments with the same value and weight
/// (`segments 0–4 λ2`).
pub fn warning_fields(kind: Kind, count: usize, params: &[f64]) -> Vec<ParamWarning> {
    let one = |k: usize| -> Option<ParamWarning> {
        let v = params[k];
        if !outside_box(kind, count, k, v) {
            return None;
        }
        let r = param_range(kind, count, k);
        let weight = match kind {
            Kind::Bezier | Kind::Spline => {
                let (n, i, base) = match kind {
                    Kind::Bezier => (count - 1, k + 1, 0),
                    _ => (3, k % 3 + 1, k - k % 3),
                };
                let w = GenBernstein::new(n, &params[base..base + n]).weight(i);
                Some((i, (w * 1e6).round() / 1e6))
            }
            Kind::Cumulative => None,
        };
        Some(ParamWarning {
            label: param_label(kind, k),
            value: v,
            min: r.min,
            max: r.max,
            weight,
        })
    };
    if kind != Kind::Spline {
        return (0..params.len()).filter_map(one).collect();
    }
    let segments = params.len() / 3;
    let mut out = Vec::new();
    for p in 0..3 {
        let mut j = 0;
        while j < segments {
            let Some(mut w) = one(3 * j + p) else {
                j += 1;
                continue;
            };
            let mut end = j;
            while end + 1 < segments
                && one(3 * (end + 1) + p)
                    .is_some_and(|x| x.value == w.value && x.weight == w.weight)
            {
                end += 1;
            }
            if end > j {
                w.label = format!("segments {j}–{end} λ{}", p + 1);
            }
            out.push(w);
            j = end + 1;
        }
    }
    out
}

/// One message per parameter outside its non-negativity box (what happens there).
pub fn warnings(kind: Kind, count: usize, params: &[f64]) -> Vec<String> {
    let num = super::num;
    warning_fields(kind, count, params)
        .into_iter()
        .map(|w| {
            let head = format!(
                "{} = {} is outside [{}, {}]",
                w.label,
                num(w.value),
                num(w.min),
                num(w.max)
            );
            match w.weight {
                Some((i, wi)) => format!(
                    "{head}: its slerp weight w{i} = {} leaves [0, 1], so Algorithm 1 \
                     extrapolates along the great circle",
                    num(wi)
                ),
                None => format!(
                    "{head}, where the λμ-B basis (and so the cumulative basis) is non-negative"
                ),
            }
        })
        .collect()
}

// ---------------------------------------------------------------------------------------
// The curves
// ---------------------------------------------------------------------------------------

/// One curve of any kind.
#[derive(Clone, Debug, PartialEq)]
pub enum S3Curve {
    /// Algorithm 1.
    Bezier(SphereBezier),
    /// The G¹ spline.
    Spline(SphereSpline),
    /// The cumulative-basis curve.
    Cumulative(CumulativeCurve),
}

impl S3Curve {
    /// The curve of `kind` on unit `points` with flat `params` (already checked) and tangent
    /// scale `s` (spline only); `lambdas` is scratch for the spline's per-segment triples.
    pub fn build(
        kind: Kind,
        points: &[DQuat],
        params: &[f64],
        s: f64,
        lambdas: &mut Vec<[f64; 3]>,
    ) -> Result<S3Curve, CurveError> {
        Ok(match kind {
            Kind::Bezier => S3Curve::Bezier(SphereBezier::new(points, params)?),
            Kind::Spline => {
                lambdas.clear();
                lambdas.extend(params.chunks_exact(3).map(|c| [c[0], c[1], c[2]]));
                S3Curve::Spline(SphereSpline::new(points, lambdas, s)?)
            }
            Kind::Cumulative => {
                S3Curve::Cumulative(CumulativeCurve::new(points, params[0], params[1])?)
            }
        })
    }

    /// q(t) and dq/dt together (spline: in the global parameter).
    pub fn point_and_derivative(&self, t: f64) -> Result<(DQuat, DQuat), CurveError> {
        match self {
            S3Curve::Bezier(c) => c.point_and_derivative(t),
            S3Curve::Spline(c) => {
                let (i, tau, span) = c.locate(t)?;
                let (q, d) = c.segments()[i].point_and_derivative(tau)?;
                Ok((
                    q,
                    if span > 0.0 {
                        d * (1.0 / span)
                    } else {
                        d * 0.0
                    },
                ))
            }
            S3Curve::Cumulative(c) => {
                let [q, d, _] = c.eval(t)?;
                Ok((q, d))
            }
        }
    }

    /// q″(t): the cumulative curve only (in closed form, MATH.md 3.4).
    pub fn second_derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        match self {
            S3Curve::Cumulative(c) => c.second_derivative(t),
            _ => Err(CurveError::CountOutOfRange {
                what: "derivative order (2 is available for the cumulative curve only)",
                value: 2,
                min: 0,
                max: 1,
            }),
        }
    }

    /// q′ at the start and at the end of the domain (3-8, 3-9 for Algorithm 1; the
    /// cumulative curve's (3+λ) q0 ln(q0⁻¹q1), (3+μ) q3 ln(q2⁻¹q3); the spline's in its
    /// global parameter).
    pub fn end_tangents(&self) -> Result<(DQuat, DQuat), CurveError> {
        match self {
            S3Curve::Bezier(c) => Ok((c.start_tangent(), c.end_tangent())),
            S3Curve::Cumulative(c) => Ok((c.start_tangent(), c.end_tangent())),
            S3Curve::Spline(c) => {
                let (t0, t1) = c.domain();
                Ok((c.derivative_global(t0)?, c.derivative_global(t1)?))
            }
        }
    }
}

/// Joint tangents shorter than this (absolute, in the local parameter) count as vanishing:
/// with s = 0 or λ = −3 both are rounding noise (≈1e-17), whose ratio the core's relative
/// test does not catch, and whose angle is meaningless.
const VANISHING_TANGENT: f64 = 1e-12;

/// The G¹ residual (radians) at interior joint `j` of a spline, −1 where it is undefined (a
/// vanishing tangent): [`SphereSpline::g1_residual`] with an absolute vanishing test added.
pub fn g1_residual(c: &SphereSpline, j: usize) -> Result<f64, CurveError> {
    let (a, b) = c.joint_tangents(j)?;
    if a.length().min(b.length()) < VANISHING_TANGENT {
        return Ok(-1.0);
    }
    Ok(c.g1_residual(j)?.unwrap_or(-1.0))
}

impl SphereCurve for S3Curve {
    fn domain(&self) -> (f64, f64) {
        match self {
            S3Curve::Bezier(c) => c.domain(),
            S3Curve::Spline(c) => c.domain(),
            S3Curve::Cumulative(c) => c.domain(),
        }
    }

    fn point(&self, t: f64) -> Result<DQuat, CurveError> {
        match self {
            S3Curve::Bezier(c) => c.point(t),
            S3Curve::Spline(c) => c.point_global(t),
            S3Curve::Cumulative(c) => c.point(t),
        }
    }

    fn derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        Ok(self.point_and_derivative(t)?.1)
    }
}

/// A great-circle arc as a curve on [0, 1] (for control polygons and nets).
struct Arc(GreatArc);

impl SphereCurve for Arc {
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn point(&self, t: f64) -> Result<DQuat, CurveError> {
        Ok(self.0.point(t))
    }
    fn derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        Ok(self.0.tangent(t))
    }
}

/// The great circle cos θ e_a + sin θ e_b (θ ∈ [0, 2π]) of a coordinate plane of R⁴.
struct PlaneCircle {
    a: usize,
    b: usize,
}

impl SphereCurve for PlaneCircle {
    fn domain(&self) -> (f64, f64) {
        (0.0, TAU)
    }
    fn point(&self, t: f64) -> Result<DQuat, CurveError> {
        let mut c = [0.0; 4];
        c[self.a] = t.cos();
        c[self.b] = t.sin();
        Ok(from_wxyz(c))
    }
    fn derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        let mut c = [0.0; 4];
        c[self.a] = -t.sin();
        c[self.b] = t.cos();
        Ok(from_wxyz(c))
    }
}

// ---------------------------------------------------------------------------------------
// Allocation-free adaptive projection (the algorithm of `sphere::projection`, written into a
// reused segment buffer instead of freshly allocated runs)
// ---------------------------------------------------------------------------------------

/// How curves are shown in R³: projection, 4D rotation and the sampling options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projector {
    /// The map S³ → R³.
    pub projection: Projection,
    /// Applied before projecting.
    pub rotation: Rotation4,
    /// Chord, clip radius, depth and evaluation budget (per curve).
    pub options: SampleOptions,
}

impl Projector {
    /// The image of the unit q (rotated, then projected), if it lies within the clip radius.
    pub fn view(&self, q: DQuat) -> Option<DVec3> {
        let r = self.options.clip_radius;
        self.projection
            .project(self.rotation.apply(q))
            .filter(|p| p.is_finite() && p.length() <= r)
    }
}

/// What a sampling pass produced (for tests and the UI).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LineStats {
    /// Separate polylines (split where the curve goes to infinity or leaves the clip ball).
    pub runs: usize,
    /// The longest emitted segment.
    pub longest: f64,
    /// Curve evaluations.
    pub evaluations: usize,
}

#[derive(Clone, Copy)]
struct Pt {
    t: f64,
    q: DQuat,
    p: Option<DVec3>,
}

struct Walk<'a, C: SphereCurve + ?Sized> {
    curve: &'a C,
    projector: &'a Projector,
    evaluations: usize,
    out: &'a mut Vec<f32>,
    last: Option<DVec3>,
    run_open: bool,
    stats: &'a mut LineStats,
}

impl<C: SphereCurve + ?Sized> Walk<'_, C> {
    fn view(&mut self, t: f64) -> Result<Pt, CurveError> {
        self.evaluations += 1;
        self.stats.evaluations += 1;
        let q = self.curve.point(t)?;
        Ok(self.view_of(t, q))
    }

    /// The point q = q(t), already evaluated, as shown.
    fn view_of(&self, t: f64, q: DQuat) -> Pt {
        let q = self.projector.rotation.apply(q);
        let r = self.projector.options.clip_radius;
        let p = self
            .projector
            .projection
            .project(q)
            .filter(|p| p.is_finite() && p.length() <= r);
        Pt { t, q, p }
    }

    fn emit(&mut self, p: DVec3) {
        if let Some(a) = self.last {
            push_segment(self.out, a, p);
            self.stats.longest = self.stats.longest.max((p - a).length());
            if !self.run_open {
                self.run_open = true;
                self.stats.runs += 1;
            }
        }
        self.last = Some(p);
    }

    fn flush(&mut self) {
        self.last = None;
        self.run_open = false;
    }

    /// Emits the part (a, b] of the curve; if a is visible it is the last emitted point.
    fn refine(&mut self, a: &Pt, b: &Pt, depth: u32) -> Result<(), CurveError> {
        let o = self.projector.options;
        if let (Some(pa), Some(pb)) = (a.p, b.p) {
            if (pb - pa).length() <= o.max_chord {
                self.emit(pb);
                return Ok(());
            }
        }
        let exhausted = depth >= o.max_depth || self.evaluations >= o.max_evaluations;
        if a.p.is_none() && b.p.is_none() && ((a.q - b.q).length() <= HIDDEN_STEP || exhausted) {
            return Ok(());
        }
        if exhausted {
            // A jump (through or near the pole, or out of the clip ball): split the run.
            self.flush();
            if let Some(pb) = b.p {
                self.last = Some(pb);
            }
            return Ok(());
        }
        let mid = self.view(0.5 * (a.t + b.t))?;
        self.refine(a, &mid, depth + 1)?;
        self.refine(&mid, b, depth + 1)
    }
}

/// Appends the projected curve to `out` in segment layout, starting from `intervals` uniform
/// intervals of its domain and halving as in [`crate::sphere::projection::sample_projected`]:
/// every segment is at most `max_chord` long, every point within `clip_radius`, and no segment
/// crosses infinity. Allocates nothing once `out` has its capacity.
pub fn sample_line<C: SphereCurve + ?Sized>(
    curve: &C,
    intervals: usize,
    projector: &Projector,
    out: &mut Vec<f32>,
    stats: &mut LineStats,
) -> Result<(), CurveError> {
    sample_line_seeded(curve, intervals, None, projector, out, stats)
}

/// [`sample_line`], given the curve's points at the uniform parameters already (`seeds`: wxyz
/// of q(t_k), t_k = t0 + (t1 − t0)·k/intervals for k = 0..=intervals, as the sampler's
/// quaternion output holds them): only the refinement evaluates the curve. Seeds of the wrong
/// length are ignored.
pub fn sample_line_seeded<C: SphereCurve + ?Sized>(
    curve: &C,
    intervals: usize,
    seeds: Option<&[f64]>,
    projector: &Projector,
    out: &mut Vec<f32>,
    stats: &mut LineStats,
) -> Result<(), CurveError> {
    let (t0, t1) = curve.domain();
    let n = intervals.max(1);
    let mut w = Walk {
        curve,
        projector,
        evaluations: 0,
        out,
        last: None,
        run_open: false,
        stats,
    };
    let seeds = seeds.filter(|s| s.len() == 4 * (n + 1));
    let at = |w: &mut Walk<'_, C>, k: usize, t: f64| match seeds {
        Some(s) => Ok(w.view_of(
            t,
            from_wxyz([s[4 * k], s[4 * k + 1], s[4 * k + 2], s[4 * k + 3]]),
        )),
        None => w.view(t),
    };
    let mut prev = at(&mut w, 0, t0)?;
    w.last = prev.p;
    for k in 1..=n {
        let t = if k == n {
            t1
        } else {
            t0 + (t1 - t0) * (k as f64 / n as f64)
        };
        let next = at(&mut w, k, t)?;
        w.refine(&prev, &next, 0)?;
        prev = next;
    }
    Ok(())
}

/// The rotation of R⁴ by angles (radians) in the coordinate planes wx, wy, wz, xy, xz, yz,
/// applied in that order (wx first).
pub fn rotation_from_angles(angles: &[f64; 6]) -> Result<Rotation4, CurveError> {
    const PLANES: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
    let mut r = Rotation4::IDENTITY;
    for (&(a, b), &angle) in PLANES.iter().zip(angles) {
        if angle != 0.0 {
            r = Rotation4::plane(a, b, angle)?.after(&r);
        } else {
            Rotation4::plane(a, b, angle)?;
        }
    }
    Ok(r)
}

/// The point of S³ shown at `p` when the current image of `current` is being moved there:
/// the inverse of the stereographic projections (defined on all of R³); for `w0`, the point
/// keeps its hidden (fourth, after rotation) component h — p is put on the sphere of radius
/// √(1 − h²) — so that dragging moves it within its slice (for the thesis's data, h = 0: the
/// unit sphere). `None` for non-finite p.
pub fn unproject_drag(projector: &Projector, current: DQuat, p: DVec3) -> Option<DQuat> {
    if !p.is_finite() {
        return None;
    }
    let rotated = match projector.projection {
        Projection::DropFourth => {
            let cur = projector.rotation.apply(current);
            let h = cur.z.clamp(-1.0, 1.0);
            let rho = (1.0 - h * h).max(0.0).sqrt();
            let r = p.length();
            if rho > 1e-3 {
                let dir = if r > 0.0 {
                    p / r
                } else {
                    DVec3::new(cur.w, cur.x, cur.y).normalize_or(DVec3::X)
                };
                let v = dir * rho;
                from_wxyz([v.x, v.y, v.z, h])
            } else {
                // A point at the hidden pole: leave its slice, staying on the side of h.
                let v = if r > 1.0 { p / r } else { p };
                let z = (1.0 - v.length_squared()).max(0.0).sqrt();
                from_wxyz([v.x, v.y, v.z, if h < 0.0 { -z } else { z }])
            }
        }
        _ => projector.projection.unproject(p)?,
    };
    crate::sphere::quat::try_normalize(projector.rotation.inverse().apply(rotated))
}

// ---------------------------------------------------------------------------------------
// The sampler
// ---------------------------------------------------------------------------------------

/// Samples one S³ curve into reusable buffers (see the module doc).
#[wasm_bindgen]
pub struct S3Sampler {
    kind: Kind,
    count: usize,
    points_in: Vec<f64>,
    params_in: Vec<f64>,
    tangent_scale: f64,
    projector: Projector,
    grid_dirty: bool,
    scratch: Vec<DQuat>,
    next_points: Vec<DQuat>,
    lambdas: Vec<[f64; 3]>,
    curve: Option<S3Curve>,
    line: Vec<f32>,
    polygon: Vec<f32>,
    /// The points and projector `polygon` was drawn for (it depends on nothing else: a change
    /// of shape parameters leaves it as it is).
    polygon_of: (Vec<DQuat>, Option<Projector>),
    net: Vec<f32>,
    grid: Vec<f32>,
    control: Vec<f32>,
    quats: Vec<f64>,
    omega: Vec<f32>,
    knots: Vec<f64>,
    key_times: Vec<f64>,
    g1: Vec<f64>,
    probe: [f64; PROBE_LEN],
    norm_error: f64,
    max_omega: f64,
    stats: LineStats,
    warning_count: usize,
}

impl Default for S3Sampler {
    fn default() -> Self {
        Self::new()
    }
}

impl S3Sampler {
    fn param_slice(&self) -> &[f64] {
        &self.params_in[..self.kind.param_count(self.count)]
    }

    pub(crate) fn configure_inner(
        &mut self,
        kind: Kind,
        count: usize,
    ) -> Result<usize, CurveError> {
        kind.check_points(count, MAX_S3_POINTS)?;
        self.kind = kind;
        self.count = count;
        Ok(kind.param_count(count))
    }

    pub(crate) fn set_projection_inner(&mut self, projection: Projection) {
        if self.projector.projection != projection {
            self.projector.projection = projection;
            self.grid_dirty = true;
        }
    }

    pub(crate) fn set_rotation_inner(&mut self, rotation: Rotation4) {
        if self.projector.rotation != rotation {
            self.projector.rotation = rotation;
            self.grid_dirty = true;
        }
    }

    pub(crate) fn set_clip_inner(&mut self, clip: f64, chord: f64) -> Result<(), CurveError> {
        for (param, value) in [("clip radius", clip), ("max chord", chord)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(CurveError::ParamOutOfRange {
                    param: param.to_owned(),
                    value,
                    min: f64::MIN_POSITIVE,
                    max: f64::MAX,
                });
            }
        }
        if self.projector.options.clip_radius != clip || self.projector.options.max_chord != chord {
            self.projector.options.clip_radius = clip;
            self.projector.options.max_chord = chord;
            self.grid_dirty = true;
        }
        Ok(())
    }

    pub(crate) fn set_tangent_scale_inner(&mut self, s: f64) -> Result<(), CurveError> {
        if !(0.0..=MAX_TANGENT_SCALE).contains(&s) {
            return Err(CurveError::ParamOutOfRange {
                param: "tangent scale s".to_owned(),
                value: s,
                min: 0.0,
                max: MAX_TANGENT_SCALE,
            });
        }
        self.tangent_scale = s;
        Ok(())
    }

    /// Reads and validates the inputs and builds the curve; on error nothing changes.
    pub(crate) fn rebuild(&mut self) -> Result<(), CurveError> {
        let kind = self.kind;
        check_params(kind, self.count, self.param_slice())?;
        // Read into the spare buffer: the current points stay with the current curve until
        // the new one is built.
        self.next_points.clear();
        for i in 0..self.count {
            let c = &self.points_in[4 * i..4 * i + 4];
            self.next_points.push(normalize(
                from_wxyz([c[0], c[1], c[2], c[3]]),
                kind.what(),
                i,
            )?);
        }
        let pc = kind.param_count(self.count);
        let curve = S3Curve::build(
            kind,
            &self.next_points,
            &self.params_in[..pc],
            self.tangent_scale,
            &mut self.lambdas,
        )?;
        std::mem::swap(&mut self.scratch, &mut self.next_points);
        self.curve = Some(curve);
        self.warning_count = warning_count(kind, self.count, &self.params_in[..pc]);
        Ok(())
    }

    fn clear_outputs(&mut self) {
        for v in [
            &mut self.line,
            &mut self.polygon,
            &mut self.net,
            &mut self.control,
            &mut self.omega,
        ] {
            v.clear();
        }
        for v in [
            &mut self.quats,
            &mut self.knots,
            &mut self.key_times,
            &mut self.g1,
        ] {
            v.clear();
        }
        self.stats = LineStats::default();
    }

    /// Samples the built curve into the output buffers; on error they are emptied.
    pub(crate) fn sample(&mut self, samples: usize) -> Result<(), CurveError> {
        let result = self.sample_unchecked(samples);
        if result.is_err() {
            self.clear_outputs();
        }
        result
    }

    fn sample_unchecked(&mut self, samples: usize) -> Result<(), CurveError> {
        if !(MIN_S3_SAMPLES..=MAX_S3_SAMPLES).contains(&samples) {
            return Err(CurveError::CountOutOfRange {
                what: "samples",
                value: samples as i64,
                min: MIN_S3_SAMPLES,
                max: MAX_S3_SAMPLES,
            });
        }
        let Some(curve) = self.curve.as_ref() else {
            return Err(CurveError::WrongLength {
                what: "curve (call update after writing the inputs)",
                expected: 1,
                given: 0,
            });
        };
        let (t0, t1) = curve.domain();
        // Uniform samples: quaternions, |ω|, the unit-norm error.
        self.quats.clear();
        self.omega.clear();
        self.norm_error = 0.0;
        self.max_omega = 0.0;
        for k in 0..samples {
            let t = if k + 1 == samples {
                t1
            } else {
                t0 + (t1 - t0) * (k as f64 / (samples - 1) as f64)
            };
            let (q, d) = curve.point_and_derivative(t)?;
            self.quats.extend_from_slice(&to_wxyz(q));
            let omega = mul(conj(q), d);
            let w = DVec3::new(omega.x, omega.y, omega.z).length();
            self.omega.push(f32s(w));
            self.max_omega = self.max_omega.max(w);
            self.norm_error = self.norm_error.max((q.length() - 1.0).abs());
        }
        // The projected curve.
        self.line.clear();
        self.stats = LineStats::default();
        sample_line_seeded(
            curve,
            samples - 1,
            Some(&self.quats),
            &self.projector,
            &mut self.line,
            &mut self.stats,
        )?;
        // Control polygon (great arcs between consecutive input points) and nets.
        let mut scratch_stats = LineStats::default();
        if self.polygon_of.1 != Some(self.projector) || self.polygon_of.0 != self.scratch {
            self.polygon_of.1 = None;
            self.polygon.clear();
            for (i, w) in self.scratch.windows(2).enumerate() {
                let arc = Arc(GreatArc::new_unit(w[0], w[1], self.kind.what(), i)?);
                sample_line(
                    &arc,
                    ARC_SAMPLES,
                    &self.projector,
                    &mut self.polygon,
                    &mut scratch_stats,
                )?;
            }
            self.polygon_of.0.clone_from(&self.scratch);
            self.polygon_of.1 = Some(self.projector);
        }
        self.net.clear();
        let mut net_arc =
            |a: DQuat, b: DQuat, i: usize, out: &mut Vec<f32>| -> Result<(), CurveError> {
                let arc = Arc(GreatArc::new_unit(a, b, "net points", i)?);
                sample_line(&arc, ARC_SAMPLES, &self.projector, out, &mut scratch_stats)
            };
        match curve {
            S3Curve::Bezier(c) => {
                for (i, w) in c.elevated_points().windows(2).enumerate() {
                    net_arc(w[0], w[1], i, &mut self.net)?;
                }
            }
            S3Curve::Spline(c) => {
                for (s, seg) in c.segments().iter().enumerate() {
                    for w in seg.control_points().windows(2) {
                        net_arc(w[0], w[1], s, &mut self.net)?;
                    }
                }
            }
            S3Curve::Cumulative(_) => {}
        }
        // Projected control points.
        self.control.clear();
        for q in &self.scratch {
            match self.projector.view(*q) {
                Some(p) => self
                    .control
                    .extend_from_slice(&[f32s(p.x), f32s(p.y), f32s(p.z), 1.0]),
                None => self.control.extend_from_slice(&[0.0, 0.0, 0.0, 0.0]),
            }
        }
        // Knots, keyframe times, G¹ residuals.
        self.knots.clear();
        self.key_times.clear();
        self.g1.clear();
        match curve {
            S3Curve::Spline(c) => {
                self.knots.extend_from_slice(c.knots());
                let end = t1;
                for k in c.knots() {
                    self.key_times.push(if end > 0.0 { k / end } else { 0.0 });
                }
                for j in 1..c.segment_count() {
                    self.g1.push(g1_residual(c, j)?);
                }
            }
            _ => {
                let count = self.scratch.len();
                let n = (count - 1) as f64;
                for i in 0..count {
                    self.key_times.push(i as f64 / n);
                }
            }
        }
        if self.grid_dirty {
            self.build_grid()?;
        }
        Ok(())
    }

    fn build_grid(&mut self) -> Result<(), CurveError> {
        self.grid.clear();
        match self.projector.projection {
            Projection::DropFourth => {
                // The unit sphere S² of R³ (where the thesis's data lie): latitude circles
                // around the vertical axis and meridians every 30°.
                let step = TAU / WIREFRAME_SEGMENTS as f64;
                for lat in [-60.0f64, -30.0, 0.0, 30.0, 60.0] {
                    let (s, c) = lat.to_radians().sin_cos();
                    for k in 0..WIREFRAME_SEGMENTS {
                        let (a, b) = (k as f64 * step, (k + 1) as f64 * step);
                        let p = |u: f64| DVec3::new(c * u.cos(), s, c * u.sin());
                        push_segment(&mut self.grid, p(a), p(b));
                    }
                }
                for m in 0..6 {
                    let phi = m as f64 * TAU / 12.0;
                    let (sp, cp) = phi.sin_cos();
                    for k in 0..WIREFRAME_SEGMENTS {
                        let (a, b) = (k as f64 * step, (k + 1) as f64 * step);
                        let p = |u: f64| DVec3::new(cp * u.cos(), u.sin(), sp * u.cos());
                        push_segment(&mut self.grid, p(a), p(b));
                    }
                }
            }
            _ => {
                // The six great circles of the coordinate planes of R⁴, rotated and projected:
                // without rotation, those through the pole are the three axes and the others
                // the unit circles of the coordinate planes of R³.
                let mut stats = LineStats::default();
                for (a, b) in [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)] {
                    let c = PlaneCircle { a, b };
                    sample_line(
                        &c,
                        CIRCLE_SAMPLES,
                        &self.projector,
                        &mut self.grid,
                        &mut stats,
                    )?;
                }
            }
        }
        self.grid_dirty = false;
        Ok(())
    }

    pub(crate) fn evaluate_at_inner(&mut self, fraction: f64) -> Result<(), CurveError> {
        check_parameter(fraction, "curve position (fraction of the domain)")?;
        let curve = self.curve.as_ref().ok_or(CurveError::WrongLength {
            what: "curve (call update first)",
            expected: 1,
            given: 0,
        })?;
        let (t0, t1) = curve.domain();
        let t = t0 + (t1 - t0) * fraction.clamp(0.0, 1.0);
        let (q, d) = curve.point_and_derivative(t)?;
        let omega = mul(conj(q), d);
        let (p, visible) = match self.projector.view(q) {
            Some(p) => (p, 1.0),
            None => (DVec3::ZERO, 0.0),
        };
        self.probe = [
            q.w,
            q.x,
            q.y,
            q.z,
            p.x,
            p.y,
            p.z,
            visible,
            DVec3::new(omega.x, omega.y, omega.z).length(),
            t,
        ];
        Ok(())
    }

    fn point_in(&self, index: usize) -> DQuat {
        let c = &self.points_in[4 * index..4 * index + 4];
        crate::sphere::quat::try_normalize(from_wxyz([c[0], c[1], c[2], c[3]]))
            .unwrap_or(DQuat::IDENTITY)
    }

    pub(crate) fn move_point_inner(&mut self, index: usize, p: DVec3) -> bool {
        if index >= self.count {
            return false;
        }
        match unproject_drag(&self.projector, self.point_in(index), p) {
            Some(q) => {
                self.points_in[4 * index..4 * index + 4].copy_from_slice(&to_wxyz(q));
                true
            }
            None => false,
        }
    }
}

#[wasm_bindgen]
impl S3Sampler {
    /// A sampler for a cubic Algorithm 1 curve on four identity quaternions, λ = 0, the default
    /// projection (stereographic from −1), no rotation, clip radius 12 and chord 0.03.
    #[wasm_bindgen(constructor)]
    pub fn new() -> S3Sampler {
        let mut points_in = vec![0.0; 4 * MAX_S3_POINTS];
        for c in points_in.chunks_exact_mut(4) {
            c[0] = 1.0;
        }
        S3Sampler {
            kind: Kind::Bezier,
            count: 4,
            points_in,
            params_in: vec![0.0; MAX_S3_PARAMS],
            tangent_scale: 1.0,
            projector: Projector {
                projection: Projection::default(),
                rotation: Rotation4::IDENTITY,
                options: SampleOptions {
                    initial_samples: 64,
                    max_chord: 0.03,
                    clip_radius: 12.0,
                    max_depth: 14,
                    max_evaluations: 60_000,
                },
            },
            grid_dirty: true,
            scratch: Vec::with_capacity(MAX_S3_POINTS),
            next_points: Vec::with_capacity(MAX_S3_POINTS),
            lambdas: Vec::with_capacity(MAX_S3_POINTS),
            curve: None,
            line: Vec::new(),
            polygon: Vec::new(),
            polygon_of: (Vec::with_capacity(MAX_S3_POINTS), None),
            net: Vec::new(),
            grid: Vec::new(),
            control: Vec::new(),
            quats: Vec::new(),
            omega: Vec::new(),
            knots: Vec::new(),
            key_times: Vec::new(),
            g1: Vec::new(),
            probe: [0.0; PROBE_LEN],
            norm_error: 0.0,
            max_omega: 0.0,
            stats: LineStats::default(),
            warning_count: 0,
        }
    }

    /// Chooses the kind (`bezier`, `spline`, `cumulative`) and the number of points; returns
    /// the number of shape parameters to write at `paramsPtr`. The inputs keep their values.
    pub fn configure(&mut self, kind: &str, points: u32) -> Result<usize, JsValue> {
        let kind = Kind::from_id(kind).map_err(to_js)?;
        self.configure_inner(kind, points as usize).map_err(to_js)
    }

    /// The current kind's id.
    pub fn kind(&self) -> String {
        self.kind.id().to_owned()
    }

    /// Number of points (control or data points).
    #[wasm_bindgen(js_name = pointCount)]
    pub fn point_count(&self) -> usize {
        self.count
    }

    /// Number of shape parameters of the current kind and point count.
    #[wasm_bindgen(js_name = paramCount)]
    pub fn param_count(&self) -> usize {
        self.kind.param_count(self.count)
    }

    /// Capacity of the point input, in quaternions (64).
    #[wasm_bindgen(js_name = maxPoints)]
    pub fn max_points(&self) -> usize {
        MAX_S3_POINTS
    }

    /// Pointer to the point input: 4·64 f64, wxyz per point (normalised when read).
    #[wasm_bindgen(js_name = pointsPtr)]
    pub fn points_ptr(&self) -> *const f64 {
        self.points_in.as_ptr()
    }

    /// Pointer to the parameter input: 3·64 f64 (λ1..λn; per segment λ1, λ2, λ3; or λ, μ).
    #[wasm_bindgen(js_name = paramsPtr)]
    pub fn params_ptr(&self) -> *const f64 {
        self.params_in.as_ptr()
    }

    /// Capacity of the parameter input (192).
    #[wasm_bindgen(js_name = maxParams)]
    pub fn max_params(&self) -> usize {
        MAX_S3_PARAMS
    }

    /// Sets the spline's tangent scale s ∈ [0, 4] (1: the thesis; 1/3: Catmull-Rom).
    #[wasm_bindgen(js_name = setTangentScale)]
    pub fn set_tangent_scale(&mut self, s: f64) -> Result<(), JsValue> {
        self.set_tangent_scale_inner(s).map_err(to_js)
    }

    /// Chooses the projection by id (`stereo-neg`, `stereo-pos`, `w0`).
    #[wasm_bindgen(js_name = setProjection)]
    pub fn set_projection(&mut self, id: &str) -> Result<(), JsValue> {
        let p = Projection::from_id(id).ok_or_else(|| {
            to_js(CurveError::UnknownFamily {
                id: format!("projection {id}"),
            })
        })?;
        self.set_projection_inner(p);
        Ok(())
    }

    /// The 4D rotation p ↦ l p r applied before projecting (l, r normalised).
    #[wasm_bindgen(js_name = setRotation)]
    #[allow(clippy::too_many_arguments)]
    pub fn set_rotation(
        &mut self,
        lw: f64,
        lx: f64,
        ly: f64,
        lz: f64,
        rw: f64,
        rx: f64,
        ry: f64,
        rz: f64,
    ) -> Result<(), JsValue> {
        let r = Rotation4::from_wxyz([lw, lx, ly, lz], [rw, rx, ry, rz]).map_err(to_js)?;
        self.set_rotation_inner(r);
        Ok(())
    }

    /// The 4D rotation by angles (radians) in the planes wx, wy, wz, xy, xz, yz, in that order.
    #[wasm_bindgen(js_name = setRotationAngles)]
    pub fn set_rotation_angles(
        &mut self,
        wx: f64,
        wy: f64,
        wz: f64,
        xy: f64,
        xz: f64,
        yz: f64,
    ) -> Result<(), JsValue> {
        let r = rotation_from_angles(&[wx, wy, wz, xy, xz, yz]).map_err(to_js)?;
        self.set_rotation_inner(r);
        Ok(())
    }

    /// Clip radius (points farther from the origin are not drawn) and the longest drawn
    /// segment, both > 0.
    #[wasm_bindgen(js_name = setClip)]
    pub fn set_clip(&mut self, clip_radius: f64, max_chord: f64) -> Result<(), JsValue> {
        self.set_clip_inner(clip_radius, max_chord).map_err(to_js)
    }

    /// The clip radius.
    #[wasm_bindgen(js_name = clipRadius)]
    pub fn clip_radius(&self) -> f64 {
        self.projector.options.clip_radius
    }

    /// The longest segment drawn.
    #[wasm_bindgen(js_name = maxChord)]
    pub fn max_chord(&self) -> f64 {
        self.projector.options.max_chord
    }

    /// Validates the inputs, builds the curve and samples it (`samples` uniform parameter
    /// values, 2..8192). On invalid input it throws a CurveError and keeps the previous curve
    /// and outputs; if sampling itself fails (extreme parameters), the outputs are emptied.
    pub fn update(&mut self, samples: u32) -> Result<(), JsValue> {
        self.rebuild().map_err(to_js)?;
        self.sample(samples as usize).map_err(to_js)
    }

    /// Evaluates the curve at a fraction f ∈ [0, 1] of its domain (clamped) into the probe;
    /// false (probe unchanged) before the first successful update or for a non-finite f.
    /// Returns a plain bool, not a Result, so that the player's per-frame call allocates
    /// nothing on the JS side.
    #[wasm_bindgen(js_name = evaluateAt)]
    pub fn evaluate_at(&mut self, fraction: f64) -> bool {
        self.evaluate_at_inner(fraction).is_ok()
    }

    /// Pointer to the probe, 10 f64: q(t) wxyz, its projection xyz, visible (1/0), |ω(t)|,
    /// and the parameter t itself.
    #[wasm_bindgen(js_name = probePtr)]
    pub fn probe_ptr(&self) -> *const f64 {
        self.probe.as_ptr()
    }

    /// Moves point `index` to the point of S³ shown at (x, y, z) in the current view (see
    /// [`unproject_drag`]: stereographic inverse, or for `w0` within the point's slice),
    /// writing its quaternion into the point input. False if (x, y, z) is not finite.
    #[wasm_bindgen(js_name = movePoint)]
    pub fn move_point(&mut self, index: usize, x: f64, y: f64, z: f64) -> bool {
        self.move_point_inner(index, DVec3::new(x, y, z))
    }

    /// For `w0`: the radius √(1 − h²) of the sphere in R³ on which point `index` can be
    /// dragged (h its hidden component after rotation); −1 for the stereographic projections.
    #[wasm_bindgen(js_name = hiddenRadius)]
    pub fn hidden_radius(&self, index: usize) -> f64 {
        if index >= self.count || self.projector.projection != Projection::DropFourth {
            return -1.0;
        }
        let h = self
            .projector
            .rotation
            .apply(self.point_in(index))
            .z
            .clamp(-1.0, 1.0);
        (1.0 - h * h).max(0.0).sqrt()
    }

    /// The end of the parameter domain (1, or the spline's last knot t_m).
    #[wasm_bindgen(js_name = domainEnd)]
    pub fn domain_end(&self) -> f64 {
        self.curve.as_ref().map_or(1.0, |c| c.domain().1)
    }

    /// Largest |‖q‖ − 1| over the sampled quaternions.
    #[wasm_bindgen(js_name = normError)]
    pub fn norm_error(&self) -> f64 {
        self.norm_error
    }

    /// Largest |ω| over the samples.
    #[wasm_bindgen(js_name = maxOmega)]
    pub fn max_omega(&self) -> f64 {
        self.max_omega
    }

    /// Number of separate polylines of the projected curve (more than 1 where it was split).
    pub fn runs(&self) -> usize {
        self.stats.runs
    }

    /// The longest segment of the projected curve.
    #[wasm_bindgen(js_name = longestSegment)]
    pub fn longest_segment(&self) -> f64 {
        self.stats.longest
    }

    /// Curve evaluations of the projected curve (last update).
    pub fn evaluations(&self) -> usize {
        self.stats.evaluations
    }

    /// Number of parameters outside their non-negativity box (last successful update).
    #[wasm_bindgen(js_name = warningCount)]
    pub fn warning_count(&self) -> usize {
        self.warning_count
    }

    /// The messages for those parameters (allocates: call when the count is > 0).
    pub fn warnings(&self) -> Vec<String> {
        warnings(self.kind, self.count, self.param_slice())
    }

    /// The labels of the parameters [`S3Sampler::warnings`] speaks of, in the same order
    /// (allocates: call when the count is > 0), for messages composed in another language.
    #[wasm_bindgen(js_name = warningLabels)]
    pub fn warning_labels(&self) -> Vec<String> {
        warning_fields(self.kind, self.count, self.param_slice())
            .into_iter()
            .map(|w| w.label)
            .collect()
    }

    /// Five values per warning, in the order of [`S3Sampler::warnings`]: value, min, max of
    /// the non-negativity box, and the index i and value of the slerp weight w_i that leaves
    /// [0, 1] (NaN, NaN for the cumulative curve).
    #[wasm_bindgen(js_name = warningValues)]
    pub fn warning_values(&self) -> Vec<f64> {
        let mut out = Vec::new();
        for w in warning_fields(self.kind, self.count, self.param_slice()) {
            let (i, wi) = w
                .weight
                .map_or((f64::NAN, f64::NAN), |(i, x)| (i as f64, x));
            out.extend_from_slice(&[w.value, w.min, w.max, i, wi]);
        }
        out
    }
}

buffer_views!(S3Sampler {
    "Pointer to the projected curve in segment layout (f32, 6 per segment)."
    line: f32 => line_ptr linePtr, line_len lineLen;
    "Pointer to the control polygon (great arcs between consecutive points), segment layout."
    polygon: f32 => polygon_ptr polygonPtr, polygon_len polygonLen;
    "Pointer to the nets (segment layout): Algorithm 1's elevated points Q⁰_0..Q⁰_{n+1}, or each spline segment's [q_i, v_i, ω_{i+1}, q_{i+1}]; empty for the cumulative curve."
    net: f32 => net_ptr netPtr, net_len netLen;
    "Pointer to the reference grid (segment layout): the unit sphere S² for `w0`, six rotated projected great circles for the stereographic projections."
    grid: f32 => grid_ptr gridPtr, grid_len gridLen;
    "Pointer to the projected points: 4 f32 each, x, y, z, visible (0: at the pole or beyond the clip radius, then x = y = z = 0)."
    control: f32 => control_ptr controlPtr, control_len controlLen;
    "Pointer to the sampled quaternions q(t_k), wxyz f64, at the uniform parameters t_k = t_0 + (t_end − t_0)·k/(samples − 1) (not rotated: the curve itself)."
    quats: f64 => quats_ptr quatsPtr, quats_len quatsLen;
    "Pointer to |ω(t_k)| (f32, one per sample), ω = q⁻¹q′ (the body turns at 2|ω|)."
    omega: f32 => omega_ptr omegaPtr, omega_len omegaLen;
    "Pointer to the spline's chord-length knots t_0..t_m (f64; empty for other kinds)."
    knots: f64 => knots_ptr knotsPtr, knots_len knotsLen;
    "Pointer to the keyframe times as fractions of the domain (f64, one per point): the knots t_i/t_m for a spline; i/(count − 1) for the other kinds."
    key_times: f64 => key_times_ptr keyTimesPtr, key_times_len keyTimesLen;
    "Pointer to the G¹ residual (radians) at each interior spline joint (f64; −1 where a tangent vanishes and the angle is undefined)."
    g1: f64 => g1_ptr g1Ptr, g1_len g1Len;
});

// ---------------------------------------------------------------------------------------
// Stateless functions
// ---------------------------------------------------------------------------------------

/// Largest |t| accepted: beyond [0, 1] the curves extrapolate along their great circles (and
/// the spline clamps), but for huge t the cumulative curve's polynomial exponents overflow to
/// NaN (found by the fuzz suite) — and such extrapolation means nothing anyway.
const MAX_ABS_T: f64 = 1e3;

/// The bound on |t| for a curve: 10³, or twice the end of its domain where that is larger
/// (a spline's chord-length domain grows with its keyframes: ≈ 10⁴ for 4096 of them).
pub(crate) fn t_bound(c: &S3Curve) -> f64 {
    let (a, b) = c.domain();
    MAX_ABS_T.max(2.0 * a.abs().max(b.abs()))
}

pub(crate) fn check_ts(ts: &[f64], bound: f64) -> Result<(), CurveError> {
    if let Some(index) = ts.iter().position(|t| !t.is_finite()) {
        return Err(CurveError::NotFinite {
            what: "parameter values t",
            index,
        });
    }
    match ts.iter().find(|t| t.abs() > bound) {
        Some(t) => Err(CurveError::ParamOutOfRange {
            param: "t".into(),
            value: *t,
            min: -bound,
            max: bound,
        }),
        None => Ok(()),
    }
}

/// The curve of the stateless API (points flat wxyz).
pub fn curve_from_flat(
    kind: &str,
    points: &[f64],
    params: &[f64],
    s: f64,
) -> Result<S3Curve, CurveError> {
    let kind = Kind::from_id(kind)?;
    if !points.len().is_multiple_of(4) {
        return Err(CurveError::WrongLength {
            what: "quaternion components (4 per point, wxyz)",
            expected: points.len().div_ceil(4) * 4,
            given: points.len(),
        });
    }
    let count = points.len() / 4;
    kind.check_points(count, MAX_DATA_POINTS)?;
    check_params(kind, count, params)?;
    let pts = unit_points_from_wxyz(points, kind.what())?;
    if kind == Kind::Spline && !(0.0..=MAX_TANGENT_SCALE).contains(&s) {
        return Err(CurveError::ParamOutOfRange {
            param: "tangent scale s".to_owned(),
            value: s,
            min: 0.0,
            max: MAX_TANGENT_SCALE,
        });
    }
    S3Curve::build(kind, &pts, params, s, &mut Vec::new())
}

fn quat_arg(a: &[f64], what: &'static str, index: usize) -> Result<DQuat, CurveError> {
    if a.len() != 4 {
        return Err(CurveError::WrongLength {
            what,
            expected: 4,
            given: a.len(),
        });
    }
    Ok(from_wxyz([a[0], a[1], a[2], a[3]])).and_then(|q| normalize(q, what, index))
}

/// The 4D rotation from 8 values (l wxyz, r wxyz), or the identity for none.
pub fn rotation_arg(rotation: &[f64]) -> Result<Rotation4, CurveError> {
    match rotation.len() {
        0 => Ok(Rotation4::IDENTITY),
        8 => Rotation4::from_wxyz(
            [rotation[0], rotation[1], rotation[2], rotation[3]],
            [rotation[4], rotation[5], rotation[6], rotation[7]],
        ),
        n => Err(CurveError::WrongLength {
            what: "4D rotation (l then r, wxyz each)",
            expected: 8,
            given: n,
        }),
    }
}

fn projection_arg(id: &str) -> Result<Projection, CurveError> {
    Projection::from_id(id).ok_or_else(|| CurveError::UnknownFamily {
        id: format!("projection {id}"),
    })
}

/// A JS `Error` named `CurveError` with a `code` and the `index` of the offending entry, for
/// the two projection failures that are not [`CurveError`]s of the core.
fn projection_error(code: &str, message: String, index: usize) -> JsValue {
    let err = js_sys::Error::new(&message);
    err.set_name("CurveError");
    let _ = js_sys::Reflect::set(&err, &JsValue::from_str("code"), &JsValue::from_str(code));
    let _ = js_sys::Reflect::set(
        &err,
        &JsValue::from_str("index"),
        &JsValue::from_f64(index as f64),
    );
    err.into()
}

fn push4(out: &mut Vec<f64>, q: DQuat) {
    out.extend_from_slice(&to_wxyz(q));
}

/// Points (order 0), first (1) or second (2, cumulative only) derivatives of a curve on S³
/// at each t: 4 values (wxyz) per t. For a spline t is the global chord-length parameter
/// u ∈ [0, t_m] (clamped; see `s3Knots`); otherwise t ∈ [0, 1] (outside it extrapolates).
#[wasm_bindgen(js_name = s3Evaluate)]
pub fn s3_evaluate(
    kind: &str,
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
    ts: &[f64],
    order: u32,
) -> Result<Vec<f64>, JsValue> {
    let run = || -> Result<Vec<f64>, CurveError> {
        let c = curve_from_flat(kind, points, params, tangent_scale)?;
        if order > 2 {
            return Err(CurveError::CountOutOfRange {
                what: "derivative order",
                value: order as i64,
                min: 0,
                max: 2,
            });
        }
        check_ts(ts, t_bound(&c))?;
        let mut out = Vec::with_capacity(4 * ts.len());
        for &t in ts {
            let q = match order {
                0 => c.point(t)?,
                1 => c.derivative(t)?,
                _ => c.second_derivative(t)?,
            };
            push4(&mut out, q);
        }
        Ok(out)
    };
    run().map_err(to_js)
}

/// The Algorithm-1 curve (kind `bezier`) at `samples` uniform t ∈ [0, 1] — the fast path
/// ([`SphereBezier::sample_uniform`]: first level hoisted, one `sin_cos` per slerp), wxyz per
/// sample. Same values as `s3Evaluate` to 1e-13.
#[wasm_bindgen(js_name = s3SampleBezier)]
pub fn s3_sample_bezier(points: &[f64], params: &[f64], samples: u32) -> Result<Vec<f64>, JsValue> {
    let run = || -> Result<Vec<f64>, CurveError> {
        if !(2..=1_000_000).contains(&samples) {
            return Err(CurveError::CountOutOfRange {
                what: "samples",
                value: samples as i64,
                min: 2,
                max: 1_000_000,
            });
        }
        let pts = unit_points_from_wxyz(points, "control points")?;
        check_params(Kind::Bezier, pts.len(), params)?;
        let c = SphereBezier::new(&pts, params)?;
        let mut out = Vec::with_capacity(4 * samples as usize);
        c.sample_uniform(samples as usize, &mut out)?;
        Ok(out)
    };
    run().map_err(to_js)
}

/// The angular velocity ω(t) = q(t)⁻¹q′(t) (pure: its xyz) at each t: 3 values per t.
#[wasm_bindgen(js_name = s3AngularVelocity)]
pub fn s3_angular_velocity(
    kind: &str,
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
    ts: &[f64],
) -> Result<Vec<f64>, JsValue> {
    let run = || -> Result<Vec<f64>, CurveError> {
        let c = curve_from_flat(kind, points, params, tangent_scale)?;
        check_ts(ts, t_bound(&c))?;
        let mut out = Vec::with_capacity(3 * ts.len());
        for &t in ts {
            let w = c.angular_velocity(t)?;
            out.extend_from_slice(&[w.x, w.y, w.z]);
        }
        Ok(out)
    };
    run().map_err(to_js)
}

/// The end tangents q′(start), q′(end): 8 values (wxyz, wxyz). Algorithm 1: (3-8), (3-9) in
/// general degree; cumulative: (3+λ) q0 ln(q0⁻¹q1), (3+μ) q3 ln(q2⁻¹q3); spline: in u.
#[wasm_bindgen(js_name = s3EndTangents)]
pub fn s3_end_tangents(
    kind: &str,
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
) -> Result<Vec<f64>, JsValue> {
    let run = || -> Result<Vec<f64>, CurveError> {
        let (a, b) = curve_from_flat(kind, points, params, tangent_scale)?.end_tangents()?;
        let mut out = Vec::with_capacity(8);
        push4(&mut out, a);
        push4(&mut out, b);
        Ok(out)
    };
    run().map_err(to_js)
}

fn spline_from_flat(points: &[f64], params: &[f64], s: f64) -> Result<SphereSpline, CurveError> {
    match curve_from_flat("spline", points, params, s)? {
        S3Curve::Spline(c) => Ok(c),
        _ => unreachable!("curve_from_flat(\"spline\") builds a spline"),
    }
}

/// The spline's chord-length knots t_0 = 0 < … < t_m.
#[wasm_bindgen(js_name = s3Knots)]
pub fn s3_knots(points: &[f64], params: &[f64], tangent_scale: f64) -> Result<Vec<f64>, JsValue> {
    spline_from_flat(points, params, tangent_scale)
        .map(|c| c.knots().to_vec())
        .map_err(to_js)
}

/// The G¹ residual (radians) at each interior joint of the spline; −1 where a tangent
/// vanishes (λ1 or λ3 = −3, or s = 0) and the angle is undefined.
#[wasm_bindgen(js_name = s3G1Residuals)]
pub fn s3_g1_residuals(
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
) -> Result<Vec<f64>, JsValue> {
    let run = || -> Result<Vec<f64>, CurveError> {
        let c = spline_from_flat(points, params, tangent_scale)?;
        (1..c.segment_count()).map(|j| g1_residual(&c, j)).collect()
    };
    run().map_err(to_js)
}

fn slerp_many(
    a: &[f64],
    b: &[f64],
    ts: &[f64],
    f: fn(DQuat, DQuat, f64) -> Result<DQuat, CurveError>,
) -> Result<Vec<f64>, CurveError> {
    let a = quat_arg(a, "slerp end points", 0)?;
    let b = quat_arg(b, "slerp end points", 1)?;
    check_ts(ts, MAX_ABS_T)?;
    let mut out = Vec::with_capacity(4 * ts.len());
    for &t in ts {
        push4(&mut out, f(a, b, t)?);
    }
    Ok(out)
}

/// Slerp(a, b, t) for points of S³ at each t (no hemisphere flip; an `antipodal` error for
/// a ≈ −b): 4 values per t.
#[wasm_bindgen(js_name = s3SlerpPoints)]
pub fn s3_slerp_points(a: &[f64], b: &[f64], ts: &[f64]) -> Result<Vec<f64>, JsValue> {
    slerp_many(a, b, ts, slerp_points).map_err(to_js)
}

/// The shortest-path slerp for orientations (b replaced by −b when a·b < 0).
#[wasm_bindgen(js_name = s3SlerpOrientations)]
pub fn s3_slerp_orientations(a: &[f64], b: &[f64], ts: &[f64]) -> Result<Vec<f64>, JsValue> {
    slerp_many(a, b, ts, slerp_orientations).map_err(to_js)
}

/// Projects quaternions (normalised; rotated by `rotation` = l, r wxyz, or none) to R³:
/// 3 values per quaternion. A quaternion at the projection pole throws an error with code
/// `projection-pole` and its `index`.
#[wasm_bindgen(js_name = s3Project)]
pub fn s3_project(projection: &str, rotation: &[f64], quats: &[f64]) -> Result<Vec<f64>, JsValue> {
    let pr = projection_arg(projection).map_err(to_js)?;
    let rot = rotation_arg(rotation).map_err(to_js)?;
    let pts = unit_points_from_wxyz(quats, "quaternions").map_err(to_js)?;
    let mut out = Vec::with_capacity(3 * pts.len());
    for (i, q) in pts.iter().enumerate() {
        // Rounding in a rotation that sends a pole to −1 (s3PoleRotation) leaves the pole a
        // vector part of ~1e-17: an image beyond 1e15 is the pole.
        let p = pr.project(rot.apply(*q)).filter(|p| p.length() <= 1e15).ok_or_else(|| {
            projection_error(
                "projection-pole",
                format!("quaternion {i} lies at the pole of the {projection} projection: its image is at infinity"),
                i,
            )
        })?;
        out.extend_from_slice(&[p.x, p.y, p.z]);
    }
    Ok(out)
}

/// The inverse of [`s3_project`]: the quaternion (wxyz) shown at each point (xyz). Defined
/// on all of R³ for the stereographic projections; for `w0` on the unit ball (lifted to the
/// hemisphere z ≥ 0 before un-rotating), else a `projection-domain` error with its `index`.
#[wasm_bindgen(js_name = s3Unproject)]
pub fn s3_unproject(
    projection: &str,
    rotation: &[f64],
    points: &[f64],
) -> Result<Vec<f64>, JsValue> {
    let pr = projection_arg(projection).map_err(to_js)?;
    let rot = rotation_arg(rotation).map_err(to_js)?.inverse();
    if !points.len().is_multiple_of(3) {
        return Err(to_js(CurveError::WrongLength {
            what: "point coordinates (3 per point)",
            expected: points.len().div_ceil(3) * 3,
            given: points.len(),
        }));
    }
    let mut out = Vec::with_capacity(points.len() / 3 * 4);
    for (i, c) in points.chunks_exact(3).enumerate() {
        let q = pr.unproject(DVec3::new(c[0], c[1], c[2])).ok_or_else(|| {
            projection_error(
                "projection-domain",
                format!("point {i} is not the image of any point of S³ under the {projection} projection"),
                i,
            )
        })?;
        push4(&mut out, rot.apply(q));
    }
    Ok(out)
}

/// The rotation by angles (radians) in the planes wx, wy, wz, xy, xz, yz (in that order) as
/// p ↦ l p r: 8 values, l then r (wxyz).
#[wasm_bindgen(js_name = s3Rotation)]
pub fn s3_rotation(angles: &[f64]) -> Result<Vec<f64>, JsValue> {
    let run = || -> Result<Vec<f64>, CurveError> {
        if angles.len() != 6 {
            return Err(CurveError::WrongLength {
                what: "rotation angles (wx, wy, wz, xy, xz, yz)",
                expected: 6,
                given: angles.len(),
            });
        }
        let mut a = [0.0; 6];
        a.copy_from_slice(angles);
        let r = rotation_from_angles(&a)?;
        let mut out = Vec::with_capacity(8);
        push4(&mut out, r.left());
        push4(&mut out, r.right());
        Ok(out)
    };
    run().map_err(to_js)
}

/// The ranges of the shape parameters of `kind` on `points` points: 4 values per parameter,
/// [box min, box max, hard min, hard max].
#[wasm_bindgen(js_name = s3ParamRanges)]
pub fn s3_param_ranges(kind: &str, points: u32) -> Result<Vec<f64>, JsValue> {
    let run = || -> Result<Vec<f64>, CurveError> {
        let kind = Kind::from_id(kind)?;
        let count = points as usize;
        kind.check_points(count, MAX_DATA_POINTS)?;
        let mut out = Vec::new();
        for k in 0..kind.param_count(count) {
            let r = param_range(kind, count, k);
            out.extend_from_slice(&[r.min, r.max, r.hard_min, r.hard_max]);
        }
        Ok(out)
    };
    run().map_err(to_js)
}

/// Warnings for valid parameters outside their non-negativity box (empty when none).
#[wasm_bindgen(js_name = s3ParamWarnings)]
pub fn s3_param_warnings(kind: &str, points: u32, params: &[f64]) -> Result<Vec<String>, JsValue> {
    let run = || -> Result<Vec<String>, CurveError> {
        let kind = Kind::from_id(kind)?;
        let count = points as usize;
        kind.check_points(count, MAX_DATA_POINTS)?;
        check_params(kind, count, params)?;
        Ok(warnings(kind, count, params))
    };
    run().map_err(to_js)
}

fn json_quats(out: &mut String, points: &[[f64; 4]]) {
    out.push('[');
    for (i, p) in points.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        json_list(out, p);
    }
    out.push(']');
}

fn json_list(out: &mut String, v: &[f64]) {
    out.push('[');
    for (i, x) in v.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        out.push_str(&super::num(*x));
    }
    out.push(']');
}

/// The data of the thesis's examples 1–3 (3.3) as JSON, scalar-first and *as printed* (not
/// normalised): `{"example1": {"points": [[w,x,y,z],…], "sets": [{"name": "A", "lambdas":
/// [λ1,λ2,λ3]}, …]}, "example2": …, "example3": {"points": …, "sets": [{"name": "A",
/// "segments": [[λ1,λ2,λ3], …]}, …]}}` (both readings of 1 B and 2 B; Example 3's sets are
/// ours, the thesis gives none).
#[wasm_bindgen(js_name = s3Examples)]
pub fn s3_examples() -> String {
    let mut s = String::from("{");
    for (key, points, sets) in [
        (
            "example1",
            &examples::EXAMPLE1_POINTS,
            &examples::EXAMPLE1_SETS,
        ),
        (
            "example2",
            &examples::EXAMPLE2_POINTS,
            &examples::EXAMPLE2_SETS,
        ),
    ] {
        s.push_str(&format!("\"{key}\":{{\"points\":"));
        json_quats(&mut s, points);
        s.push_str(",\"sets\":[");
        for (i, set) in sets.iter().enumerate() {
            if i > 0 {
                s.push(',');
            }
            s.push_str(&format!("{{\"name\":\"{}\",\"lambdas\":", set.name));
            json_list(&mut s, &set.lambdas);
            s.push('}');
        }
        s.push_str("]},");
    }
    s.push_str("\"example3\":{\"points\":");
    json_quats(&mut s, &examples::EXAMPLE3_POINTS);
    s.push_str(",\"sets\":[");
    for (i, (name, segs)) in [
        ("A", &examples::EXAMPLE3_A),
        ("B", &examples::EXAMPLE3_B),
        ("C", &examples::EXAMPLE3_C),
    ]
    .into_iter()
    .enumerate()
    {
        if i > 0 {
            s.push(',');
        }
        s.push_str(&format!("{{\"name\":\"{name}\",\"segments\":["));
        for (k, l) in segs.iter().enumerate() {
            if k > 0 {
                s.push(',');
            }
            json_list(&mut s, l);
        }
        s.push_str("]}");
    }
    s.push_str("]}}");
    s
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::sphere::examples::*;
    use crate::sphere::projection::sample_projected;
    use std::f64::consts::PI;

    /// From a chosen pole (the sampler given the rotation of [`s3_pole_rotation`]): dragging
    /// a point to the origin puts it at −pole and the pole's image is at infinity, whatever
    /// the caller's 4D rotation.
    #[test]
    fn sampler_projects_from_a_chosen_pole() {
        let mut s = S3Sampler::new();
        s.configure_inner(Kind::Bezier, 4).unwrap();
        let pole = crate::sphere::quat::try_normalize(from_wxyz([0.3, 0.5, -0.2, 0.8])).unwrap();
        let user = rotation_from_angles(&[0.2, -0.4, 0.1, 0.3, 0.0, 0.5]).unwrap();
        s.set_rotation_inner(user.with_pole(pole * 2.0).unwrap());
        assert!(s.move_point_inner(0, DVec3::ZERO));
        assert!((s.point_in(0) + pole).length() < 1e-14, "{}", s.point_in(0));
        assert!(s.projector.view(pole).is_none_or(|p| p.length() > 1e12));
        assert!(s.projector.view(-pole).unwrap().length() < 1e-14);
        // Another point keeps its image through unproject/project.
        assert!(s.move_point_inner(1, DVec3::new(0.4, -1.2, 2.0)));
        let p = s.projector.view(s.point_in(1)).unwrap();
        assert!((p - DVec3::new(0.4, -1.2, 2.0)).length() < 1e-13);
    }

    fn write_points(s: &mut S3Sampler, pts: &[[f64; 4]]) {
        for (i, p) in pts.iter().enumerate() {
            s.points_in[4 * i..4 * i + 4].copy_from_slice(p);
        }
    }

    fn segments_of(runs: &[Vec<DVec3>]) -> Vec<f32> {
        let mut out = Vec::new();
        for run in runs {
            for w in run.windows(2) {
                push_segment(&mut out, w[0], w[1]);
            }
        }
        out
    }

    fn example3_sampler() -> S3Sampler {
        let mut s = S3Sampler::new();
        s.configure_inner(Kind::Spline, 6).unwrap();
        write_points(&mut s, &EXAMPLE3_POINTS);
        for (i, l) in EXAMPLE3_C.iter().enumerate() {
            s.params_in[3 * i..3 * i + 3].copy_from_slice(l);
        }
        s
    }

    /// Points on the great circle of 1 and i at 0°, 100°, 200°, 300°: the curve stays in it
    /// and passes through the pole −1 of the default projection.
    const THROUGH_POLE: [[f64; 4]; 4] = [
        [1.0, 0.0, 0.0, 0.0],
        [-0.17364817766693033, 0.984807753012208, 0.0, 0.0],
        [-0.9396926207859084, -0.3420201433256687, 0.0, 0.0],
        [0.5000000000000001, -0.8660254037844386, 0.0, 0.0],
    ];

    #[test]
    fn the_line_is_the_cores_adaptive_sampling() {
        let mut s = example3_sampler();
        for projection in Projection::ALL {
            for rot in [
                Rotation4::IDENTITY,
                rotation_from_angles(&[0.3, -0.2, 0.5, 0.1, 0.0, 0.7]).unwrap(),
            ] {
                s.set_projection_inner(projection);
                s.set_rotation_inner(rot);
                s.rebuild().unwrap();
                s.sample(200).unwrap();
                let o = SampleOptions {
                    initial_samples: 199,
                    ..s.projector.options
                };
                let runs =
                    sample_projected(s.curve.as_ref().unwrap(), projection, &rot, &o).unwrap();
                assert_eq!(s.line, segments_of(&runs), "{projection:?}");
                assert_eq!(s.stats.runs, runs.len());
            }
        }
        // Through the pole: split into separate runs, every segment short, every point inside.
        let mut p = S3Sampler::new();
        write_points(&mut p, &THROUGH_POLE);
        p.rebuild().unwrap();
        p.sample(256).unwrap();
        let o = SampleOptions {
            initial_samples: 255,
            ..p.projector.options
        };
        let runs = sample_projected(
            p.curve.as_ref().unwrap(),
            Projection::default(),
            &Rotation4::IDENTITY,
            &o,
        )
        .unwrap();
        assert_eq!(p.line, segments_of(&runs));
        assert!(p.stats.runs >= 2, "{} runs", p.stats.runs);
        assert!(p.stats.longest <= o.max_chord);
        for c in p.line.chunks_exact(3) {
            let v = DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64);
            assert!(v.is_finite() && v.length() <= o.clip_radius + 1e-4);
        }
        // The curve does reach the pole: its w gets to −1.
        let min_w = p
            .quats
            .chunks_exact(4)
            .map(|q| q[0])
            .fold(f64::INFINITY, f64::min);
        assert!(min_w < -0.999, "{min_w}");
    }

    #[test]
    fn outputs_are_unit_finite_and_reuse_their_buffers() {
        let mut s = example3_sampler();
        s.rebuild().unwrap();
        s.sample(300).unwrap();
        assert_eq!(s.quats.len(), 4 * 300);
        assert!(s.norm_error < 1e-12);
        assert_eq!(s.knots.len(), 6);
        assert_eq!(s.key_times.first(), Some(&0.0));
        assert_eq!(s.key_times.last(), Some(&1.0));
        assert_eq!(s.g1.len(), 4);
        assert!(s.g1.iter().all(|r| (0.0..1e-9).contains(r)), "{:?}", s.g1);
        assert_eq!(s.control.len(), 6 * CONTROL_STRIDE);
        assert!(s.control.chunks_exact(4).all(|c| c[3] == 1.0));
        assert!(!s.net.is_empty());
        for v in [&s.line, &s.polygon, &s.net, &s.grid, &s.control, &s.omega] {
            assert!(v.iter().all(|x| x.is_finite()));
        }
        // Interpolation: sample at the knots through the probe.
        for (i, f) in s.key_times.clone().iter().enumerate() {
            s.evaluate_at_inner(*f).unwrap();
            let q = from_wxyz([s.probe[0], s.probe[1], s.probe[2], s.probe[3]]);
            let d = s.scratch[i];
            assert!((q - d).length() < 1e-12, "data point {i}");
        }
        let ptrs = (
            s.line.as_ptr(),
            s.quats.as_ptr(),
            s.omega.as_ptr(),
            s.grid.as_ptr(),
        );
        s.params_in[4] = 1.5;
        s.rebuild().unwrap();
        s.sample(300).unwrap();
        s.set_projection_inner(Projection::StereographicFromOne);
        s.sample(300).unwrap();
        s.set_projection_inner(Projection::StereographicFromMinusOne);
        s.sample(300).unwrap();
        // Same sizes (up to the adaptive line, which may shrink): capacity suffices, no move.
        assert_eq!(ptrs.1, s.quats.as_ptr());
        assert_eq!(ptrs.2, s.omega.as_ptr());
        let _ = ptrs;
    }

    #[test]
    fn thesis_examples_in_the_w0_view_lie_on_the_unit_sphere() {
        for (points, sets) in [
            (&EXAMPLE1_POINTS, &EXAMPLE1_SETS),
            (&EXAMPLE2_POINTS, &EXAMPLE2_SETS),
        ] {
            for set in sets.iter() {
                let mut s = S3Sampler::new();
                write_points(&mut s, points);
                s.params_in[..3].copy_from_slice(&set.lambdas);
                s.set_projection_inner(Projection::DropFourth);
                s.rebuild().unwrap();
                s.sample(256).unwrap();
                assert!(s.quats.chunks_exact(4).all(|q| q[3].abs() < 1e-15), "z = 0");
                for c in s.line.chunks_exact(3) {
                    let r = DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64).length();
                    assert!((r - 1.0).abs() < 1e-6, "{}: {r}", set.name);
                }
                // Warnings for the sets outside the box (1B, 1D, 2D in the spec; 2B caption is inside).
                let w = s.warning_count;
                let outside = set
                    .lambdas
                    .iter()
                    .enumerate()
                    .filter(|(k, v)| outside_box(Kind::Bezier, 4, *k, **v))
                    .count();
                assert_eq!(w, outside);
            }
        }
        assert_eq!(warning_count(Kind::Bezier, 4, &EXAMPLE1_D.lambdas), 1);
        let msg = warnings(Kind::Bezier, 4, &EXAMPLE1_B_CAPTION.lambdas);
        assert_eq!(msg.len(), 1);
        assert!(
            msg[0].starts_with("λ3 = 6 is outside [-3, 1]: its slerp weight w3 = -1.25"),
            "{}",
            msg[0]
        );
    }

    #[test]
    fn dragging_stays_on_s3_and_in_its_slice() {
        let mut s = S3Sampler::new();
        write_points(&mut s, &EXAMPLE1_POINTS);
        // Stereographic: moving a point to where it is shown gives it back; anywhere is on S³.
        s.rebuild().unwrap();
        s.sample(64).unwrap();
        let q1 = s.scratch[1];
        let p = s.projector.view(q1).unwrap();
        assert!(s.move_point_inner(1, p));
        assert!((s.point_in(1) - q1).length() < 1e-12);
        assert!(s.move_point_inner(1, DVec3::new(3.0, -2.0, 7.0)));
        let c = &s.points_in[4..8];
        assert!((c.iter().map(|x| x * x).sum::<f64>().sqrt() - 1.0).abs() < 1e-15);
        assert!(!s.move_point_inner(1, DVec3::new(f64::NAN, 0.0, 0.0)));
        assert!(!s.move_point_inner(9, DVec3::ZERO));
        // w0 with a rotation: the hidden component is kept while dragging.
        let rot = rotation_from_angles(&[0.2, 0.0, 0.4, 0.0, 0.3, 0.0]).unwrap();
        s.set_projection_inner(Projection::DropFourth);
        s.set_rotation_inner(rot);
        let h0 = rot.apply(s.point_in(2)).z;
        let rho = s.hidden_radius(2);
        assert!((rho - (1.0 - h0 * h0).sqrt()).abs() < 1e-15);
        assert!(s.move_point_inner(2, DVec3::new(0.1, 2.0, -0.3)));
        let q = s.point_in(2);
        assert!((rot.apply(q).z - h0).abs() < 1e-12);
        let shown = Projection::DropFourth.project(rot.apply(q)).unwrap();
        assert!((shown.length() - rho).abs() < 1e-12);
        assert!((shown.normalize() - DVec3::new(0.1, 2.0, -0.3).normalize()).length() < 1e-12);
        s.set_projection_inner(Projection::StereographicFromOne);
        assert_eq!(s.hidden_radius(2), -1.0);
    }

    #[test]
    fn grid_circles_and_rotations() {
        let mut s = S3Sampler::new();
        s.rebuild().unwrap();
        s.sample(16).unwrap();
        assert!(!s.grid.is_empty() && s.grid.iter().all(|x| x.is_finite()));
        // Without rotation, the stereographic grid holds the unit circle of the xy-plane.
        let on_unit = s
            .grid
            .chunks_exact(3)
            .filter(|c| {
                c[2].abs() < 1e-6 && ((c[0] * c[0] + c[1] * c[1]).sqrt() - 1.0).abs() < 1e-5
            })
            .count();
        assert!(on_unit > 100, "{on_unit}");
        let n0 = s.grid.len();
        s.set_projection_inner(Projection::DropFourth);
        s.sample(16).unwrap();
        assert_eq!(s.grid.len(), 6 * 11 * WIREFRAME_SEGMENTS);
        assert_ne!(s.grid.len(), n0);
        // Angles compose in order wx, wy, …: a single plane is Rotation4::plane.
        let r = rotation_from_angles(&[0.0, 0.0, PI / 2.0, 0.0, 0.0, 0.0]).unwrap();
        assert!((r.apply(DQuat::IDENTITY) - from_wxyz([0.0, 0.0, 0.0, 1.0])).length() < 1e-15);
        let two = rotation_from_angles(&[0.3, 0.0, 0.0, 0.5, 0.0, 0.0]).unwrap();
        let manual = Rotation4::plane(1, 2, 0.5)
            .unwrap()
            .after(&Rotation4::plane(0, 1, 0.3).unwrap());
        let q = from_wxyz([0.5, 0.5, -0.5, 0.5]);
        assert!((two.apply(q) - manual.apply(q)).length() < 1e-15);
    }

    #[test]
    fn invalid_inputs_keep_the_curve() {
        let mut s = example3_sampler();
        s.rebuild().unwrap();
        s.sample(100).unwrap();
        let line = s.line.clone();
        s.params_in[1] = 99.0;
        match s.rebuild() {
            Err(CurveError::ParamOutOfRange {
                param, min, max, ..
            }) => {
                assert_eq!(param, "segment 0 λ2");
                assert_eq!((min, max), (-15.0, 15.0));
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(s.line, line);
        s.params_in[1] = 0.0;
        // Antipodal consecutive data points: a typed error, the old curve stays.
        let q0 = [
            EXAMPLE3_POINTS[0][0],
            EXAMPLE3_POINTS[0][1],
            EXAMPLE3_POINTS[0][2],
            0.0,
        ];
        s.points_in[4..8].copy_from_slice(&q0.map(|x| -x));
        assert!(matches!(s.rebuild(), Err(CurveError::Antipodal { .. })));
        assert!(s.sample(100).is_ok());
        assert_eq!(s.line, line);
        assert!(s.sample(1).is_err());
        assert!(s.line.is_empty() && s.quats.is_empty());
        assert!(s.configure_inner(Kind::Cumulative, 5).is_err());
        assert!(s.configure_inner(Kind::Bezier, 12).is_err());
        assert!(s.configure_inner(Kind::Spline, 65).is_err());
        assert!(s.set_tangent_scale_inner(-0.5).is_err());
        assert!(s.set_clip_inner(0.0, 0.1).is_err());
        assert!(check_params(Kind::Cumulative, 4, &[0.0]).is_err());
        assert!(check_params(Kind::Cumulative, 4, &[-11.0, 9.0]).is_ok());
        assert!(check_params(Kind::Cumulative, 4, &[f64::NAN, 0.0]).is_err());
    }

    #[test]
    fn examples_json_holds_the_printed_data() {
        let j = s3_examples();
        assert!(
            j.starts_with("{\"example1\":{\"points\":[[12,3,1,0],[4,2,4,0],[-1,1,1,0],[-2,5,1,0]]")
        );
        assert!(j.contains("{\"name\":\"B (caption)\",\"lambdas\":[-1.2,-1,6]}"));
        assert!(j.contains("{\"name\":\"B (text)\",\"lambdas\":[1,-2,1]}"));
        assert!(j.contains("[-1.7320508075688772,1,-1,0]"));
        assert!(j.ends_with("[0.8,1.5,0.2]]}]}}"));
    }

    #[test]
    fn cumulative_curve_and_its_second_derivative() {
        let pts: Vec<DQuat> = EXAMPLE1_POINTS
            .iter()
            .map(|p| crate::sphere::quat::try_normalize(from_wxyz(*p)).unwrap())
            .collect();
        let c = S3Curve::build(Kind::Cumulative, &pts, &[0.5, -1.0], 1.0, &mut Vec::new()).unwrap();
        let (a, b) = c.end_tangents().unwrap();
        let h = 1e-5;
        let fd = (c.point(h).unwrap() - c.point(-h).unwrap()) * (0.5 / h);
        assert!((fd - a).length() < 1e-7 * (1.0 + a.length()));
        let fd = (c.point(1.0 + h).unwrap() - c.point(1.0 - h).unwrap()) * (0.5 / h);
        assert!((fd - b).length() < 1e-7 * (1.0 + b.length()));
        assert!(c.second_derivative(0.3).is_ok());
        let bz = S3Curve::build(Kind::Bezier, &pts, &[0.0; 3], 1.0, &mut Vec::new()).unwrap();
        assert!(bz.second_derivative(0.3).is_err());
    }

    #[test]
    fn seeded_lines_equal_evaluated_lines_and_the_polygon_follows_only_points_and_view() {
        let mut s = example3_sampler();
        s.rebuild().unwrap();
        s.sample(256).unwrap();
        // The line from the uniform quaternions equals the line that evaluates them itself.
        let mut unseeded = Vec::new();
        let mut stats = LineStats::default();
        sample_line(
            s.curve.as_ref().unwrap(),
            255,
            &s.projector,
            &mut unseeded,
            &mut stats,
        )
        .unwrap();
        assert_eq!(unseeded.len(), s.line.len());
        let gap = unseeded
            .iter()
            .zip(&s.line)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        assert!(gap < 1e-6, "{gap}");
        assert_eq!(stats.evaluations, s.stats.evaluations + 256);
        // A parameter change redraws the curve, not the polygon.
        let (polygon, line) = (s.polygon.clone(), s.line.clone());
        s.params_in[0] += 0.5;
        s.rebuild().unwrap();
        s.sample(256).unwrap();
        assert!(s.polygon == polygon);
        assert!(s.line != line);
        // A moved point, another projection or rotation redraws the polygon.
        s.points_in[4] = 0.9;
        s.rebuild().unwrap();
        s.sample(256).unwrap();
        assert!(s.polygon != polygon);
        let moved = s.polygon.clone();
        s.set_projection_inner(Projection::DropFourth);
        s.rebuild().unwrap();
        s.sample(256).unwrap();
        assert!(s.polygon != moved);
        let dropped = s.polygon.clone();
        s.set_rotation_inner(Rotation4::plane(0, 3, 0.4).unwrap());
        s.rebuild().unwrap();
        s.sample(256).unwrap();
        assert!(s.polygon != dropped);
    }

    #[test]
    fn spline_warnings_name_runs_of_segments_once() {
        let mut params = [0.0, 5.0, 0.0].repeat(5);
        let w = warning_fields(Kind::Spline, 6, &params);
        assert_eq!(w.len(), 1);
        assert_eq!(w[0].label, "segments 0–4 λ2");
        assert_eq!(warning_count(Kind::Spline, 6, &params), 5);
        params[3 * 2 + 1] = 4.0; // segment 2 differs: three runs
        let labels: Vec<String> = warning_fields(Kind::Spline, 6, &params)
            .into_iter()
            .map(|w| w.label)
            .collect();
        assert_eq!(
            labels,
            ["segments 0–1 λ2", "segment 2 λ2", "segments 3–4 λ2"]
        );
        let text = warnings(Kind::Spline, 6, &params);
        assert!(
            text[0].starts_with("segments 0–1 λ2 = 5 is outside [-3, 3]: its slerp weight w2"),
            "{}",
            text[0]
        );
    }
}
