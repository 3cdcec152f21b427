//! Catmull–Rom and Kochanek–Bartels on S³: a cubic Bézier curve on S³ per keyframe
//! interval, evaluated by the slerp de Casteljau recursion (Shoemake 1985, §"Bézier
//! curves"), whose inner points come from the keyframe tangents.
//!
//! *Tangents* (Kochanek, Bartels 1984, "Interpolating splines with local tension,
//! continuity, and bias control", SIGGRAPH '84, eqs. 8–9 and the step-size adjustment of
//! §5), in the body frame at q_i: the incoming chord a_i = −ln(q_i⁻¹q_{i−1}) and the
//! outgoing b_i = ln(q_i⁻¹q_{i+1}) (phantom keyframes at the ends, [`super`]),
//!
//! ```text
//! D_i⁺ = [(1−T)(1+C)(1+B)/2 · a_i + (1−T)(1−C)(1−B)/2 · b_i] · 2Δ_i/(Δ_{i−1} + Δ_i)      leaving q_i,
//! D_i⁻ = [(1−T)(1−C)(1+B)/2 · a_i + (1−T)(1+C)(1−B)/2 · b_i] · 2Δ_{i−1}/(Δ_{i−1} + Δ_i)  arriving,
//! ```
//!
//! in the local parameter u = (t − t_i)/Δ_i of the segment they belong to. With T = C = B = 0
//! both are (a_i + b_i)Δ/(Δ_{i−1} + Δ_i): the Catmull–Rom tangent (Catmull, Rom 1974), the
//! chord q_{i−1} → q_{i+1} over the time it takes, so ω = (a_i + b_i)/(Δ_{i−1} + Δ_i) on both
//! sides of q_i: C¹ in t for any times ([`CatmullRom`] computes it by that formula directly).
//!
//! *Segment* i on [q_i, q_{i+1}]: the cubic with control points
//!
//! ```text
//! b0 = q_i,  b1 = q_i exp(D_i⁺/3),  b2 = q_{i+1} exp(−D_{i+1}⁻/3),  b3 = q_{i+1},
//! ```
//!
//! three levels of slerps at u, whose end tangents are 3 b0 ln(b0⁻¹b1) = q_i D_i⁺ and
//! 3 b3 ln(b2⁻¹b3) = q_{i+1} D_{i+1}⁻; q′ by the differentiated recursion
//! ([`GreatArc::moving`]).
//!
//! Interpolates every keyframe. Continuity: C¹ for C = 0 (any T, B); C ≠ 0 makes the two
//! tangents differ in direction: C⁰ (G¹ only where a_i ∥ b_i).

use glam::{DQuat, DVec3};

use super::{rel_log, sphere_curve_of_pieces, ArenaCurve, Track};
use crate::error::CurveError;
use crate::sphere::quat::{exp_pure, mul};
use crate::sphere::slerp::GreatArc;

/// A chain of cubic Bézier curves on S³ (slerp de Casteljau) at the track's times.
#[derive(Clone, Debug, PartialEq)]
pub struct BezierChain {
    breaks: Vec<f64>,
    control: Vec<[DQuat; 4]>,
    /// The first level's arcs b0b1, b1b2, b2b3 of each segment (fixed: built once).
    arcs: Vec<[GreatArc; 3]>,
}

const WHAT: &str = "arena keyframes (cubic Bézier segment)";

impl BezierChain {
    /// The chain with the leaving and arriving tangents `out[i]`, `inc[i]` at each keyframe
    /// (body frame, local units of the segment they belong to). Errors:
    /// [`CurveError::Antipodal`] (two consecutive control points antipodal).
    pub fn new(track: &Track, out: &[DVec3], inc: &[DVec3]) -> Result<Self, CurveError> {
        let q = track.keys();
        let control: Vec<[DQuat; 4]> = (0..track.intervals())
            .map(|i| {
                [
                    q[i],
                    mul(q[i], exp_pure(out[i] * (1.0 / 3.0))),
                    mul(q[i + 1], exp_pure(inc[i + 1] * (-1.0 / 3.0))),
                    q[i + 1],
                ]
            })
            .collect();
        let arcs = control
            .iter()
            .enumerate()
            .map(|(k, b)| {
                let arc = |j: usize| GreatArc::new_unit(b[j], b[j + 1], WHAT, k);
                Ok([arc(0)?, arc(1)?, arc(2)?])
            })
            .collect::<Result<_, CurveError>>()?;
        Ok(Self {
            breaks: track.times().to_vec(),
            control,
            arcs,
        })
    }

    /// The control points b0..b3 of each segment.
    pub fn control_points(&self) -> &[[DQuat; 4]] {
        &self.control
    }

    /// q and dq/du of segment k at u by the slerp de Casteljau recursion.
    pub fn segment(&self, k: usize, u: f64) -> Result<(DQuat, DQuat), CurveError> {
        let mut p = [DQuat::IDENTITY; 3];
        let mut d = [DQuat::IDENTITY; 3];
        for (j, arc) in self.arcs[k].iter().enumerate() {
            p[j] = arc.point(u);
            d[j] = arc.tangent(u);
        }
        let mut r = [(DQuat::IDENTITY, DQuat::IDENTITY); 2];
        for j in 0..2 {
            r[j] = GreatArc::new_unit(p[j], p[j + 1], WHAT, k)?.moving(u, d[j], d[j + 1], 1.0);
        }
        let last = GreatArc::new_unit(r[0].0, r[1].0, WHAT, k)?;
        Ok(last.moving(u, r[0].1, r[1].1, 1.0))
    }

    fn piece(&self, k: usize, t: f64) -> Result<(DQuat, DQuat), CurveError> {
        let span = self.breaks[k + 1] - self.breaks[k];
        let (q, d) = self.segment(k, (t - self.breaks[k]) / span)?;
        Ok((q, d * (1.0 / span)))
    }
}

/// The chords a_i = −ln(q_i⁻¹q_{i−1}), b_i = ln(q_i⁻¹q_{i+1}) and the spans Δ_{i−1}, Δ_i
/// at keyframe i.
fn chords(track: &Track, i: usize) -> Result<(DVec3, DVec3, f64, f64), CurveError> {
    let i = i as isize;
    let qi = track.key(i);
    let a = -rel_log(qi, track.key(i - 1), i - 1)?;
    let b = rel_log(qi, track.key(i + 1), i)?;
    Ok((a, b, track.span(i - 1), track.span(i)))
}

/// Catmull–Rom on S³: [`BezierChain`] with D_i± = (a_i + b_i) Δ/(Δ_{i−1} + Δ_i).
#[derive(Clone, Debug, PartialEq)]
pub struct CatmullRom(pub BezierChain);

impl CatmullRom {
    /// Catmull–Rom through `track`. Errors: [`CurveError::Antipodal`].
    pub fn new(track: &Track) -> Result<Self, CurveError> {
        let n = track.keys().len();
        let (mut out, mut inc) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for i in 0..n {
            let (a, b, before, after) = chords(track, i)?;
            let per_time = (a + b) / (before + after);
            out.push(per_time * after);
            inc.push(per_time * before);
        }
        Ok(Self(BezierChain::new(track, &out, &inc)?))
    }
}

/// Kochanek–Bartels on S³: [`BezierChain`] with the tangents D_i± of T, C, B (module doc).
#[derive(Clone, Debug, PartialEq)]
pub struct KochanekBartels {
    chain: BezierChain,
    tcb: [f64; 3],
}

impl KochanekBartels {
    /// Kochanek–Bartels through `track` with tension, continuity and bias, each in [−1, 1].
    /// Errors: [`CurveError::ParamOutOfRange`], [`CurveError::Antipodal`].
    pub fn new(
        track: &Track,
        tension: f64,
        continuity: f64,
        bias: f64,
    ) -> Result<Self, CurveError> {
        for (name, v) in [
            ("tension", tension),
            ("continuity", continuity),
            ("bias", bias),
        ] {
            if !(-1.0..=1.0).contains(&v) {
                return Err(CurveError::ParamOutOfRange {
                    param: format!("Kochanek–Bartels {name}"),
                    value: v,
                    min: -1.0,
                    max: 1.0,
                });
            }
        }
        let (t, c, b) = (tension, continuity, bias);
        let n = track.keys().len();
        let (mut out, mut inc) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for i in 0..n {
            let (ai, bi, before, after) = chords(track, i)?;
            let sum = before + after;
            let o = ai * ((1.0 - t) * (1.0 + c) * (1.0 + b) / 2.0)
                + bi * ((1.0 - t) * (1.0 - c) * (1.0 - b) / 2.0);
            let n_ = ai * ((1.0 - t) * (1.0 - c) * (1.0 + b) / 2.0)
                + bi * ((1.0 - t) * (1.0 + c) * (1.0 - b) / 2.0);
            out.push(o * (2.0 * after / sum));
            inc.push(n_ * (2.0 * before / sum));
        }
        Ok(Self {
            chain: BezierChain::new(track, &out, &inc)?,
            tcb: [t, c, b],
        })
    }

    /// (tension, continuity, bias).
    pub fn tcb(&self) -> [f64; 3] {
        self.tcb
    }

    /// The chain of cubic segments.
    pub fn chain(&self) -> &BezierChain {
        &self.chain
    }
}

impl ArenaCurve for CatmullRom {
    fn id(&self) -> &'static str {
        "catmull-rom"
    }

    fn interpolates(&self) -> bool {
        true
    }

    fn breaks(&self) -> &[f64] {
        &self.0.breaks
    }

    fn piece_eval(&self, k: usize, t: f64) -> Result<(DQuat, DQuat), CurveError> {
        self.0.piece(k, t)
    }
}

impl ArenaCurve for KochanekBartels {
    fn id(&self) -> &'static str {
        "kochanek-bartels"
    }

    fn interpolates(&self) -> bool {
        true
    }

    fn breaks(&self) -> &[f64] {
        &self.chain.breaks
    }

    fn piece_eval(&self, k: usize, t: f64) -> Result<(DQuat, DQuat), CurveError> {
        self.chain.piece(k, t)
    }
}

sphere_curve_of_pieces!(CatmullRom);
sphere_curve_of_pieces!(KochanekBartels);
