//! The rotation-spline arena (issue 16): the thesis's S³ curves against the standard methods
//! of animation, on the same keyframes q0..qm with the same keyframe times, and the
//! measurements that decide between them.
//!
//! ## Conventions
//! - *Keyframes* are unit quaternions, normalised on entry ([`Track::new`]); one
//!   *hemisphere-alignment* choice ([`Alignment`]) applies to every method: the keyframes
//!   as given, or each flipped (q ↦ −q) into the hemisphere of its (already aligned)
//!   predecessor, q_i·q_{i−1} ≥ 0. Consecutive antipodal keyframes are a typed error.
//! - *Keyframe times* t0 < … < tm, one choice for all methods ([`Times`]): uniform
//!   t_i = i, chordal Δ_i = θ_i, centripetal Δ_i = √θ_i (θ_i = ∠(q_i, q_{i+1}), the S³
//!   angle 2 atan2(‖q_{i+1} − q_i‖, ‖q_{i+1} + q_i‖)), or given.
//! - *Phantom keyframes* where a method needs neighbours beyond the ends: q_{−1} =
//!   Double(q1, q0) = q0 (q0⁻¹q1)⁻¹ and q_{m+1} = Double(q_{m−1}, qm) (the reflections along
//!   the end chords), with t_{−1} = t0 − Δ0 and t_{m+1} = tm + Δ_{m−1}. So squad's s0 = q0,
//!   Catmull–Rom's end tangents lie along the end chords, and the cumulative B-spline starts
//!   at q0 and ends at qm.
//! - *Angular velocity* is the crate's ([`SphereCurve::angular_velocity`], MATH.md): the pure
//!   ω = q⁻¹q′, so q′ = qω and |ω| is the speed on S³ — half the rotation rate of the rigid
//!   body (whose angular velocity in the body frame is 2q⁻¹q′). Its derivative is
//!   ω̇ = vec(q⁻¹q″) (the scalar part of q⁻¹q″ is −|ω|²).
//! - *Pieces*: every method is a chain of pieces on [b_k, b_{k+1}] ([`ArenaCurve::breaks`]):
//!   the keyframe intervals for all methods but Kim–Kim–Shin's, whose uniform knots divide
//!   [t0, tm] into m equal pieces. Continuity is measured at the interior breaks; the curve
//!   is analytic inside a piece.
//!
//! ## Methods (one file each)
//! | id | type | interpolates | continuity |
//! |---|---|---|---|
//! | `slerp` | [`piecewise::PiecewiseSlerp`] | yes | C⁰ |
//! | `squad` | [`squad::Squad`] | yes | C¹ (uniform times), G¹ |
//! | `catmull-rom` | [`hermite::CatmullRom`] | yes | C¹ |
//! | `kochanek-bartels` | [`hermite::KochanekBartels`] | yes | C¹ for c = 0, else C⁰ |
//! | `barry-goldman` | [`barry_goldman::BarryGoldman`] | yes | C¹ |
//! | `kim-kim-shin` | [`kks::KimKimShin`] | ends only | C² |
//! | `shape-spline` | [`ours::ShapeSpline`] (3.2) | yes | G¹ |
//! | `cumulative` | [`ours::Cumulative`] (3.4, 4 keyframes) | ends only | one piece |
//!
//! [`measure`] holds the measurements, [`run`] the whole arena (methods, samples, table).

pub mod barry_goldman;
pub mod flat;
pub mod hermite;
pub mod kks;
pub mod measure;
pub mod ours;
pub mod piecewise;
pub mod run;
pub mod squad;
#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests;

use glam::{DQuat, DVec3};

use super::quat::{conj, log_unit, mul, normalize, vector_part};
use super::slerp::{angle_between, double};
use super::{SphereCurve, ANTIPODAL_TOLERANCE};
use crate::error::CurveError;

/// Most keyframes the arena takes (as the spline: [`super::spline::MAX_DATA_POINTS`]).
pub const MAX_KEYFRAMES: usize = super::spline::MAX_DATA_POINTS;

/// The keyframe times, one choice for all methods.
#[derive(Clone, Debug, PartialEq)]
pub enum Times {
    /// t_i = i.
    Uniform,
    /// Δ_i = θ_i = ∠(q_i, q_{i+1}) (the S³ angle; arc length of the slerp polygon).
    Chordal,
    /// Δ_i = √θ_i.
    Centripetal,
    /// Given t0 < … < tm (m + 1 finite, strictly increasing values).
    Given(Vec<f64>),
}

impl Times {
    /// The choice of id `uniform`, `chordal`, `centripetal` or `given` (then `given` holds
    /// the times). Errors: [`CurveError::UnknownFamily`] for another id.
    pub fn from_id(id: &str, given: &[f64]) -> Result<Times, CurveError> {
        Ok(match id {
            "uniform" => Times::Uniform,
            "chordal" => Times::Chordal,
            "centripetal" => Times::Centripetal,
            "given" => Times::Given(given.to_vec()),
            _ => return Err(CurveError::UnknownFamily { id: id.to_owned() }),
        })
    }
}

/// The hemisphere alignment of the keyframes, one choice for all methods.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Alignment {
    /// The keyframes as given (points of S³: q and −q differ).
    AsGiven,
    /// Each keyframe flipped to the hemisphere of its aligned predecessor (q_i·q_{i−1} ≥ 0),
    /// so that every method takes the shorter rotation between consecutive keyframes.
    Predecessor,
}

impl Alignment {
    /// The alignment of id `given` or `predecessor`.
    pub fn from_id(id: &str) -> Result<Alignment, CurveError> {
        match id {
            "given" => Ok(Alignment::AsGiven),
            "predecessor" => Ok(Alignment::Predecessor),
            _ => Err(CurveError::UnknownFamily { id: id.to_owned() }),
        }
    }
}

/// The keyframes (normalised, aligned) and their times: what every method is built on.
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    keys: Vec<DQuat>,
    times: Vec<f64>,
    /// q_{−1} and q_{m+1}.
    phantoms: [DQuat; 2],
}

const KEYS: &str = "arena keyframes";

impl Track {
    /// The track of `keys` (2..=[`MAX_KEYFRAMES`], normalised here) with `times` and
    /// `alignment`.
    ///
    /// Errors: [`CurveError::CountOutOfRange`] (key count), [`CurveError::NotFinite`] /
    /// [`CurveError::ZeroNorm`] (a keyframe, or a given time), [`CurveError::WrongLength`]
    /// (given times ≠ key count), [`CurveError::NotPositive`] (a time step t_{i+1} − t_i ≤ 0,
    /// e.g. two equal keyframes under chordal times), [`CurveError::Antipodal`] (consecutive
    /// keyframes antipodal: no rotation between them is determined).
    pub fn new(keys: &[DQuat], times: &Times, alignment: Alignment) -> Result<Track, CurveError> {
        if !(2..=MAX_KEYFRAMES).contains(&keys.len()) {
            return Err(CurveError::CountOutOfRange {
                what: "arena keyframes",
                value: keys.len() as i64,
                min: 2,
                max: MAX_KEYFRAMES,
            });
        }
        let mut q = Vec::with_capacity(keys.len());
        for (i, k) in keys.iter().enumerate() {
            let mut u = normalize(*k, KEYS, i)?;
            if alignment == Alignment::Predecessor && i > 0 && u.dot(q[i - 1]) < 0.0 {
                u = -u;
            }
            q.push(u);
        }
        let m = q.len() - 1;
        let mut angles = Vec::with_capacity(m);
        for i in 0..m {
            let comp = 2.0 * (q[i] + q[i + 1]).length().atan2((q[i] - q[i + 1]).length());
            if comp < ANTIPODAL_TOLERANCE {
                return Err(CurveError::Antipodal {
                    what: KEYS,
                    first: i,
                    second: i + 1,
                });
            }
            angles.push(angle_between(q[i], q[i + 1]));
        }
        let times = match times {
            Times::Uniform => (0..=m).map(|i| i as f64).collect(),
            Times::Chordal => accumulate(&angles, |a| a)?,
            Times::Centripetal => accumulate(&angles, f64::sqrt)?,
            Times::Given(t) => {
                if t.len() != q.len() {
                    return Err(CurveError::WrongLength {
                        what: "arena keyframe times (one per keyframe)",
                        expected: q.len(),
                        given: t.len(),
                    });
                }
                if let Some(index) = t.iter().position(|v| !v.is_finite()) {
                    return Err(CurveError::NotFinite {
                        what: "arena keyframe times",
                        index,
                    });
                }
                check_steps(t)?;
                t.clone()
            }
        };
        let phantoms = [double(q[1], q[0]), double(q[m - 1], q[m])];
        Ok(Track {
            keys: q,
            times,
            phantoms,
        })
    }

    /// The keyframes q0..qm (normalised, aligned).
    pub fn keys(&self) -> &[DQuat] {
        &self.keys
    }

    /// The keyframe times t0..tm.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The number m of keyframe intervals.
    pub fn intervals(&self) -> usize {
        self.keys.len() - 1
    }

    /// q_i for i = −1..m+1 (the phantoms at both ends).
    pub fn key(&self, i: isize) -> DQuat {
        let m = self.intervals() as isize;
        if i < 0 {
            self.phantoms[0]
        } else if i > m {
            self.phantoms[1]
        } else {
            self.keys[i as usize]
        }
    }

    /// t_i for i = −1..m+1 (t_{−1} = t0 − Δ0, t_{m+1} = tm + Δ_{m−1}).
    pub fn time(&self, i: isize) -> f64 {
        let m = self.intervals();
        let t = &self.times;
        if i < 0 {
            2.0 * t[0] - t[1]
        } else if i as usize > m {
            2.0 * t[m] - t[m - 1]
        } else {
            t[i as usize]
        }
    }

    /// Δ_i = t_{i+1} − t_i for i = −1..m (phantom spans at the ends).
    pub fn span(&self, i: isize) -> f64 {
        self.time(i + 1) - self.time(i)
    }
}

fn accumulate(angles: &[f64], f: fn(f64) -> f64) -> Result<Vec<f64>, CurveError> {
    let mut t = Vec::with_capacity(angles.len() + 1);
    t.push(0.0);
    for a in angles {
        t.push(t[t.len() - 1] + f(*a));
    }
    check_steps(&t)?;
    Ok(t)
}

fn check_steps(t: &[f64]) -> Result<(), CurveError> {
    for i in 0..t.len() - 1 {
        let d = t[i + 1] - t[i];
        if !(d > 0.0 && d.is_finite()) {
            return Err(CurveError::NotPositive {
                param: format!("keyframe time step t{} − t{i}", i + 1),
                value: d,
            });
        }
    }
    Ok(())
}

/// ln(a⁻¹b) of unit a, b: the body-frame chord θ n with a⁻¹b = (cos θ, n sin θ), so
/// |ln(a⁻¹b)| = θ = ∠(a, b), the S³ angle, and a exp(s ln(a⁻¹b)) = Slerp(a, b, s).
///
/// Errors: [`CurveError::Antipodal`] (a ≈ −b), naming keyframes `i`, `i + 1`.
pub(crate) fn rel_log(a: DQuat, b: DQuat, i: isize) -> Result<DVec3, CurveError> {
    log_unit(mul(conj(a), b)).ok_or(CurveError::Antipodal {
        what: KEYS,
        first: i.max(0) as usize,
        second: (i + 1).max(0) as usize,
    })
}

/// ω = vec(q⁻¹q′) of a unit q with derivative d.
pub(crate) fn omega_of(q: DQuat, d: DQuat) -> DVec3 {
    vector_part(mul(conj(q), d))
}

/// A method of the arena: a chain of pieces on [b_k, b_{k+1}] ([`ArenaCurve::breaks`]),
/// each analytic, evaluated with its one-sided limits at the breaks so that continuity
/// can be measured there.
pub trait ArenaCurve: SphereCurve {
    /// The method's id (`slerp`, `squad`, …: [`MethodSpec::id`]).
    fn id(&self) -> &'static str;

    /// Whether q(t_i) = q_i at every keyframe (exactly, to rounding).
    fn interpolates(&self) -> bool;

    /// The breaks b0 < … < bn between pieces: b0 = t0, bn = tm.
    fn breaks(&self) -> &[f64];

    /// q(t) and dq/dt on piece k (its formula, also at and slightly beyond its ends).
    fn piece_eval(&self, piece: usize, t: f64) -> Result<(DQuat, DQuat), CurveError>;

    /// ω(t) = vec(q⁻¹q′) on piece k.
    fn piece_omega(&self, piece: usize, t: f64) -> Result<DVec3, CurveError> {
        let (q, d) = self.piece_eval(piece, t)?;
        Ok(omega_of(q, d))
    }

    /// ω̇(t) on piece k. By default a second-order difference of the exact ω with step
    /// h = 10⁻⁴ Δ_k taken inside the piece (central, or one-sided within h of an end: never
    /// across a break), error ≈ h²|ω‴|/6 + ε|ω|/h (≈ 1e-9 relative); methods with a closed
    /// form override it.
    fn piece_omega_dot(&self, piece: usize, t: f64) -> Result<DVec3, CurveError> {
        let b = self.breaks();
        let (a, e) = (b[piece], b[piece + 1]);
        let h = 1e-4 * (e - a);
        let w = |s: f64| self.piece_omega(piece, s);
        Ok(if t - h < a {
            (w(t)? * -3.0 + w(t + h)? * 4.0 - w(t + 2.0 * h)?) / (2.0 * h)
        } else if t + h > e {
            (w(t)? * 3.0 - w(t - h)? * 4.0 + w(t - 2.0 * h)?) / (2.0 * h)
        } else {
            (w(t + h)? - w(t - h)?) / (2.0 * h)
        })
    }

    /// The piece containing t (the right one at a break, the last at bn; t clamped).
    fn locate(&self, t: f64) -> usize {
        let b = self.breaks();
        b.partition_point(|&x| x <= t)
            .saturating_sub(1)
            .min(b.len() - 2)
    }

    /// ω̇(t) (the right-hand piece at a break; t clamped to the domain).
    fn angular_acceleration(&self, t: f64) -> Result<DVec3, CurveError> {
        let t = clamp_to(self.breaks(), t)?;
        self.piece_omega_dot(self.locate(t), t)
    }
}

/// t clamped to [b0, bn]; an error for non-finite t.
pub(crate) fn clamp_to(b: &[f64], t: f64) -> Result<f64, CurveError> {
    if !t.is_finite() {
        return Err(CurveError::NotFinite {
            what: "arena parameter t",
            index: 0,
        });
    }
    Ok(t.max(b[0]).min(b[b.len() - 1]))
}

/// [`SphereCurve`] of an [`ArenaCurve`]: the domain [b0, bn], q and q′ on the piece that
/// holds t (clamped to the domain; the right-hand piece at a break).
macro_rules! sphere_curve_of_pieces {
    ($ty:ty) => {
        impl $crate::sphere::SphereCurve for $ty {
            fn domain(&self) -> (f64, f64) {
                let b = $crate::sphere::arena::ArenaCurve::breaks(self);
                (b[0], b[b.len() - 1])
            }

            fn point(&self, t: f64) -> Result<glam::DQuat, $crate::error::CurveError> {
                Ok(self.at(t)?.0)
            }

            fn derivative(&self, t: f64) -> Result<glam::DQuat, $crate::error::CurveError> {
                Ok(self.at(t)?.1)
            }
        }

        impl $ty {
            /// q(t) and q′(t) on the piece that holds t (clamped to the domain).
            pub fn at(
                &self,
                t: f64,
            ) -> Result<(glam::DQuat, glam::DQuat), $crate::error::CurveError> {
                use $crate::sphere::arena::ArenaCurve;
                let t = $crate::sphere::arena::clamp_to(self.breaks(), t)?;
                self.piece_eval(self.locate(t), t)
            }
        }
    };
}
pub(crate) use sphere_curve_of_pieces;

/// One method with its parameters.
#[derive(Clone, Debug, PartialEq)]
pub enum MethodSpec {
    /// Piecewise slerp.
    Slerp,
    /// Shoemake's squad.
    Squad,
    /// Catmull–Rom on S³ (cubic Bézier by slerp de Casteljau, Catmull–Rom tangents).
    CatmullRom,
    /// Kochanek–Bartels with tension, continuity, bias (each in [−1, 1]).
    KochanekBartels {
        /// Tension T.
        tension: f64,
        /// Continuity C.
        continuity: f64,
        /// Bias B.
        bias: f64,
    },
    /// The Barry–Goldman pyramid of slerps (non-uniform Catmull–Rom).
    BarryGoldman,
    /// The cumulative cubic B-spline of Kim, Kim and Shin.
    KimKimShin,
    /// The thesis's G¹ shape-parameter spline (3.2): one (λ1, λ2, λ3) for every segment and
    /// the tangent scale s.
    ShapeSpline {
        /// (λ1, λ2, λ3) of every segment.
        lambdas: [f64; 3],
        /// Tangent scale s ∈ [0, 4] (1 in the thesis).
        s: f64,
    },
    /// The thesis's cumulative λμ-B curve (3.4), exactly 4 keyframes.
    Cumulative {
        /// λ.
        lambda: f64,
        /// μ.
        mu: f64,
    },
}

/// The ids of the methods, in the table's order, with their parameter counts.
pub const METHODS: [(&str, usize); 8] = [
    ("slerp", 0),
    ("squad", 0),
    ("catmull-rom", 0),
    ("kochanek-bartels", 3),
    ("barry-goldman", 0),
    ("kim-kim-shin", 0),
    ("shape-spline", 4),
    ("cumulative", 2),
];

impl MethodSpec {
    /// The method's id.
    pub fn id(&self) -> &'static str {
        match self {
            MethodSpec::Slerp => "slerp",
            MethodSpec::Squad => "squad",
            MethodSpec::CatmullRom => "catmull-rom",
            MethodSpec::KochanekBartels { .. } => "kochanek-bartels",
            MethodSpec::BarryGoldman => "barry-goldman",
            MethodSpec::KimKimShin => "kim-kim-shin",
            MethodSpec::ShapeSpline { .. } => "shape-spline",
            MethodSpec::Cumulative { .. } => "cumulative",
        }
    }

    /// The method of `id` with its parameters `p` (as many as [`METHODS`] lists: KB
    /// (T, C, B); shape spline (λ1, λ2, λ3, s); cumulative (λ, μ)).
    ///
    /// Errors: [`CurveError::UnknownFamily`], [`CurveError::WrongLength`].
    pub fn from_id(id: &str, p: &[f64]) -> Result<MethodSpec, CurveError> {
        let count = METHODS
            .iter()
            .find(|(i, _)| *i == id)
            .ok_or(CurveError::UnknownFamily { id: id.to_owned() })?
            .1;
        if p.len() != count {
            return Err(CurveError::WrongLength {
                what: "arena method parameters",
                expected: count,
                given: p.len(),
            });
        }
        Ok(match id {
            "slerp" => MethodSpec::Slerp,
            "squad" => MethodSpec::Squad,
            "catmull-rom" => MethodSpec::CatmullRom,
            "kochanek-bartels" => MethodSpec::KochanekBartels {
                tension: p[0],
                continuity: p[1],
                bias: p[2],
            },
            "barry-goldman" => MethodSpec::BarryGoldman,
            "kim-kim-shin" => MethodSpec::KimKimShin,
            "shape-spline" => MethodSpec::ShapeSpline {
                lambdas: [p[0], p[1], p[2]],
                s: p[3],
            },
            _ => MethodSpec::Cumulative {
                lambda: p[0],
                mu: p[1],
            },
        })
    }

    /// The method built on `track`. Errors: the method's own (parameters out of range, the
    /// cumulative curve on other than 4 keyframes, antipodal constructions).
    pub fn build(&self, track: &Track) -> Result<Box<dyn ArenaCurve>, CurveError> {
        Ok(match *self {
            MethodSpec::Slerp => Box::new(piecewise::PiecewiseSlerp::new(track)?),
            MethodSpec::Squad => Box::new(squad::Squad::new(track)?),
            MethodSpec::CatmullRom => Box::new(hermite::CatmullRom::new(track)?),
            MethodSpec::KochanekBartels {
                tension,
                continuity,
                bias,
            } => Box::new(hermite::KochanekBartels::new(
                track, tension, continuity, bias,
            )?),
            MethodSpec::BarryGoldman => Box::new(barry_goldman::BarryGoldman::new(track)?),
            MethodSpec::KimKimShin => Box::new(kks::KimKimShin::new(track)?),
            MethodSpec::ShapeSpline { lambdas, s } => {
                Box::new(ours::ShapeSpline::new(track, lambdas, s)?)
            }
            MethodSpec::Cumulative { lambda, mu } => {
                Box::new(ours::Cumulative::new(track, lambda, mu)?)
            }
        })
    }
}
