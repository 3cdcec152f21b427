//! G¹ interpolating spline on S³ of shape-parameter cubic segments (thesis 3.2.2, MATH.md
//! "Joining and interpolation on S³").
//!
//! *Construction*: data q0..qm (normalised), auxiliary end points q_{−1} = q0 and
//! q_{m+1} = qm (the thesis's "端节点重复选取", repeated end points), and for i = 0..m
//!
//! ```text
//! v_i = Bisect(Double(q_{i−1}, q_i), q_{i+1})        after q_i,
//! ω_i = normalize(Double(v_i, q_i))                  before q_i,
//! v_i ← Slerp(q_i, v_i, s),  ω_i ← Slerp(q_i, ω_i, s)     (tangent scale s; s = 1 thesis),
//! segment i = Algorithm 1, n = 3, on [q_i, v_i, ω_{i+1}, q_{i+1}] with its own (λ1, λ2, λ3).
//! ```
//!
//! Double(p, q) = 2(p·q)q − p, Bisect(p, q) = (p+q)/‖p+q‖. s = 1/3 gives Catmull-Rom-sized
//! tangents; s = 1 (the thesis) about three times that.
//!
//! *End conditions*: with q_{−1} = q0, Double(q0, q0) = q0, so v_0 is the arc midpoint of q0
//! and q1; with q_{m+1} = qm, ω_m is the arc midpoint of q_{m−1} and qm. The end tangents
//! therefore point along the first and last chords' great circles, with half their arc
//! lengths (times s and (3+λ)).
//!
//! *Interpolation*: q(t_i) = q_i. *Continuity*: G¹ at every joint for any per-segment λ with
//! λ1, λ3 > −3 (Theorem 1): q_i is the arc midpoint of ω_i and v_i, so the two end tangents
//! (3+λ3⁽ⁱ⁻¹⁾) q_i ln(ω_i⁻¹q_i) and (3+λ1⁽ⁱ⁾) q_i ln(q_i⁻¹v_i) are parallel, with length ratio
//! μ_i = (3+λ1⁽ⁱ⁾)/(3+λ3⁽ⁱ⁻¹⁾) in local parameters. [`SphereSpline::g1_residual`] measures
//! the angle between them. C¹ would also need λ1⁽ⁱ⁾ = λ3⁽ⁱ⁻¹⁾ and equal knot spans.
//! *Where G¹ fails*: λ1⁽ⁱ⁾ < −3 or λ3⁽ⁱ⁻¹⁾ < −3 reverses that side's tangent (a cusp at q_i,
//! residual π), and so does an elevated end leg (3+λ)/4·∠(q_i, v_i) that the extrapolation
//! carries past π (λ1 = 9 with ∠ > 60°, see [`super::bezier`]): Theorem 1 assumes both
//! legs shorter than π. Both sides reversed is G¹ again. The residual is measured, not assumed.
//!
//! *Parametrization*: chord-length knots t0 = 0, t_{i+1} = t_i + ‖q_{i+1} − q_i‖, local
//! τ = (u − t_i)/(t_{i+1} − t_i); knots only reparametrise. A segment between two equal data
//! points has a zero span: the global parameter skips it (it is still reachable by
//! [`SphereSpline::point_local`]).
//!
//! *Usage*:
//! ```
//! use shape_splines::sphere::examples::EXAMPLE3_POINTS;
//! use shape_splines::sphere::quat::from_wxyz;
//! use shape_splines::sphere::spline::SphereSpline;
//! use shape_splines::sphere::SphereCurve;
//! let data: Vec<_> = EXAMPLE3_POINTS.iter().map(|p| from_wxyz(*p)).collect();
//! let s = SphereSpline::new(&data, &[[0.0; 3]; 5], 1.0).unwrap();
//! let q2 = s.point(s.knots()[2]).unwrap();
//! assert!((q2 - s.data_points()[2]).length() < 1e-12);
//! assert!(s.g1_residuals().unwrap().iter().all(|r| r.unwrap() < 1e-9));
//! ```

use glam::DQuat;

use super::bezier::SphereBezier;
use super::quat::{normalize, normalize_all};
use super::slerp::{angle_between, bisect, check_parameter, double, GreatArc};
use super::SphereCurve;
use crate::error::CurveError;

/// Most data points a spline takes.
pub const MAX_DATA_POINTS: usize = 4096;

/// Largest tangent scale s (hard range [0, 4]).
pub const MAX_TANGENT_SCALE: f64 = 4.0;

/// The tangent scale s must lie in [0, [`MAX_TANGENT_SCALE`]] (NaN does not).
pub fn check_tangent_scale(s: f64) -> Result<(), CurveError> {
    if !(0.0..=MAX_TANGENT_SCALE).contains(&s) {
        return Err(CurveError::ParamOutOfRange {
            param: "tangent scale s".to_owned(),
            value: s,
            min: 0.0,
            max: MAX_TANGENT_SCALE,
        });
    }
    Ok(())
}

/// Below this ratio of the shorter to the longer tangent at a joint, a tangent counts as
/// vanishing and the joint angle is undefined.
const VANISHING_TANGENT: f64 = 1e-10;

const ZERO: DQuat = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);

/// The inner Bézier points of 3.2.2 on unit data q0..qm (m ≥ 1) with tangent scale s,
/// indexed as in the thesis, i = 0..m (the auxiliary q_{−1} = q0, q_{m+1} = qm):
///
/// ```text
/// v_i = Bisect(Double(q_{i−1}, q_i), q_{i+1})       ω_i = normalize(Double(v_i, q_i)),
/// v_i ← Slerp(q_i, v_i, s),  ω_i ← Slerp(q_i, ω_i, s),
/// ```
///
/// returned as (v, ω). Segment i uses v_i and ω_{i+1}; v_m and ω_0 are computed by the same
/// formulas but used by no segment.
///
/// Errors: [`CurveError::Antipodal`] (data points i, i+1) where an arc of the construction
/// is antipodal, [`CurveError::ZeroNorm`] for a vanishing Double.
pub fn inner_bezier_points(q: &[DQuat], s: f64) -> Result<(Vec<DQuat>, Vec<DQuat>), CurveError> {
    let m = q.len().saturating_sub(1);
    let antipodal = |i: usize| CurveError::Antipodal {
        what: "spline data points (their tangent construction)",
        first: i,
        second: (i + 1).min(m),
    };
    // Auxiliary end points q_{−1} = q0, q_{m+1} = qm.
    let at = |i: isize| q[i.clamp(0, m as isize) as usize];
    let mut v = Vec::with_capacity(m + 1);
    let mut w = Vec::with_capacity(m + 1);
    for (i, &qi) in q.iter().enumerate() {
        let ii = i as isize;
        let vi = bisect(double(at(ii - 1), qi), at(ii + 1)).map_err(|_| antipodal(i))?;
        let wi = normalize(double(vi, qi), "spline inner Bézier points", i)?;
        if s == 1.0 {
            v.push(vi);
            w.push(wi);
        } else {
            let scale = |p: DQuat| {
                GreatArc::new_unit(qi, p, "spline data points", i)
                    .map(|a| a.point(s))
                    .map_err(|_| antipodal(i))
            };
            v.push(scale(vi)?);
            w.push(scale(wi)?);
        }
    }
    Ok((v, w))
}

/// A G¹ spline through q0..qm: m cubic [`SphereBezier`] segments and chord-length knots.
#[derive(Clone, Debug, PartialEq)]
pub struct SphereSpline {
    data: Vec<DQuat>,
    knots: Vec<f64>,
    segments: Vec<SphereBezier>,
    tangent_scale: f64,
}

impl SphereSpline {
    /// The spline through `data` (m+1 ≥ 2 points, normalised on entry) with one
    /// [λ1, λ2, λ3] per segment (`lambdas.len() == m`) and tangent scale `s` ∈ [0, 4].
    ///
    /// Errors: [`CurveError::CountOutOfRange`] (fewer than 2 or more than
    /// [`MAX_DATA_POINTS`] points), [`CurveError::WrongLength`] (λ count),
    /// [`CurveError::ParamOutOfRange`] (λ not finite, s outside [0, 4]),
    /// [`CurveError::NotFinite`] / [`CurveError::ZeroNorm`] (a data point),
    /// [`CurveError::Antipodal`] — data points i, i+1 whose construction meets an antipodal
    /// pair (consecutive data points antipodal, or Double(q_{i−1}, q_i) antipodal to q_{i+1}).
    pub fn new(data: &[DQuat], lambdas: &[[f64; 3]], s: f64) -> Result<Self, CurveError> {
        if !(2..=MAX_DATA_POINTS).contains(&data.len()) {
            return Err(CurveError::CountOutOfRange {
                what: "spline data points",
                value: data.len() as i64,
                min: 2,
                max: MAX_DATA_POINTS,
            });
        }
        let m = data.len() - 1;
        if lambdas.len() != m {
            return Err(CurveError::WrongLength {
                what: "spline shape parameters (one [λ1, λ2, λ3] per segment)",
                expected: m,
                given: lambdas.len(),
            });
        }
        for (i, l) in lambdas.iter().enumerate() {
            for (k, &v) in l.iter().enumerate() {
                if !v.is_finite() {
                    let (min, max) = crate::basis::gen_bernstein::range(3, k + 1);
                    return Err(CurveError::ParamOutOfRange {
                        param: format!("segment {i} λ{}", k + 1),
                        value: v,
                        min,
                        max,
                    });
                }
            }
        }
        check_tangent_scale(s)?;
        let q = normalize_all(data, "spline data points")?;
        let antipodal = |i: usize| CurveError::Antipodal {
            what: "spline data points (their tangent construction)",
            first: i,
            second: (i + 1).min(m),
        };
        let (v, w) = inner_bezier_points(&q, s)?;
        let segments = (0..m)
            .map(|i| {
                SphereBezier::new(&[q[i], v[i], w[i + 1], q[i + 1]], &lambdas[i]).map_err(|e| {
                    match e {
                        CurveError::Antipodal { .. } => antipodal(i),
                        other => other,
                    }
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let mut knots = Vec::with_capacity(m + 1);
        knots.push(0.0);
        for i in 0..m {
            knots.push(knots[i] + (q[i + 1] - q[i]).length());
        }
        Ok(Self {
            data: q,
            knots,
            segments,
            tangent_scale: s,
        })
    }

    /// The (normalised) data points q0..qm.
    pub fn data_points(&self) -> &[DQuat] {
        &self.data
    }

    /// The chord-length knots t0 = 0 < … < tm.
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The segments, segment i on [q_i, v_i, ω_{i+1}, q_{i+1}].
    pub fn segments(&self) -> &[SphereBezier] {
        &self.segments
    }

    /// The number m of segments.
    pub fn segment_count(&self) -> usize {
        self.segments.len()
    }

    /// The tangent scale s.
    pub fn tangent_scale(&self) -> f64 {
        self.tangent_scale
    }

    fn segment_at(&self, segment: usize) -> Result<&SphereBezier, CurveError> {
        self.segments
            .get(segment)
            .ok_or(CurveError::CountOutOfRange {
                what: "spline segment index",
                value: segment as i64,
                min: 0,
                max: self.segments.len() - 1,
            })
    }

    /// Segment `segment` at its local parameter t (any finite t).
    pub fn point_local(&self, segment: usize, t: f64) -> Result<DQuat, CurveError> {
        self.segment_at(segment)?.point(t)
    }

    /// d/dt of segment `segment` at its local parameter t.
    pub fn derivative_local(&self, segment: usize, t: f64) -> Result<DQuat, CurveError> {
        Ok(self.segment_at(segment)?.point_and_derivative(t)?.1)
    }

    /// The segment and local parameter of the global parameter u, clamped to [t0, tm].
    /// Zero-span segments are skipped; the span (0 only if all data points coincide) is
    /// returned too.
    pub fn locate(&self, u: f64) -> Result<(usize, f64, f64), CurveError> {
        check_parameter(u, "spline parameter u")?;
        let m = self.segments.len();
        let u = u.max(0.0).min(self.knots[m]); // not `clamp`: its NaN assert formats floats
        let mut i = self
            .knots
            .partition_point(|&k| k <= u)
            .saturating_sub(1)
            .min(m - 1);
        while i > 0 && self.knots[i + 1] <= self.knots[i] {
            i -= 1;
        }
        let span = self.knots[i + 1] - self.knots[i];
        let tau = if span > 0.0 {
            ((u - self.knots[i]) / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        Ok((i, tau, span))
    }

    /// The point at the global (chord-length) parameter u ∈ [t0, tm] (clamped).
    pub fn point_global(&self, u: f64) -> Result<DQuat, CurveError> {
        let (i, tau, _) = self.locate(u)?;
        self.segments[i].point(tau)
    }

    /// dq/du at the global parameter u: the local derivative divided by the span (zero if
    /// all data points coincide).
    pub fn derivative_global(&self, u: f64) -> Result<DQuat, CurveError> {
        let (i, tau, span) = self.locate(u)?;
        if span > 0.0 {
            Ok(self.segments[i].point_and_derivative(tau)?.1 * (1.0 / span))
        } else {
            Ok(ZERO)
        }
    }

    /// The incoming and outgoing local tangents at interior joint i (1 ≤ i ≤ m−1): q′ of
    /// segment i−1 at 1 and of segment i at 0, from the differentiated de Casteljau recursion
    /// (not from the end-tangent formula, so that the G¹ check is independent of Theorem 1).
    pub fn joint_tangents(&self, joint: usize) -> Result<(DQuat, DQuat), CurveError> {
        let m = self.segments.len();
        if joint == 0 || joint >= m {
            return Err(CurveError::CountOutOfRange {
                what: "spline joint index",
                value: joint as i64,
                min: 1,
                max: m.saturating_sub(1),
            });
        }
        let incoming = self.segments[joint - 1].point_and_derivative(1.0)?.1;
        let outgoing = self.segments[joint].point_and_derivative(0.0)?.1;
        Ok((incoming, outgoing))
    }

    /// The G¹ residual at interior joint i: the angle (radians) between the incoming and
    /// outgoing tangent directions, both projected into the tangent space of S³ at q_i.
    /// `None` if a tangent vanishes (λ1 or λ3 = −3, or s = 0), where G¹ is undefined.
    pub fn g1_residual(&self, joint: usize) -> Result<Option<f64>, CurveError> {
        let (a, b) = self.joint_tangents(joint)?;
        let q = self.data[joint];
        let (a, b) = (a - q * a.dot(q), b - q * b.dot(q));
        let (la, lb) = (a.length(), b.length());
        if la.min(lb) <= VANISHING_TANGENT * la.max(lb) || la.max(lb) == 0.0 {
            return Ok(None);
        }
        let (a, b) = (a * (1.0 / la), b * (1.0 / lb));
        Ok(Some(2.0 * (a - b).length().atan2((a + b).length())))
    }

    /// [`SphereSpline::g1_residual`] at every interior joint 1..m−1 (empty for m = 1).
    pub fn g1_residuals(&self) -> Result<Vec<Option<f64>>, CurveError> {
        (1..self.segments.len())
            .map(|i| self.g1_residual(i))
            .collect()
    }
}

/// The 3.2.2 quantities of a built spline: inner Bézier points, per-segment end tangents,
/// the joint tangent ratios μ_i and the two kinds of knots.
impl SphereSpline {
    /// The inner Bézier points (v_0..v_m, ω_0..ω_m) of [`inner_bezier_points`] on this
    /// spline's data and tangent scale: segment i is [q_i, v_i, ω_{i+1}, q_{i+1}].
    pub fn inner_points(&self) -> Result<(Vec<DQuat>, Vec<DQuat>), CurveError> {
        inner_bezier_points(&self.data, self.tangent_scale)
    }

    /// Segment i's end tangents in its local parameter τ ∈ [0, 1], (q′_i(0), q′_i(1)):
    /// (3-8), (3-9) on [q_i, v_i, ω_{i+1}, q_{i+1}], i.e. (3+λ1⁽ⁱ⁾) q_i ln(q_i⁻¹v_i) and
    /// (3+λ3⁽ⁱ⁾) q_{i+1} ln(ω_{i+1}⁻¹q_{i+1}) while the elevated end legs are shorter than π
    /// (computed from those legs, so they match the curve beyond too: [`super::bezier`]). In
    /// the global chord-length parameter u they are divided by the span t_{i+1} − t_i.
    pub fn segment_end_tangents(&self) -> Vec<(DQuat, DQuat)> {
        self.segments
            .iter()
            .map(|c| (c.start_tangent(), c.end_tangent()))
            .collect()
    }

    /// The tangent ratio μ_i at interior joint i (1 ≤ i ≤ m−1) *measured*: q′_i(0) = μ_i
    /// q′_{i−1}(1) in local parameters (Theorem 1, (3-11)), as
    /// μ_i = ⟨q′_i(0), q′_{i−1}(1)⟩/‖q′_{i−1}(1)‖² from the differentiated de Casteljau
    /// recursion ([`SphereSpline::joint_tangents`]); negative where one tangent reverses, NaN
    /// where the incoming one vanishes.
    pub fn joint_ratio_measured(&self, joint: usize) -> Result<f64, CurveError> {
        let (a, b) = self.joint_tangents(joint)?;
        let aa = a.dot(a);
        Ok(if aa > 0.0 { b.dot(a) / aa } else { f64::NAN })
    }

    /// The tangent ratio μ_i at interior joint i by its formula (3.2.2):
    /// μ_i = (3+λ1⁽ⁱ⁾)/(3+λ3⁽ⁱ⁻¹⁾), the thesis's choice μ = (λ1+3)/(λ3+3) that the
    /// construction satisfies for any tangent scale (q_i is the arc midpoint of ω_i and v_i);
    /// NaN where 3 + λ3⁽ⁱ⁻¹⁾ = 0. In the global parameter u the ratio of the tangents is
    /// μ_i (t_i − t_{i−1})/(t_{i+1} − t_i).
    pub fn joint_ratio_formula(&self, joint: usize) -> Result<f64, CurveError> {
        self.joint_tangents(joint)?;
        let l1 = self.segments[joint].basis().lambda(1);
        let l3 = self.segments[joint - 1].basis().lambda(3);
        Ok(if 3.0 + l3 == 0.0 {
            f64::NAN
        } else {
            (3.0 + l1) / (3.0 + l3)
        })
    }

    /// Arc-length knots of the keyframe polygon: t0 = 0, t_{i+1} = t_i + ∠(q_i, q_{i+1}),
    /// the great-circle angle θ_i = 2 atan2(‖q_{i+1} − q_i‖, ‖q_{i+1} + q_i‖) between
    /// consecutive data points (the geodesic chord: the length of the great arc
    /// Slerp(q_i, q_{i+1}, ·) on S³). The spline's own knots ([`SphereSpline::knots`]) are
    /// the accumulated Euclidean chords ‖q_{i+1} − q_i‖ = 2 sin(θ_i/2) of R⁴ (3.2.2,
    /// "累加弦长法"); the two agree to O(θ³) for close keyframes.
    pub fn arc_length_knots(&self) -> Vec<f64> {
        let mut k = Vec::with_capacity(self.data.len());
        k.push(0.0);
        for i in 0..self.segments.len() {
            k.push(k[i] + angle_between(self.data[i], self.data[i + 1]));
        }
        k
    }

    /// Curve-length knots: t0 = 0, t_{i+1} = t_i + L_i with L_i = ∫₀¹ ‖q′_i(τ)‖ dτ the length
    /// on S³ of segment i itself (not of its chord), by adaptive Gauss–Legendre quadrature
    /// ([`segment_length`]: 8 nodes per panel, panels halved until two levels agree to
    /// 1e-13 relative). L_i ≥ θ_i, with equality when the segment runs monotonically along
    /// the great arc of q_i, q_{i+1} (two keyframes, λ in the box).
    ///
    /// Errors: as [`SphereBezier::point_and_derivative`].
    pub fn curve_length_knots(&self) -> Result<Vec<f64>, CurveError> {
        let mut k = Vec::with_capacity(self.data.len());
        k.push(0.0);
        for (i, c) in self.segments.iter().enumerate() {
            k.push(k[i] + segment_length(c)?);
        }
        Ok(k)
    }
}

/// Gauss–Legendre nodes and weights on [−1, 1], 8 points (exact for degree 15).
const GL8: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
];

/// ∫_a^b ‖q′(τ)‖ dτ by 8-point Gauss–Legendre.
fn gl8(c: &SphereBezier, a: f64, b: f64) -> Result<f64, CurveError> {
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    let mut sum = 0.0;
    for (x, w) in GL8 {
        let speed = |t: f64| c.point_and_derivative(t).map(|(_, d)| d.length());
        sum += w * (speed(m - h * x)? + speed(m + h * x)?);
    }
    Ok(sum * h)
}

/// The length ∫₀¹ ‖q′(τ)‖ dτ of one Algorithm-1 curve on S³: adaptive Gauss–Legendre,
/// halving a panel until its two halves agree with it to 1e-13 relative (or 1e-16 absolute),
/// at most 30 levels deep. The speed is analytic except where q′ vanishes (a kink of ‖q′‖),
/// which the halving isolates.
pub fn segment_length(c: &SphereBezier) -> Result<f64, CurveError> {
    fn refine(c: &SphereBezier, a: f64, b: f64, whole: f64, depth: u32) -> Result<f64, CurveError> {
        let m = 0.5 * (a + b);
        let (l, r) = (gl8(c, a, m)?, gl8(c, m, b)?);
        if depth >= 30 || (l + r - whole).abs() <= 1e-13 * (l + r).abs().max(1e-3) {
            return Ok(l + r);
        }
        Ok(refine(c, a, m, l, depth + 1)? + refine(c, m, b, r, depth + 1)?)
    }
    let whole = gl8(c, 0.0, 1.0)?;
    refine(c, 0.0, 1.0, whole, 0)
}

impl SphereCurve for SphereSpline {
    fn domain(&self) -> (f64, f64) {
        (0.0, self.knots[self.knots.len() - 1])
    }

    fn point(&self, u: f64) -> Result<DQuat, CurveError> {
        self.point_global(u)
    }

    fn derivative(&self, u: f64) -> Result<DQuat, CurveError> {
        self.derivative_global(u)
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::sphere::bezier::tests::unit_quat;
    use crate::sphere::examples::*;
    use crate::sphere::quat::{from_wxyz, try_normalize};
    use crate::sphere::slerp::angle_between;
    use proptest::prelude::*;
    use std::f64::consts::{PI, TAU};

    /// A random walk q0..qm with steps of 0.05..1.2 rad, and λ1, λ3 ∈ [−2.9, 1],
    /// λ2 ∈ [−3, 3] per segment.
    fn spline_input() -> impl Strategy<Value = (Vec<DQuat>, Vec<[f64; 3]>)> {
        walk_with((-2.9..1.0f64, -3.0..3.0f64, -2.9..1.0f64).boxed())
    }

    /// λ1, λ3 over (−3, 9] (the hard range's part where Theorem 1 holds: 3 + λ > 0), λ2
    /// over the hard range [−15, 15], with the ends and points just above −3.
    fn wide_lambdas() -> BoxedStrategy<(f64, f64, f64)> {
        let end = || prop_oneof![6 => -2.999..=9.0f64, 1 => Just(9.0), 1 => Just(-3.0 + 1e-6)];
        (end(), -15.0..=15.0f64, end()).boxed()
    }

    fn walk_with(
        lambdas: BoxedStrategy<(f64, f64, f64)>,
    ) -> impl Strategy<Value = (Vec<DQuat>, Vec<[f64; 3]>)> {
        (1usize..=8).prop_flat_map(move |m| {
            (
                unit_quat(),
                prop::collection::vec((unit_quat(), 0.05..1.2f64), m),
                prop::collection::vec(lambdas.clone(), m),
            )
                .prop_map(|(start, steps, lam)| {
                    let mut q = vec![start];
                    for (v, a) in steps {
                        let c = *q.last().unwrap();
                        let dir = try_normalize(v - c * v.dot(c)).unwrap_or(c);
                        q.push(c * a.cos() + dir * a.sin());
                    }
                    (q, lam.into_iter().map(|(a, b, c)| [a, b, c]).collect())
                })
        })
    }

    /// Interpolation, |q| = 1 and G¹ with the length ratio (3+λ1⁽ⁱ⁾)/(3+λ3⁽ⁱ⁻¹⁾) of Theorem 1,
    /// for a spline that was built.
    fn check_spline(sp: &SphereSpline, lam: &[[f64; 3]], u: f64) -> Result<(), TestCaseError> {
        for (i, k) in sp.knots().iter().enumerate() {
            prop_assert!((sp.point_global(*k).unwrap() - sp.data_points()[i]).length() < 1e-12);
        }
        for i in 0..sp.segment_count() {
            prop_assert!((sp.point_local(i, 0.0).unwrap() - sp.data_points()[i]).length() < 1e-15);
            prop_assert!(
                (sp.point_local(i, 1.0).unwrap() - sp.data_points()[i + 1]).length() < 1e-15
            );
        }
        let x = sp.point_global(u * sp.domain().1).unwrap();
        prop_assert!((x.length() - 1.0).abs() < 1e-12);
        for (j, r) in sp.g1_residuals().unwrap().into_iter().enumerate() {
            let r = r.expect("λ1, λ3 > −3: tangents do not vanish");
            let (a, b) = sp.joint_tangents(j + 1).unwrap();
            // The de Casteljau derivative is accurate to a few ε of |q| = 1, so a tangent's
            // direction to about ε/|q′|: very short tangents (3 + λ → 0 with small s and
            // steps) get the proportionally looser bound 1e-13/|q′|.
            let tol = 1e-9f64.max(1e-13 / a.length().min(b.length()));
            // Theorem 1 needs the elevated end legs (3+λ)/4·∠ shorter than π (bezier.rs);
            // a leg that wraps past π (mod 2π) reverses its tangent.
            let (incoming, outgoing) = (&sp.segments()[j], &sp.segments()[j + 1]);
            let q = sp.data_points()[j + 1];
            let leg_in = (3.0 + lam[j][2]) / 4.0 * angle_between(incoming.control_points()[2], q);
            let leg_out =
                (3.0 + lam[j + 1][0]) / 4.0 * angle_between(q, outgoing.control_points()[1]);
            let near_pi = |x: f64| (x.rem_euclid(PI) < 1e-6) || (x.rem_euclid(PI) > PI - 1e-6);
            if near_pi(leg_in) || near_pi(leg_out) {
                continue;
            }
            let reversed = |x: f64| x.rem_euclid(TAU) > PI;
            if reversed(leg_in) != reversed(leg_out) {
                prop_assert!(
                    r >= PI - tol,
                    "joint {}: one tangent reversed, residual {r}",
                    j + 1
                );
                continue;
            }
            prop_assert!(r <= tol, "joint {}: {r:e} > {tol:e}", j + 1);
            // Tangent lengths 4·(leg taken the short way round): the ratio
            // (3+λ1⁽ⁱ⁾)/(3+λ3⁽ⁱ⁻¹⁾) of Theorem 1 while neither leg wraps.
            let short = |x: f64| x.rem_euclid(TAU).min(TAU - x.rem_euclid(TAU));
            let mu = short(leg_out) / short(leg_in);
            if leg_in < PI && leg_out < PI {
                let theorem = (3.0 + lam[j + 1][0]) / (3.0 + lam[j][2]);
                prop_assert!((mu - theorem).abs() <= 1e-12 * theorem);
            }
            prop_assert!(
                (b.length() / a.length() - mu).abs() < tol * mu,
                "ratio {} vs {mu}",
                b.length() / a.length()
            );
        }
        Ok(())
    }

    proptest! {
        #[test]
        fn interpolates_unit_and_g1((q, lam) in spline_input(), s in 0.2..=1.5f64, u in 0.0..=1.0f64) {
            match SphereSpline::new(&q, &lam, s) {
                Ok(sp) => check_spline(&sp, &lam, u)?,
                // Random walks can fold back onto an antipodal configuration: then the typed
                // error is the right answer.
                Err(CurveError::Antipodal { .. }) => {}
                Err(e) => return Err(TestCaseError::fail(e.to_string())),
            }
        }

        /// Theorem 1 over the whole range where it holds: λ1, λ3 ∈ (−3, 9], λ2 ∈ [−15, 15],
        /// s ∈ (0, 4]. Long tangents can make an arc of the construction reach π: then the
        /// typed antipodal error is expected.
        #[test]
        fn interpolates_unit_and_g1_over_the_hard_range(
            (q, lam) in walk_with(wide_lambdas()),
            s in prop_oneof![6 => 0.01..=4.0f64, 1 => Just(4.0)],
            u in 0.0..=1.0f64,
        ) {
            match SphereSpline::new(&q, &lam, s) {
                Ok(sp) => check_spline(&sp, &lam, u)?,
                Err(CurveError::Antipodal { .. }) => {}
                Err(e) => return Err(TestCaseError::fail(e.to_string())),
            }
        }

        #[test]
        fn global_derivative_matches_central_differences((q, lam) in spline_input(), u in 0.01..0.99f64) {
            let Ok(sp) = SphereSpline::new(&q, &lam, 1.0) else { return Ok(()) };
            let u = u * sp.domain().1;
            let (i, tau, _) = sp.locate(u).unwrap();
            let h = 1e-6 * sp.domain().1;
            // Stay inside one segment (the global derivative jumps in length at joints).
            prop_assume!(sp.locate(u - h).unwrap().0 == i && sp.locate(u + h).unwrap().0 == i && tau > 0.0 && tau < 1.0);
            let d = sp.derivative_global(u).unwrap();
            let fd = (sp.point_global(u + h).unwrap() - sp.point_global(u - h).unwrap()) * (0.5 / h);
            prop_assert!((fd - d).length() < 1e-5 * (1.0 + d.length()), "{fd} vs {d}");
        }
    }

    /// A tangent that reverses on one side of a joint breaks G¹ (residual π): λ1 or λ3 < −3,
    /// or an end leg carried past π; reversing both sides restores it.
    #[test]
    fn reversed_tangents_break_g1() {
        let q: Vec<DQuat> = EXAMPLE3_POINTS.iter().map(|p| from_wxyz(*p)).collect();
        let residuals = |lam: &[[f64; 3]], s: f64| -> Vec<f64> {
            let sp = SphereSpline::new(&q, lam, s).unwrap();
            sp.g1_residuals()
                .unwrap()
                .into_iter()
                .map(|r| r.unwrap())
                .collect()
        };
        let mut lam = [[0.0; 3]; 5];
        lam[2][0] = -4.0; // outgoing at joint 2
        let r = residuals(&lam, 1.0);
        assert!((r[1] - PI).abs() < 1e-9, "{r:?}");
        assert!(
            r.iter().enumerate().all(|(j, x)| j == 1 || *x < 1e-9),
            "{r:?}"
        );
        lam[1][2] = -3.5; // incoming at joint 2 reversed too: G¹ again
        assert!(residuals(&lam, 1.0)[1] < 1e-9);
        lam[1][2] = -3.0 + 1e-3; // just inside Theorem 1's range
        assert!((residuals(&lam, 1.0)[1] - PI).abs() < 1e-9);
        // λ1 = 9 with a long tangent leg: 3·∠ passes π on the outgoing side only.
        let data = [
            from_wxyz([0.0, 0.0, 1.0, 0.0]),
            from_wxyz([-0.26857246162196596, 0.0, 0.9632594836586441, 0.0]),
            from_wxyz([-0.9738559352518225, 0.0, 0.2271664970342203, 0.0]),
        ];
        let sp = SphereSpline::new(&data, &[[0.0; 3], [9.0, 0.0, 0.0]], 1.7555).unwrap();
        let v = sp.segments()[1].control_points()[1];
        assert!(3.0 * angle_between(data[1], v) > PI);
        assert!((sp.g1_residual(1).unwrap().unwrap() - PI).abs() < 1e-9);
        // The reported end tangent is the curve's, reversed with it.
        let (_, out) = sp.joint_tangents(1).unwrap();
        assert!((sp.segments()[1].start_tangent() - out).length() < 1e-12 * out.length());
        // λ1 = 1 (in the box) keeps it G¹.
        let sp = SphereSpline::new(&data, &[[0.0; 3], [1.0, 0.0, 0.0]], 1.7555).unwrap();
        assert!(sp.g1_residual(1).unwrap().unwrap() < 1e-9);
    }

    proptest! {
        #[test]
        fn joint_ratios_tangents_inner_points_and_knots((q, lam) in spline_input(), s in 0.2..=1.5f64) {
            let Ok(sp) = SphereSpline::new(&q, &lam, s) else { return Ok(()) };
            let m = sp.segment_count();
            let (v, w) = sp.inner_points().unwrap();
            prop_assert_eq!((v.len(), w.len()), (m + 1, m + 1));
            let ends = sp.segment_end_tangents();
            for i in 0..m {
                let c = sp.segments()[i].control_points();
                prop_assert!((c[1] - v[i]).length() < 1e-15 && (c[2] - w[i + 1]).length() < 1e-15);
                let (a, b) = ends[i];
                prop_assert!((sp.derivative_local(i, 0.0).unwrap() - a).length() < 1e-12 * (1.0 + a.length()));
                prop_assert!((sp.derivative_local(i, 1.0).unwrap() - b).length() < 1e-12 * (1.0 + b.length()));
            }
            for j in 1..m {
                let (measured, formula) = (sp.joint_ratio_measured(j).unwrap(), sp.joint_ratio_formula(j).unwrap());
                prop_assert!((formula - (3.0 + lam[j][0]) / (3.0 + lam[j - 1][2])).abs() < 1e-15 * formula);
                // λ1, λ3 > −3 and short legs (λ ≤ 1, s ≤ 1.5, steps ≤ 1.2): Theorem 1 holds.
                prop_assert!((measured - formula).abs() < 1e-9 * formula, "joint {j}: {measured} vs {formula}");
            }
            let (arc, chord) = (sp.arc_length_knots(), sp.knots());
            for i in 0..m {
                let th = angle_between(sp.data_points()[i], sp.data_points()[i + 1]);
                prop_assert!((arc[i + 1] - arc[i] - th).abs() < 1e-15);
                prop_assert!(((chord[i + 1] - chord[i]) - 2.0 * (th / 2.0).sin()).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn curve_length_knots() {
        // Two keyframes: every control point lies on their great arc, in order, so the curve
        // runs monotonically along it and its length is the angle θ (the arc-length knot).
        let q: Vec<DQuat> = EXAMPLE3_POINTS.iter().map(|p| from_wxyz(*p)).collect();
        for lam in [[0.0; 3], [0.7, -2.0, -1.5], [-2.5, 2.5, 1.0]] {
            let sp = SphereSpline::new(&q[..2], &[lam], 1.0).unwrap();
            let (arc, len) = (sp.arc_length_knots(), sp.curve_length_knots().unwrap());
            assert!(
                (len[1] - arc[1]).abs() < 1e-13,
                "{lam:?}: {} vs {}",
                len[1],
                arc[1]
            );
        }
        // In general the curve is longer than its geodesic chords; a fine polyline agrees.
        let sp = SphereSpline::new(&q, &EXAMPLE3_C, 1.0).unwrap();
        let (arc, len) = (sp.arc_length_knots(), sp.curve_length_knots().unwrap());
        for i in 0..5 {
            let l = len[i + 1] - len[i];
            assert!(l >= arc[i + 1] - arc[i] - 1e-15);
            let n = 20_000;
            let poly: f64 = (0..n)
                .map(|k| {
                    let a = sp.point_local(i, k as f64 / n as f64).unwrap();
                    let b = sp.point_local(i, (k + 1) as f64 / n as f64).unwrap();
                    angle_between(a, b)
                })
                .sum();
            assert!((poly - l).abs() < 1e-8 * l, "segment {i}: {poly} vs {l}");
        }
    }

    #[test]
    fn end_conditions_point_at_the_chord_midpoints() {
        let q: Vec<DQuat> = EXAMPLE3_POINTS.iter().map(|p| from_wxyz(*p)).collect();
        let sp = SphereSpline::new(&q, &[[0.0; 3]; 5], 1.0).unwrap();
        let d = sp.data_points();
        let first = sp.segments()[0].control_points()[1];
        let last = sp.segments()[4].control_points()[2];
        assert!((first - bisect(d[0], d[1]).unwrap()).length() < 1e-15);
        assert!((last - bisect(d[4], d[5]).unwrap()).length() < 1e-15);
        // Interior: q_i is the arc midpoint of ω_i and v_i.
        for i in 1..5 {
            let (w, v) = (
                sp.segments()[i - 1].control_points()[2],
                sp.segments()[i].control_points()[1],
            );
            assert!((bisect(w, v).unwrap() - d[i]).length() < 1e-14);
            assert!((angle_between(w, d[i]) - angle_between(d[i], v)).abs() < 1e-14);
        }
    }

    #[test]
    fn tangent_scale_shrinks_tangents_keeping_g1() {
        let q: Vec<DQuat> = EXAMPLE3_POINTS.iter().map(|p| from_wxyz(*p)).collect();
        let one = SphereSpline::new(&q, &EXAMPLE3_C, 1.0).unwrap();
        let third = SphereSpline::new(&q, &EXAMPLE3_C, 1.0 / 3.0).unwrap();
        for i in 1..5 {
            let (a1, _) = one.joint_tangents(i).unwrap();
            let (a3, _) = third.joint_tangents(i).unwrap();
            assert!((a3.length() / a1.length() - 1.0 / 3.0).abs() < 1e-12);
            assert!(third.g1_residual(i).unwrap().unwrap() < 1e-9);
        }
        // s = 0: tangents vanish, G¹ undefined (reported, not faked).
        let zero = SphereSpline::new(&q, &EXAMPLE3_C, 0.0).unwrap();
        assert_eq!(zero.g1_residual(2).unwrap(), None);
    }

    /// Example 3 of 3.3: the splines interpolate the six data points, stay on S³ with z ≡ 0,
    /// and are G¹ (measured).
    #[test]
    fn thesis_example_3() {
        let q: Vec<DQuat> = EXAMPLE3_POINTS.iter().map(|p| from_wxyz(*p)).collect();
        let mut worst: f64 = 0.0;
        for lam in [EXAMPLE3_A, EXAMPLE3_B, EXAMPLE3_C] {
            let sp = SphereSpline::new(&q, &lam, 1.0).unwrap();
            for (i, k) in sp.knots().iter().enumerate() {
                assert!((sp.point_global(*k).unwrap() - sp.data_points()[i]).length() < 1e-15);
            }
            let t_end = sp.domain().1;
            for j in 0..=1000 {
                let p = sp.point_global(j as f64 / 1000.0 * t_end).unwrap();
                assert!((p.length() - 1.0).abs() < 1e-12);
                assert_eq!(p.z, 0.0);
            }
            for r in sp.g1_residuals().unwrap() {
                worst = worst.max(r.unwrap());
            }
        }
        assert!(worst < 1e-9, "G¹ residual {worst:e}");
        // P2 and P5 are the printed exact values.
        let d = SphereSpline::new(&q, &EXAMPLE3_A, 1.0)
            .unwrap()
            .data_points()
            .to_vec();
        let r5 = 5f64.sqrt();
        assert!((d[2] - from_wxyz([0.0, 2.0 / r5, -1.0 / r5, 0.0])).length() < 1e-16);
        assert!((d[5] - from_wxyz([-(0.6f64).sqrt(), 1.0 / r5, -1.0 / r5, 0.0])).length() < 1e-15);
    }

    #[test]
    fn typed_errors_and_edge_cases() {
        let q: Vec<DQuat> = EXAMPLE3_POINTS.iter().map(|p| from_wxyz(*p)).collect();
        assert!(matches!(
            SphereSpline::new(&q[..1], &[], 1.0),
            Err(CurveError::CountOutOfRange { .. })
        ));
        assert!(matches!(
            SphereSpline::new(&q, &[[0.0; 3]; 4], 1.0),
            Err(CurveError::WrongLength {
                expected: 5,
                given: 4,
                ..
            })
        ));
        assert!(matches!(
            SphereSpline::new(&q, &[[0.0; 3]; 5], -0.1),
            Err(CurveError::ParamOutOfRange { .. })
        ));
        assert!(matches!(
            SphereSpline::new(&q, &[[0.0; 3]; 5], f64::NAN),
            Err(CurveError::ParamOutOfRange { .. })
        ));
        let mut lam = [[0.0; 3]; 5];
        lam[3][1] = f64::INFINITY;
        match SphereSpline::new(&q, &lam, 1.0) {
            Err(CurveError::ParamOutOfRange { param, .. }) => assert_eq!(param, "segment 3 λ2"),
            other => panic!("{other:?}"),
        }
        let anti = [q[0], -q[0]];
        assert!(matches!(
            SphereSpline::new(&anti, &[[0.0; 3]], 1.0),
            Err(CurveError::Antipodal {
                first: 0,
                second: 1,
                ..
            })
        ));
        // One segment: no interior joints.
        let two = SphereSpline::new(&q[..2], &[[0.0; 3]], 1.0).unwrap();
        assert!(two.g1_residuals().unwrap().is_empty());
        assert!(two.g1_residual(1).is_err());
        assert!(two.point_local(1, 0.5).is_err());
        assert!(two.point_global(f64::NAN).is_err());
        // Clamping of the global parameter.
        assert_eq!(
            two.point_global(-1.0).unwrap(),
            two.point_global(0.0).unwrap()
        );
        assert_eq!(
            two.point_global(9.0).unwrap(),
            two.point_global(two.domain().1).unwrap()
        );
        // Repeated data points: a zero span, skipped by the global parameter, no panic.
        let rep = [q[0], q[1], q[1], q[2]];
        let sp = SphereSpline::new(&rep, &[[0.0; 3]; 3], 1.0).unwrap();
        assert_eq!(sp.knots()[1], sp.knots()[2]);
        for j in 0..=20 {
            let u = j as f64 / 20.0 * sp.domain().1;
            assert!((sp.point_global(u).unwrap().length() - 1.0).abs() < 1e-12);
            assert!(sp.derivative_global(u).unwrap().is_finite());
        }
        assert_ne!(sp.locate(sp.knots()[1]).unwrap().0, 1);
    }
}
