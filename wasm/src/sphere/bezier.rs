//! The shape-parameter spherical Bézier curve: Algorithm 1 (thesis 3.1.2) for the
//! generalized Bernstein basis of any degree n (1 ≤ n ≤ 10) with λ1..λn (MATH.md).
//!
//! *Construction*: normalise P0..Pn; with the degree-elevation weights
//! w_k = (C(n,k) + s_k λ_k)/C(n+1,k) of [`GenBernstein::weight`],
//!
//! ```text
//! Q⁰_0 = P0,   Q⁰_k = Slerp(P_{k−1}, P_k, w_k)  (k = 1..n),   Q⁰_{n+1} = P_n,
//! Q^{r+1}_j = Slerp(Q^r_j, Q^r_{j+1}, t),   q(t) = Q^{n+1}_0,
//! ```
//!
//! the degree-(n+1) slerp de Casteljau algorithm on the elevated points (the thesis's step 1
//! omits Q⁰_{n+1} = P_n). In R³ the same recursion with lerp gives Σ P_i B_i^n(t) exactly
//! ([`crate::curve::elevate`]); for n = 3, w = ((3+λ1)/4, (3+λ2)/6, (1−λ3)/4).
//!
//! *Interpolation*: q(0) = P0, q(1) = Pn. *On S³*: every slerp of unit points is unit.
//! *Span*: q(t) lies in the linear span of the control points (so points with z = 0 give a
//! curve with z ≡ 0, the thesis's figures).
//!
//! *Tangency* (3-7..3-9): q′(0) = (n+1) w_1 P0 ln(P0⁻¹P1) = (n+λ1) P0 ln(P0⁻¹P1) and
//! q′(1) = (n+1)(1−w_n) Pn ln(P_{n−1}⁻¹Pn) = (n − s_n λ_n) Pn ln(P_{n−1}⁻¹Pn), which is
//! (n+λn) for n ≥ 2 but **(1 − λ1) for n = 1** (there s_1 = +1: the degree-1 basis
//! B_1 = t(1 + λ1 − λ1 t) has B_1′(1) = 1 − λ1). MATH.md's "(n+λn)" holds for n ≥ 2 only.
//! Both need the elevated end legs P0Q⁰_1 and Q⁰_nP_n to be shorter than π: their lengths are
//! w_1θ_1 = (n+λ1)θ_1/(n+1) and (1−w_n)θ_n, θ_k = ∠(P_{k−1}, P_k). A weight beyond the box
//! can extrapolate a leg past π (n = 3, λ1 = 9: w_1 = 3, so θ_1 > 60° suffices); the slerp
//! then goes the other way round and the end tangent reverses (so does Theorem 1's G¹ at a
//! spline joint, see [`super::spline`]). [`SphereBezier::start_tangent`] and
//! [`SphereBezier::end_tangent`] are computed from the elevated legs: they match the curve.
//!
//! *Derivative*: dq/dt by differentiating the recursion: level 1 has fixed end points
//! (∂/∂t of a slerp), every further level moves its end points ([`GreatArc::moving`]).
//!
//! *Reduction*: all λ = 0 gives w_k = (n+1−k)/(n+1), the Bernstein degree elevation; the curve is
//! then the Shoemake slerp de Casteljau curve of those elevated points. It equals Shoemake's
//! degree-n curve on P0..Pn itself only when the control points lie on one great circle —
//! unlike in R³, degree elevation does not commute with slerp (tested; see the report in
//! the tests below), so the thesis's remark that the spline of reference \[31\] is the special case
//! λ = 0 holds for the elevated construction, not for Shoemake's cubic.
//!
//! *Usage*:
//! ```
//! use shape_splines::sphere::bezier::SphereBezier;
//! use shape_splines::sphere::quat::from_wxyz;
//! use shape_splines::sphere::SphereCurve;
//! let p = [[1.0, 0.0, 0.0, 0.0], [0.8, 0.6, 0.0, 0.0], [0.6, 0.0, 0.8, 0.0], [0.0, 0.0, 1.0, 0.0]];
//! let c = SphereBezier::new(&p.map(from_wxyz), &[0.5, -1.0, 0.25]).unwrap();
//! let q = c.point(0.3).unwrap();
//! assert!((q.length() - 1.0).abs() < 1e-15);
//! assert!((c.point(1.0).unwrap() - from_wxyz(p[3])).length() < 1e-15);
//! ```

use glam::DQuat;

use super::fast_slerp::{self, FixedArc, Q4};
use super::fast_trig::Consts;
use super::lanes::{Lanes, Wide};
use super::quat::{conj, log_unit, mul, normalize_all, pure, to_wxyz};
use super::slerp::{check_parameter, GreatArc};
use super::SphereCurve;
use crate::basis::gen_bernstein::{range, MAX_DEGREE as BASIS_MAX_DEGREE};
use crate::basis::GenBernstein;
use crate::error::CurveError;

/// Family id used in errors.
pub const FAMILY: &str = "sphere-bezier";

/// Largest supported degree n (that of the generalized Bernstein basis).
pub const MAX_DEGREE: usize = BASIS_MAX_DEGREE;

/// Number of elevated points Q⁰_0..Q⁰_{n+1} at the largest degree.
const MAX_ELEVATED: usize = MAX_DEGREE + 2;

const ZERO: DQuat = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);

/// A spherical Bézier curve of Algorithm 1, with its per-curve constants hoisted: the
/// elevated points Q⁰ and the n+1 first-level arcs between them (their angles are fixed).
#[derive(Clone, Debug, PartialEq)]
pub struct SphereBezier {
    basis: GenBernstein,
    points: Vec<DQuat>,
    elevated: Vec<DQuat>,
    first_level: Vec<GreatArc>,
    start_tangent: DQuat,
    end_tangent: DQuat,
}

impl SphereBezier {
    /// The curve of degree n = `points.len() − 1` on `points` (normalised on entry) with
    /// `lambdas` = [λ1, …, λn]. Parameters outside the non-negativity box are accepted (their
    /// weights extrapolate, MATH.md); see [`SphereBezier::outside_range`].
    ///
    /// Errors: [`CurveError::DegreeOutOfRange`] (n ∉ 1..=10), [`CurveError::WrongLength`]
    /// (λ count ≠ n), [`CurveError::ParamOutOfRange`] (λ not finite),
    /// [`CurveError::NotFinite`] / [`CurveError::ZeroNorm`] (bad point),
    /// [`CurveError::Antipodal`] (consecutive control points, or consecutive elevated
    /// points Q⁰, antipodal).
    pub fn new(points: &[DQuat], lambdas: &[f64]) -> Result<Self, CurveError> {
        let n = points.len().saturating_sub(1);
        if !(1..=MAX_DEGREE).contains(&n) {
            return Err(CurveError::DegreeOutOfRange {
                family: FAMILY,
                degree: points.len() as i64 - 1,
                min: 1,
                max: MAX_DEGREE,
            });
        }
        if lambdas.len() != n {
            return Err(CurveError::WrongLength {
                what: "shape parameters λ1..λn",
                expected: n,
                given: lambdas.len(),
            });
        }
        for (k, &l) in lambdas.iter().enumerate() {
            if !l.is_finite() {
                let (min, max) = range(n, k + 1);
                return Err(CurveError::ParamOutOfRange {
                    param: format!("λ{}", k + 1),
                    value: l,
                    min,
                    max,
                });
            }
        }
        let points = normalize_all(points, "control points")?;
        let basis = GenBernstein::new(n, lambdas);
        let mut elevated = Vec::with_capacity(n + 2);
        elevated.push(points[0]);
        for k in 1..=n {
            let arc = GreatArc::new_unit(points[k - 1], points[k], "control points", k - 1)?;
            elevated.push(arc.point(basis.weight(k)));
        }
        elevated.push(points[n]);
        let first_level = (0..=n)
            .map(|j| {
                GreatArc::new_unit(
                    elevated[j],
                    elevated[j + 1],
                    "elevated control points Q⁰ of Algorithm 1",
                    j,
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        // End tangents (3-8), (3-9), generalised: the log is defined because the slerps above
        // were (same antipodal tolerance).
        let antipodal = |k: usize| CurveError::Antipodal {
            what: "control points",
            first: k - 1,
            second: k,
        };
        // From the elevated end legs, (n+1) Q0 ln(Q0⁻¹Q1) and (n+1) Q_{n+1} ln(Q_n⁻¹Q_{n+1}),
        // which the recursion differentiates to: (3-8), (3-9) while those legs are shorter
        // than π (see the module doc), reversed beyond.
        let np1 = (n + 1) as f64;
        let l0 = log_unit(mul(conj(elevated[0]), elevated[1])).ok_or_else(|| antipodal(1))?;
        let ln = log_unit(mul(conj(elevated[n]), elevated[n + 1])).ok_or_else(|| antipodal(n))?;
        let start_tangent = mul(points[0], pure(l0)) * np1;
        let end_tangent = mul(points[n], pure(ln)) * np1;
        Ok(Self {
            basis,
            points,
            elevated,
            first_level,
            start_tangent,
            end_tangent,
        })
    }

    /// The degree n.
    pub fn degree(&self) -> usize {
        self.basis.degree()
    }

    /// The (normalised) control points P0..Pn.
    pub fn control_points(&self) -> &[DQuat] {
        &self.points
    }

    /// The elevated points Q⁰_0..Q⁰_{n+1} of step 1 of Algorithm 1.
    pub fn elevated_points(&self) -> &[DQuat] {
        &self.elevated
    }

    /// The basis (degree and λ1..λn; its weights are the slerp parameters of step 1).
    pub fn basis(&self) -> &GenBernstein {
        &self.basis
    }

    /// The indices k (1-based) of the λ_k outside their non-negativity box, i.e. whose weight
    /// w_k lies outside [0, 1] and extrapolates along the great circle (the UI warns).
    pub fn outside_range(&self) -> Vec<usize> {
        let n = self.degree();
        (1..=n)
            .filter(|&k| {
                let (lo, hi) = range(n, k);
                let l = self.basis.lambda(k);
                l < lo || l > hi
            })
            .collect()
    }

    /// q′(0) = (n+1) P0 ln(P0⁻¹Q⁰_1): (n+λ1) P0 ln(P0⁻¹P1) (3-8) while the leg P0Q⁰_1 is
    /// shorter than π (see the module doc).
    pub fn start_tangent(&self) -> DQuat {
        self.start_tangent
    }

    /// q′(1) = (n+1) Pn ln((Q⁰_n)⁻¹Pn): (n − s_n λn) Pn ln(P_{n−1}⁻¹Pn) (3-9) — (n+λn) for
    /// n ≥ 2, (1−λ1) for n = 1 — while the leg Q⁰_nPn is shorter than π.
    pub fn end_tangent(&self) -> DQuat {
        self.end_tangent
    }

    /// q(t) by the slerp de Casteljau recursion (any finite t; outside [0, 1] it extrapolates).
    ///
    /// Errors: [`CurveError::NotFinite`] for t; [`CurveError::Antipodal`] if two points of
    /// a de Casteljau level are antipodal (possible only for extreme parameters).
    pub fn point(&self, t: f64) -> Result<DQuat, CurveError> {
        check_parameter(t, "curve parameter t")?;
        let mut p = [ZERO; MAX_ELEVATED];
        let mut len = self.first_level.len();
        for (dst, arc) in p.iter_mut().zip(&self.first_level) {
            *dst = arc.point(t);
        }
        while len > 1 {
            for j in 0..len - 1 {
                p[j] = GreatArc::new_unit(p[j], p[j + 1], DE_CASTELJAU, j)?.point(t);
            }
            len -= 1;
        }
        Ok(p[0])
    }

    /// q(t) and dq/dt by the differentiated recursion (see the module doc).
    pub fn point_and_derivative(&self, t: f64) -> Result<(DQuat, DQuat), CurveError> {
        check_parameter(t, "curve parameter t")?;
        let mut p = [ZERO; MAX_ELEVATED];
        let mut d = [ZERO; MAX_ELEVATED];
        let mut len = self.first_level.len();
        for (j, arc) in self.first_level.iter().enumerate() {
            p[j] = arc.point(t);
            d[j] = arc.tangent(t);
        }
        while len > 1 {
            for j in 0..len - 1 {
                let arc = GreatArc::new_unit(p[j], p[j + 1], DE_CASTELJAU, j)?;
                (p[j], d[j]) = arc.moving(t, d[j], d[j + 1], 1.0);
            }
            len -= 1;
        }
        Ok((p[0], d[0]))
    }

    /// Every level of Algorithm 1's slerp de Casteljau recursion at t (steps 1–3 of 3.1.2):
    /// level 0 is the elevated points Q⁰_0..Q⁰_{n+1}, level r+1 has
    /// Q^{r+1}_j = Slerp(Q^r_j, Q^r_{j+1}, t) for j = 0..n−r, and level n+1 is the single
    /// point q(t) = Q^{n+1}_0 — the same arithmetic as [`SphereBezier::point`], so equal to
    /// it. In the nested notation of (3-6), level k entry i is the thesis's Q_{k,i}(t), the
    /// curve on Q⁰_i..Q⁰_{i+k}: Q_{k,i}(t) = Q_{k−1,i} (Q_{k−1,i}⁻¹ Q_{k−1,i+1})ᵗ (so, for
    /// n = 3, Q_{1,0}(t) = P0 (P0⁻¹P1)^{(3+λ1)t/4} and
    /// Q_{1,3}(t) = P2 (P2⁻¹P3)^{(1−λ3+3t+λ3t)/4}). n + 2 levels, (n+2)(n+3)/2 points.
    ///
    /// Errors: as [`SphereBezier::point`].
    pub fn de_casteljau_levels(&self, t: f64) -> Result<Vec<Vec<DQuat>>, CurveError> {
        check_parameter(t, "curve parameter t")?;
        let mut levels = vec![self.elevated.clone()];
        let mut level: Vec<DQuat> = self.first_level.iter().map(|a| a.point(t)).collect();
        while level.len() > 1 {
            let next = (0..level.len() - 1)
                .map(|j| {
                    GreatArc::new_unit(level[j], level[j + 1], DE_CASTELJAU, j).map(|a| a.point(t))
                })
                .collect::<Result<Vec<_>, _>>()?;
            levels.push(std::mem::replace(&mut level, next));
        }
        levels.push(level);
        Ok(levels)
    }
}

const DE_CASTELJAU: &str = "intermediate de Casteljau points of Algorithm 1";

impl SphereBezier {
    /// The fast sampling path: q(t_i) at t_i = i/(count − 1) for i < count, wxyz per sample,
    /// into `out` (cleared first). The first de Casteljau level's arcs are constants of the
    /// curve ([`FixedArc`]: angles and sines hoisted); the later levels use the chord-angle
    /// [`fast_slerp::slerp`]; sines, cosines and angles come from the polynomial kernels of
    /// [`super::fast_trig`], two parameters per step in `simd128` lanes when the crate is built
    /// with it ([`Wide`]), one at a time otherwise (same operations, same results). Agrees
    /// with [`SphereBezier::point`] to 1e-13 and is unit to 1e-14 (tested).
    ///
    /// Where two points of a de Casteljau level come within [`super::ANTIPODAL_TOLERANCE`]
    /// of antipodal at some sample (extreme parameters only), every sample is recomputed by
    /// [`SphereBezier::point`], whose [`CurveError::Antipodal`] is returned if it fails too.
    pub fn sample_uniform(&self, count: usize, out: &mut Vec<f64>) -> Result<(), CurveError> {
        out.clear();
        out.resize(4 * count, 0.0);
        self.sample_uniform_into(out)
    }

    /// [`SphereBezier::sample_uniform`] into `out`: `out.len() / 4` samples, wxyz each (the
    /// zero-copy facade writes straight into a buffer in wasm memory this way).
    pub fn sample_uniform_into(&self, out: &mut [f64]) -> Result<(), CurveError> {
        let count = out.len() / 4;
        let step = if count > 1 {
            1.0 / (count - 1) as f64
        } else {
            0.0
        };
        let wide = count / Wide::LANES * Wide::LANES;
        let mut bad = self.sample_lanes::<Wide>(0..wide, step, out)?;
        bad |= self.sample_lanes::<f64>(wide..count, step, out)?;
        if bad {
            // Near-antipodal levels (extreme parameters only): the exact path decides.
            for (i, o) in out.chunks_exact_mut(4).enumerate() {
                o.copy_from_slice(&to_wxyz(self.point(i as f64 * step)?));
            }
        }
        Ok(())
    }

    /// Samples `range` (a multiple of `L::LANES` long) into `out`; whether a lane met
    /// near-antipodal points. Level by level over blocks of [`BLOCK`] lane groups: each
    /// inner loop runs one kernel over independent parameters (the processor overlaps its
    /// iterations) with a working set that fits the registers; interleaving the whole
    /// recursion for several parameters instead spills (measured in V8: ≈ 35% slower).
    #[inline(always)]
    fn sample_lanes<L: Lanes>(
        &self,
        range: core::ops::Range<usize>,
        step: f64,
        out: &mut [f64],
    ) -> Result<bool, CurveError> {
        let q = &self.elevated;
        let m = q.len() - 1;
        let arcs = first_level_arcs::<L>(q)?;
        let k = fast_slerp::constants::<L>();
        let dt = L::LANES as f64 * step;
        let maps: [[L; 4]; MAX_ELEVATED - 1] =
            core::array::from_fn(|j| arcs[j].map_or([L::splat(0.0); 4], |a| a.advance_by(dt)));
        let mut bad = L::none();
        let mut level: Levels<L> = [[[L::splat(0.0); 4]; BLOCK]; MAX_ELEVATED - 1];
        let mut ts = [L::splat(0.0); BLOCK];
        let offsets = L::from_fn(|l| l as f64);
        for start in range.clone().step_by(L::LANES * BLOCK) {
            let groups = ((range.end - start) / L::LANES).min(BLOCK);
            // t = (start + g·LANES + l)·step: the index is exact in f64, as in `point`.
            for (g, t) in ts.iter_mut().enumerate().take(groups) {
                *t = (L::splat((start + g * L::LANES) as f64) + offsets) * L::splat(step);
            }
            // The first level: fixed arcs at uniform steps, so each point's phase turns by a
            // fixed rotation per lane group, evaluated exactly once per block (drift ≤
            // BLOCK·4ε ≈ 3e-14).
            for ((row, arc), map) in level.iter_mut().zip(arcs.iter().flatten()).zip(&maps) {
                let (mut g, mut f) = arc.phase(ts[0], &k);
                for p in row.iter_mut().take(groups) {
                    *p = arc.at((g, f));
                    (g, f) = (map[0] * g + map[1] * f, map[2] * g + map[3] * f);
                }
            }
            reduce_levels(&mut level, m, groups, &ts, &mut bad, &k);
            write_block(&level[0], start, groups, range.end, out);
        }
        Ok(L::any(bad))
    }
}

/// Lane groups per block of the level-by-level kernels ([`SphereBezier::sample_uniform`] and
/// the batch kernel of [`super::batch`]).
pub(super) const BLOCK: usize = 16;

/// One block of the recursion: row r holds level r's points for every lane group.
pub(super) type Levels<L> = [[Q4<L>; BLOCK]; MAX_ELEVATED - 1];

/// The first level of Algorithm 1 (3.1.2) as arcs with fixed ends: FixedArc(Q⁰_j, Q⁰_{j+1})
/// for j = 0..m−1 on the m + 1 elevated points `q` (their frames and angles hoisted out of
/// the t loop); an [`CurveError::Antipodal`] error where two neighbours are antipodal.
#[inline(always)]
pub(super) fn first_level_arcs<L: Lanes>(
    q: &[DQuat],
) -> Result<[Option<FixedArc<L>>; MAX_ELEVATED - 1], CurveError> {
    let mut arcs = [None; MAX_ELEVATED - 1];
    for (j, a) in arcs.iter_mut().enumerate().take(q.len() - 1) {
        *a = Some(FixedArc::<L>::new(to_wxyz(q[j]), to_wxyz(q[j + 1])).ok_or(
            CurveError::Antipodal {
                what: "elevated control points Q⁰ of Algorithm 1",
                first: j,
                second: j + 1,
            },
        )?);
    }
    Ok(arcs)
}

/// The later levels of Algorithm 1 (3.1.2), in place on a block whose first `m` rows hold
/// level 1 for `groups` lane groups at parameters `ts`: Q^{r+1}_j = Slerp(Q^r_j, Q^r_{j+1}, t)
/// ([`fast_slerp::slerp`]) until row 0 holds q(t) = Q^{m}_0; lanes that meet near-antipodal
/// points are marked in `bad`. Level by level, each inner loop one kernel over independent
/// parameters (see [`SphereBezier::sample_uniform`]).
#[inline(always)]
pub(super) fn reduce_levels<L: Lanes>(
    level: &mut Levels<L>,
    m: usize,
    groups: usize,
    ts: &[L; BLOCK],
    bad: &mut L::Mask,
    k: &Consts<L>,
) {
    for len in (1..m).rev() {
        for j in 0..len {
            let (head, tail) = level.split_at_mut(j + 1);
            let (a, b) = (&mut head[j], &tail[0]);
            for g in 0..groups {
                a[g] = fast_slerp::slerp(&a[g], &b[g], ts[g], bad, k);
            }
        }
    }
}

/// Writes the first `groups` lane groups of `row` — the points of parameters
/// `start + g·LANES + l` — as wxyz into `out`, those with index below `end`.
#[inline(always)]
pub(super) fn write_block<L: Lanes>(
    row: &[Q4<L>; BLOCK],
    start: usize,
    groups: usize,
    end: usize,
    out: &mut [f64],
) {
    for (g, p) in row.iter().enumerate().take(groups) {
        for l in 0..L::LANES {
            let i = start + g * L::LANES + l;
            if i < end {
                for c in 0..4 {
                    out[4 * i + c] = p[c].lane(l);
                }
            }
        }
    }
}

impl SphereCurve for SphereBezier {
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }

    fn point(&self, t: f64) -> Result<DQuat, CurveError> {
        SphereBezier::point(self, t)
    }

    fn derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        Ok(self.point_and_derivative(t)?.1)
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
#[allow(clippy::needless_range_loop)]
pub(crate) mod tests {
    use super::*;

    #[test]
    fn the_fast_sampling_path_matches_point_and_stays_unit() {
        let mut seed = 0x1234_5678_9abc_def0_u64;
        let mut rnd = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for n in 1..=6 {
            for _ in 0..40 {
                // Nearby points (small angles), spread points, and a repeated point.
                let spread = [1e-7, 0.3, 1.0][(rnd() + 0.5) as usize % 3];
                let base = DQuat::from_xyzw(rnd(), rnd(), rnd(), 1.0).normalize();
                let pts: Vec<DQuat> = (0..=n)
                    .map(|_| {
                        (base + DQuat::from_xyzw(rnd(), rnd(), rnd(), rnd()) * spread).normalize()
                    })
                    .collect();
                let lam: Vec<f64> = (0..n).map(|_| 2.0 * rnd()).collect();
                let Ok(c) = SphereBezier::new(&pts, &lam) else {
                    continue;
                };
                let mut out = Vec::new();
                // Several blocks of the level-by-level loop (the first level's phases are
                // advanced by rotations within a block: their drift is checked here).
                let count = 1 + 16 * 97;
                c.sample_uniform(count, &mut out).unwrap();
                assert_eq!(out.len(), 4 * count);
                for i in (0..count).step_by(13).chain([count - 1]) {
                    let q = c.point(i as f64 / (count - 1) as f64).unwrap();
                    let f = &out[4 * i..4 * i + 4];
                    let e = (f[0] - q.w)
                        .abs()
                        .max((f[1] - q.x).abs())
                        .max((f[2] - q.y).abs())
                        .max((f[3] - q.z).abs());
                    assert!(e < 1e-13, "n={n} spread={spread} i={i}: {e}");
                    let norm = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2] + f[3] * f[3]).sqrt();
                    assert!((norm - 1.0).abs() < 1e-14);
                }
            }
        }
    }
    use crate::sphere::examples::*;
    use crate::sphere::quat::{from_wxyz, pow_unit, try_normalize};
    use crate::sphere::slerp::angle_between;
    use proptest::prelude::*;

    pub(crate) fn unit_quat() -> impl Strategy<Value = DQuat> {
        (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
            .prop_filter_map("non-zero", |(w, x, y, z)| {
                try_normalize(from_wxyz([w, x, y, z])).filter(|q| q.length() > 0.5)
            })
    }

    /// n+1 control points within `spread` radians of a random centre (so the polygon is not
    /// near-antipodal anywhere), and λ anywhere in (a margin around) the range box.
    fn curve_input() -> impl Strategy<Value = (Vec<DQuat>, Vec<f64>)> {
        (1usize..=MAX_DEGREE).prop_flat_map(|n| {
            (
                unit_quat(),
                prop::collection::vec((unit_quat(), 0.0..1.2f64), n + 1),
                prop::collection::vec(-0.2..1.2f64, n),
            )
                .prop_map(move |(c, offs, u)| {
                    let pts = offs
                        .iter()
                        .map(|(v, a)| {
                            let dir = try_normalize(*v - c * v.dot(c)).unwrap_or(c);
                            c * a.cos() + dir * a.sin()
                        })
                        .collect();
                    let lam = (1..=n)
                        .map(|k| {
                            let (lo, hi) = range(n, k);
                            lo + (hi - lo) * u[k - 1]
                        })
                        .collect();
                    (pts, lam)
                })
        })
    }

    /// Slerp in the quaternion form a (a⁻¹b)ᵗ (3-4): an independent reference.
    fn slerp_ref(a: DQuat, b: DQuat, t: f64) -> DQuat {
        mul(a, pow_unit(mul(conj(a), b), t).unwrap())
    }

    /// Shoemake's slerp de Casteljau on `pts`, with the reference slerp.
    pub(crate) fn shoemake(pts: &[DQuat], t: f64) -> DQuat {
        let mut l = pts.to_vec();
        while l.len() > 1 {
            for j in 0..l.len() - 1 {
                l[j] = slerp_ref(l[j], l[j + 1], t);
            }
            l.pop();
        }
        l[0]
    }

    fn quats(p: &[[f64; 4]]) -> Vec<DQuat> {
        p.iter().map(|a| from_wxyz(*a)).collect()
    }

    proptest! {
        #[test]
        fn unit_and_interpolating((pts, lam) in curve_input(), t in 0.0..=1.0f64) {
            let c = SphereBezier::new(&pts, &lam).unwrap();
            let q = c.point(t).unwrap();
            prop_assert!((q.length() - 1.0).abs() < 1e-12);
            let (q2, d) = c.point_and_derivative(t).unwrap();
            prop_assert_eq!(q, q2);
            // The derivative is tangent to S³.
            prop_assert!(q.dot(d).abs() < 1e-11 * (1.0 + d.length()));
            // Exactly the (normalised) end points.
            let p = c.control_points();
            prop_assert_eq!(c.point(0.0).unwrap(), p[0]);
            prop_assert_eq!(c.point(1.0).unwrap(), p[p.len() - 1]);
        }

        #[test]
        fn derivative_matches_central_differences((pts, lam) in curve_input(), t in 0.0..=1.0f64) {
            let c = SphereBezier::new(&pts, &lam).unwrap();
            let d = c.point_and_derivative(t).unwrap().1;
            let h = 1e-5;
            let fd = (c.point(t + h).unwrap() - c.point(t - h).unwrap()) * (0.5 / h);
            prop_assert!((fd - d).length() < 1e-7 * (1.0 + d.length()), "{fd} vs {d}");
        }

        #[test]
        fn end_tangents_match_the_derivative_and_differences((pts, lam) in curve_input()) {
            let c = SphereBezier::new(&pts, &lam).unwrap();
            let (s, e) = (c.start_tangent(), c.end_tangent());
            let scale = 1.0 + s.length().max(e.length());
            prop_assert!((c.point_and_derivative(0.0).unwrap().1 - s).length() < 1e-12 * scale);
            prop_assert!((c.point_and_derivative(1.0).unwrap().1 - e).length() < 1e-12 * scale);
            let h = 1e-5;
            let fd0 = (c.point(h).unwrap() - c.point(-h).unwrap()) * (0.5 / h);
            let fd1 = (c.point(1.0 + h).unwrap() - c.point(1.0 - h).unwrap()) * (0.5 / h);
            prop_assert!((fd0 - s).length() < 1e-7 * scale, "{fd0} vs {s}");
            prop_assert!((fd1 - e).length() < 1e-7 * scale, "{fd1} vs {e}");
        }

        #[test]
        fn zero_parameters_give_shoemake_on_the_bernstein_elevation(
            (pts, _) in curve_input(), t in 0.0..=1.0f64,
        ) {
            let n = pts.len() - 1;
            let c = SphereBezier::new(&pts, &vec![0.0; n]).unwrap();
            // λ = 0: the weights are those of Bernstein degree elevation,
            // Q_k = (k/(n+1)) P_{k−1} + (1 − k/(n+1)) P_k, i.e. w_k = (n+1−k)/(n+1).
            let mut q = vec![pts[0]];
            for k in 1..=n {
                let w = (n + 1 - k) as f64 / (n + 1) as f64;
                prop_assert!((c.basis().weight(k) - w).abs() < 1e-15);
                q.push(slerp_ref(pts[k - 1], pts[k], w));
            }
            q.push(pts[n]);
            let (a, b) = (c.point(t).unwrap(), shoemake(&q, t));
            prop_assert!((a - b).length() < 1e-13, "{a} vs {b}");
        }

        #[test]
        fn zero_parameters_on_one_great_circle_give_shoemake_degree_n(
            n in 1usize..=MAX_DEGREE, a in unit_quat(), b in unit_quat(),
            angles in prop::collection::vec(-1.4..1.4f64, MAX_DEGREE + 1), t in 0.0..=1.0f64,
        ) {
            let u = try_normalize(b - a * b.dot(a));
            prop_assume!(u.is_some());
            let u = u.unwrap();
            let pts: Vec<DQuat> = angles[..=n].iter().map(|&s| a * s.cos() + u * s.sin()).collect();
            let c = SphereBezier::new(&pts, &vec![0.0; n]).unwrap();
            let (x, y) = (c.point(t).unwrap(), shoemake(&pts, t));
            prop_assert!((x - y).length() < 1e-13, "{x} vs {y}");
        }

        #[test]
        fn stays_in_the_span_of_its_control_points((pts, lam) in curve_input(), t in 0.0..=1.0f64) {
            // With z = 0 everywhere the curve has z = 0 exactly (the thesis's figures).
            let flat: Vec<DQuat> = pts.iter().filter_map(|q| try_normalize(DQuat::from_xyzw(q.x, q.y, 0.0, q.w))).collect();
            prop_assume!(flat.len() == pts.len());
            if let Ok(c) = SphereBezier::new(&flat, &lam) {
                let (q, d) = c.point_and_derivative(t).unwrap();
                prop_assert_eq!(q.z, 0.0);
                prop_assert_eq!(d.z, 0.0);
            }
        }
    }

    proptest! {
        #[test]
        fn de_casteljau_levels_end_in_the_point((pts, lam) in curve_input(), t in -0.5..1.5f64) {
            let c = SphereBezier::new(&pts, &lam).unwrap();
            let levels = c.de_casteljau_levels(t).unwrap();
            let n = c.degree();
            prop_assert_eq!(levels.len(), n + 2);
            for (r, l) in levels.iter().enumerate() {
                prop_assert_eq!(l.len(), n + 2 - r);
            }
            prop_assert_eq!(&levels[0], &c.elevated_points().to_vec());
            prop_assert_eq!(levels[n + 1][0], c.point(t).unwrap());
            // Each level is the slerp of the one before, by the quaternion form (3-4)/(3-6).
            for r in 1..=n + 1 {
                for j in 0..levels[r].len() {
                    let want = slerp_ref(levels[r - 1][j], levels[r - 1][j + 1], t);
                    prop_assert!((levels[r][j] - want).length() < 1e-12);
                }
            }
            // Q⁰_k = P_{k−1}(P_{k−1}⁻¹P_k)^{w_k}, from the weights of 3.1.1.
            let p = c.control_points();
            for k in 1..=n {
                let w = (crate::basis::gen_bernstein::sign(n, k) * lam[k - 1] + binom(n, k)) / binom(n + 1, k);
                prop_assert!((levels[0][k] - slerp_ref(p[k - 1], p[k], w)).length() < 1e-12);
            }
        }
    }

    fn binom(n: usize, k: usize) -> f64 {
        (0..k).fold(1.0, |acc, i| acc * (n - i) as f64 / (i + 1) as f64)
    }

    #[test]
    fn lerp_recursion_of_the_same_weights_is_the_r3_curve() {
        // The same weights with lerp instead of slerp reproduce Σ P_i B_i^n (sanity check of
        // the construction on the basis code): compare in R⁴ by components.
        let pts = quats(&EXAMPLE1_POINTS);
        let c = SphereBezier::new(&pts, &EXAMPLE1_A.lambdas).unwrap();
        let b = c.basis();
        let mut q: Vec<DQuat> = vec![c.control_points()[0]];
        for k in 1..=3 {
            let (a, e) = (c.control_points()[k - 1], c.control_points()[k]);
            q.push(a * (1.0 - b.weight(k)) + e * b.weight(k));
        }
        q.push(c.control_points()[3]);
        use crate::basis::Basis;
        for j in 0..=10 {
            let t = j as f64 / 10.0;
            let mut l = q.clone();
            while l.len() > 1 {
                for i in 0..l.len() - 1 {
                    l[i] = l[i] * (1.0 - t) + l[i + 1] * t;
                }
                l.pop();
            }
            let bv = b.eval_array(t, 0);
            let direct: DQuat = (0..4).map(|i| c.control_points()[i] * bv[i]).sum();
            assert!((l[0] - direct).length() < 1e-14);
        }
    }

    #[test]
    fn zero_parameters_differ_from_shoemake_degree_n_in_general() {
        // Example 1's points span a 3-space (z = 0 only): the elevated construction and
        // Shoemake's cubic are different curves on S³ — measured, not assumed.
        let pts = quats(&EXAMPLE1_POINTS)
            .into_iter()
            .map(|q| try_normalize(q).unwrap())
            .collect::<Vec<_>>();
        let c = SphereBezier::new(&pts, &[0.0; 3]).unwrap();
        let worst = (0..=100)
            .map(|j| {
                let t = j as f64 / 100.0;
                (c.point(t).unwrap() - shoemake(&pts, t)).length()
            })
            .fold(0.0, f64::max);
        assert!(worst > 1e-3, "difference {worst:e}");
        assert!(worst < 5e-2, "difference {worst:e}");
    }

    #[test]
    fn degree_one_end_tangent_has_the_sign_of_the_elevation_weights() {
        // n = 1: q′(1) = (1 − λ1) P1 ln(P0⁻¹P1), not (1 + λ1) — MATH.md's (n + λn) is for n ≥ 2.
        let p = [
            from_wxyz([1.0, 0.0, 0.0, 0.0]),
            from_wxyz([0.6, 0.8, 0.0, 0.0]),
        ];
        for l in [-0.9, -0.5, 0.0, 0.3, 0.9] {
            let c = SphereBezier::new(&p, &[l]).unwrap();
            let theta = angle_between(p[0], p[1]);
            let h = 1e-6;
            let fd = (c.point(1.0 + h).unwrap() - c.point(1.0 - h).unwrap()) * (0.5 / h);
            assert!((fd.length() - (1.0 - l) * theta).abs() < 1e-8, "λ = {l}");
            assert!((c.end_tangent() - fd).length() < 1e-8);
            if l != 0.0 {
                assert!((fd.length() - (1.0 + l) * theta).abs() > 0.1);
            }
            // ... and q′(0) = (1 + λ1) P0 ln(P0⁻¹P1).
            let fd0 = (c.point(h).unwrap() - c.point(-h).unwrap()) * (0.5 / h);
            assert!((fd0.length() - (1.0 + l) * theta).abs() < 1e-8);
        }
    }

    #[test]
    fn tiny_and_near_pi_polygons_stay_finite_and_unit() {
        let a = from_wxyz([0.5, 0.5, 0.5, 0.5]);
        let axis = glam::DVec3::new(0.0, 0.6, 0.8);
        for step in [1e-12, 1e-6, 1.0, 3.0] {
            let pts: Vec<DQuat> = (0..4)
                .map(|k| mul(a, crate::sphere::quat::exp_pure(axis * (step * k as f64))))
                .collect();
            let c = SphereBezier::new(&pts, &[0.3, -0.5, 0.7]).unwrap();
            for j in 0..=50 {
                let (q, d) = c.point_and_derivative(j as f64 / 50.0).unwrap();
                assert!(q.is_finite() && d.is_finite());
                assert!((q.length() - 1.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn typed_errors() {
        let p = quats(&EXAMPLE1_POINTS);
        assert!(matches!(
            SphereBezier::new(&p[..1], &[]),
            Err(CurveError::DegreeOutOfRange { degree: 0, .. })
        ));
        assert!(matches!(
            SphereBezier::new(&[], &[]),
            Err(CurveError::DegreeOutOfRange { degree: -1, .. })
        ));
        assert!(matches!(
            SphereBezier::new(&vec![p[0]; 12], &[0.0; 11]),
            Err(CurveError::DegreeOutOfRange { degree: 11, .. })
        ));
        assert!(matches!(
            SphereBezier::new(&p, &[0.0; 2]),
            Err(CurveError::WrongLength {
                expected: 3,
                given: 2,
                ..
            })
        ));
        assert!(matches!(
            SphereBezier::new(&p, &[0.0, f64::NAN, 0.0]),
            Err(CurveError::ParamOutOfRange { .. })
        ));
        let mut bad = p.clone();
        bad[2] = -bad[1];
        assert_eq!(
            SphereBezier::new(&bad, &[0.0; 3]),
            Err(CurveError::Antipodal {
                what: "control points",
                first: 1,
                second: 2
            })
        );
        bad[2] = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);
        assert!(matches!(
            SphereBezier::new(&bad, &[0.0; 3]),
            Err(CurveError::ZeroNorm { index: 2, .. })
        ));
        let c = SphereBezier::new(&p, &[0.0; 3]).unwrap();
        assert!(c.point(f64::NAN).is_err());
        assert!(c.point_and_derivative(f64::INFINITY).is_err());
    }

    /// Examples 1 and 2 of 3.3: every listed parameter set (both readings of B) gives a unit
    /// curve through P0 and P3 whose fourth component z stays 0.
    #[test]
    fn thesis_examples_1_and_2() {
        for (points, sets) in [
            (&EXAMPLE1_POINTS, &EXAMPLE1_SETS),
            (&EXAMPLE2_POINTS, &EXAMPLE2_SETS),
        ] {
            let pts = quats(points);
            for set in sets.iter() {
                let c = SphereBezier::new(&pts, &set.lambdas).unwrap();
                let p = c.control_points();
                assert!(
                    (c.point(0.0).unwrap() - p[0]).length() < 1e-15,
                    "{}",
                    set.name
                );
                assert!(
                    (c.point(1.0).unwrap() - p[3]).length() < 1e-15,
                    "{}",
                    set.name
                );
                for j in 0..=200 {
                    let (q, d) = c.point_and_derivative(j as f64 / 200.0).unwrap();
                    assert!((q.length() - 1.0).abs() < 1e-12);
                    assert_eq!((q.z, d.z), (0.0, 0.0), "{}: fourth component", set.name);
                }
                let h = 1e-5;
                let fd0 = (c.point(h).unwrap() - c.point(-h).unwrap()) * (0.5 / h);
                assert!((fd0 - c.start_tangent()).length() < 1e-8);
            }
        }
        // Example 1's P0 is (12,3,1,0)/√154 exactly.
        let p0 = SphereBezier::new(&quats(&EXAMPLE1_POINTS), &[0.0; 3])
            .unwrap()
            .control_points()[0];
        assert!((p0 - from_wxyz([12.0, 3.0, 1.0, 0.0]) / 154f64.sqrt()).length() < 4e-16);
        // Out-of-box sets are flagged (Examples 1 B, 1 D, 2 D — MATH.md).
        let flagged = |p: &[[f64; 4]; 4], s: ParamSet| {
            SphereBezier::new(&quats(p), &s.lambdas)
                .unwrap()
                .outside_range()
        };
        assert_eq!(flagged(&EXAMPLE1_POINTS, EXAMPLE1_B_TEXT), vec![3]);
        assert_eq!(flagged(&EXAMPLE1_POINTS, EXAMPLE1_B_CAPTION), vec![3]);
        assert_eq!(flagged(&EXAMPLE1_POINTS, EXAMPLE1_D), vec![3]);
        assert_eq!(flagged(&EXAMPLE2_POINTS, EXAMPLE2_D), vec![1, 3]);
        assert!(flagged(&EXAMPLE1_POINTS, EXAMPLE1_A).is_empty());
        assert!(flagged(&EXAMPLE2_POINTS, EXAMPLE2_B_CAPTION).is_empty());
    }
}
