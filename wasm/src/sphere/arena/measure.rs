//! The arena's measurements of one method ([`ArenaCurve`]), all in the conventions of
//! [`super`] (ω = vec(q⁻¹q′), |ω| the speed on S³):
//!
//! - *Continuity at each interior break* b_k (the keyframes; Kim–Kim–Shin's knots), from
//!   the one-sided limits of the two pieces: position gap ‖q(b⁻) − q(b⁺)‖, the angle between
//!   the tangent vectors q′(b⁻), q′(b⁺) (−1 where one vanishes), the jumps |ω⁺ − ω⁻| and
//!   |ω̇⁺ − ω̇⁻|, and the class ([`Continuity`]): C⁰ if the gap ≤ 1e-9, G¹ if the angle
//!   ≤ 1e-6 too, C¹ if |Δω| ≤ 1e-7 (1 + |ω|), C² if |Δω̇| ≤ 1e-5 (1 + |ω̇| + (1 + |ω|)²) too
//!   (ω̇ by differences for most methods, [`ArenaCurve::piece_omega_dot`]). The method's
//!   class is the least over its breaks (C² for a single piece: analytic).
//! - max |ω| and max |ω̇| over the samples and the one-sided values at the breaks.
//! - *Smoothness energy* ∫|ω̇|² dt over the piece interiors plus Σ_k |Δω_k|² over the
//!   breaks, so that C⁰ and G¹ methods get a finite, comparable number (the energy of the
//!   jumps counted once each, as if each were spread over unit time).
//! - *Total turning* ∫|ω| dt: the length on S³ (half the total rotation angle of the body).
//! - *Spread* of |ω|: its time-weighted standard deviation √(⟨|ω|²⟩ − ⟨|ω|⟩²),
//!   ⟨f⟩ = ∫f dt/(tm − t0): 0 for constant speed.
//! - The largest angle ∠(q(t), q_ref(t)) on S³ to a reference method at the sample times
//!   ([`super::run`]).
//!
//! The integrals are by Gauss–Legendre, 5 nodes on each of ⌈N/(5·pieces)⌉ equal panels of
//! every piece (N the sample count; at least 2, at most [`MAX_PANELS`]), never across a break.

use glam::DQuat;

use super::ArenaCurve;
use crate::error::CurveError;
use crate::sphere::slerp::angle_between;

/// The measured continuity class at a break (ordered: `None` < C⁰ < G¹ < C¹ < C²).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Continuity {
    /// Not even continuous (a position gap).
    None,
    /// C⁰: continuous, tangent direction jumps.
    C0,
    /// G¹: tangent direction continuous, ω jumps in length.
    G1,
    /// C¹: ω continuous, ω̇ jumps.
    C1,
    /// C²: ω̇ continuous.
    C2,
}

impl Continuity {
    /// 0..4 (the flat API's code).
    pub fn code(self) -> u8 {
        self as u8
    }

    /// `none`, `C0`, `G1`, `C1`, `C2`.
    pub fn label(self) -> &'static str {
        ["none", "C0", "G1", "C1", "C2"][self as usize]
    }
}

/// The measurements at one interior break.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joint {
    /// The break b_k.
    pub t: f64,
    /// ‖q(b⁻) − q(b⁺)‖.
    pub gap: f64,
    /// ∠(q′(b⁻), q′(b⁺)) in R⁴ (radians), −1 where a tangent vanishes.
    pub tangent_angle: f64,
    /// |ω(b⁺) − ω(b⁻)|.
    pub omega_jump: f64,
    /// |ω̇(b⁺) − ω̇(b⁻)|.
    pub omega_dot_jump: f64,
    /// max(|ω(b⁻)|, |ω(b⁺)|).
    pub omega: f64,
    /// max(|ω̇(b⁻)|, |ω̇(b⁺)|).
    pub omega_dot: f64,
    /// The class these measurements give.
    pub class: Continuity,
}

/// Tolerances of the classification (module doc).
pub const GAP_TOL: f64 = 1e-9;
/// Largest tangent angle (radians) counted as G¹.
pub const ANGLE_TOL: f64 = 1e-6;
/// Largest relative ω jump counted as C¹.
pub const OMEGA_TOL: f64 = 1e-7;
/// Largest relative ω̇ jump counted as C².
pub const OMEGA_DOT_TOL: f64 = 1e-5;

/// The measurements at interior break k (1 ≤ k < pieces) of `c`.
pub fn joint(c: &dyn ArenaCurve, k: usize) -> Result<Joint, CurveError> {
    let t = c.breaks()[k];
    let (ql, dl) = c.piece_eval(k - 1, t)?;
    let (qr, dr) = c.piece_eval(k, t)?;
    let (wl, wr) = (c.piece_omega(k - 1, t)?, c.piece_omega(k, t)?);
    let (al, ar) = (c.piece_omega_dot(k - 1, t)?, c.piece_omega_dot(k, t)?);
    let gap = (ql - qr).length();
    let (ll, lr) = (dl.length(), dr.length());
    let tangent_angle = if ll.min(lr) <= 1e-12 * (1.0 + ll.max(lr)) {
        -1.0
    } else {
        angle_between(dl * (1.0 / ll), dr * (1.0 / lr))
    };
    let omega = wl.length().max(wr.length());
    let omega_dot = al.length().max(ar.length());
    let omega_jump = (wr - wl).length();
    let omega_dot_jump = (ar - al).length();
    let class = if gap > GAP_TOL {
        Continuity::None
    } else if omega_jump <= OMEGA_TOL * (1.0 + omega) {
        let scale = 1.0 + omega_dot + (1.0 + omega) * (1.0 + omega);
        if omega_dot_jump <= OMEGA_DOT_TOL * scale {
            Continuity::C2
        } else {
            Continuity::C1
        }
    } else if (0.0..=ANGLE_TOL).contains(&tangent_angle) {
        Continuity::G1
    } else {
        Continuity::C0
    };
    Ok(Joint {
        t,
        gap,
        tangent_angle,
        omega_jump,
        omega_dot_jump,
        omega,
        omega_dot,
        class,
    })
}

/// One method sampled at given times.
#[derive(Clone, Debug, PartialEq)]
pub struct Samples {
    /// q(t_j), unit.
    pub q: Vec<DQuat>,
    /// |ω(t_j)|.
    pub omega: Vec<f64>,
    /// |ω̇(t_j)|.
    pub omega_dot: Vec<f64>,
}

/// `c` at each of `ts` (the right-hand piece at a break).
pub fn sample(c: &dyn ArenaCurve, ts: &[f64]) -> Result<Samples, CurveError> {
    let n = ts.len();
    let mut s = Samples {
        q: Vec::with_capacity(n),
        omega: Vec::with_capacity(n),
        omega_dot: Vec::with_capacity(n),
    };
    for &t in ts {
        let t = super::clamp_to(c.breaks(), t)?;
        let k = c.locate(t);
        let (q, d) = c.piece_eval(k, t)?;
        s.q.push(q);
        s.omega.push(super::omega_of(q, d).length());
        s.omega_dot.push(c.piece_omega_dot(k, t)?.length());
    }
    Ok(s)
}

/// N times evenly spaced over [t0, tm], the last exactly tm (N ≥ 2).
pub fn sample_times(t0: f64, tm: f64, n: usize) -> Vec<f64> {
    let last = (n - 1) as f64;
    (0..n)
        .map(|j| {
            if j + 1 == n {
                tm
            } else {
                t0 + (tm - t0) * (j as f64 / last)
            }
        })
        .collect()
}

/// The table row of one method.
#[derive(Clone, Debug, PartialEq)]
pub struct Metrics {
    /// Whether the method interpolates every keyframe ([`ArenaCurve::interpolates`]).
    pub interpolates: bool,
    /// The least class over the interior breaks (C² for one piece).
    pub class: Continuity,
    /// The interior breaks' measurements.
    pub joints: Vec<Joint>,
    /// max |ω|.
    pub max_omega: f64,
    /// max |ω̇|.
    pub max_omega_dot: f64,
    /// ∫|ω̇|² dt over the piece interiors.
    pub energy_interior: f64,
    /// Σ |Δω|² over the breaks.
    pub energy_jumps: f64,
    /// energy_interior + energy_jumps.
    pub energy: f64,
    /// ∫|ω| dt.
    pub turning: f64,
    /// The time-weighted standard deviation of |ω|.
    pub spread: f64,
    /// max_j ∠(q(t_j), q_ref(t_j)), −1 without a reference (set by [`super::run`]).
    pub max_angle_to_reference: f64,
}

/// Gauss–Legendre, 5 nodes on [−1, 1].
const GL5: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

/// Most Gauss–Legendre panels per piece: the integrands are analytic inside a piece, and 8
/// panels of 5 nodes integrate them to rounding at any sample count (tested against dense
/// trapezoids), so the cost of the integrals does not grow with the samples.
pub const MAX_PANELS: usize = 8;

/// The measurements of `c` with its `samples` (at N times: the quadrature's panel count).
pub fn measure(c: &dyn ArenaCurve, samples: &Samples) -> Result<Metrics, CurveError> {
    let b = c.breaks();
    let pieces = b.len() - 1;
    let joints = (1..pieces)
        .map(|k| joint(c, k))
        .collect::<Result<Vec<_>, _>>()?;
    let class = joints
        .iter()
        .map(|j| j.class)
        .min()
        .unwrap_or(Continuity::C2);
    let fold = |init: f64, v: &[f64], extra: &dyn Fn(&Joint) -> f64| {
        v.iter()
            .copied()
            .chain(joints.iter().map(extra))
            .fold(init, f64::max)
    };
    let max_omega = fold(0.0, &samples.omega, &|j| j.omega);
    let max_omega_dot = fold(0.0, &samples.omega_dot, &|j| j.omega_dot);
    let panels = samples.q.len().div_ceil(5 * pieces).clamp(2, MAX_PANELS);
    let (mut e, mut w1, mut w2) = (0.0, 0.0, 0.0);
    for k in 0..pieces {
        let h = (b[k + 1] - b[k]) / panels as f64;
        for p in 0..panels {
            let mid = b[k] + h * (p as f64 + 0.5);
            for (x, wt) in GL5 {
                let t = mid + 0.5 * h * x;
                let w = c.piece_omega(k, t)?.length();
                let a = c.piece_omega_dot(k, t)?.length();
                let f = 0.5 * h * wt;
                e += f * a * a;
                w1 += f * w;
                w2 += f * w * w;
            }
        }
    }
    let jumps: f64 = joints.iter().map(|j| j.omega_jump * j.omega_jump).sum();
    let span = b[pieces] - b[0];
    let (mean, mean2) = (w1 / span, w2 / span);
    Ok(Metrics {
        interpolates: c.interpolates(),
        class,
        joints,
        max_omega,
        max_omega_dot,
        energy_interior: e,
        energy_jumps: jumps,
        energy: e + jumps,
        turning: w1,
        spread: (mean2 - mean * mean).max(0.0).sqrt(),
        max_angle_to_reference: -1.0,
    })
}

/// max_j ∠(a_j, b_j) on S³.
pub fn max_angle(a: &[DQuat], b: &[DQuat]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| angle_between(*p, *q))
        .fold(0.0, f64::max)
}
