//! Curves on the unit sphere S³ of unit quaternions (thesis chapter 3), pure Rust.
//!
//! ## Conventions (MATH.md, "Conventions")
//! - Quaternions are glam [`DQuat`]s internally (glam stores (x, y, z, w)); the public order of
//!   arrays, URLs and files is scalar first, q = (w, x, y, z) = w + xi + yj + zk, converted at
//!   the boundary only by [`quat::from_wxyz`] / [`quat::to_wxyz`]. Products are Hamilton's.
//! - Points of S³ are *not* orientations: q and −q are different points, slerp does not flip
//!   hemispheres, and antipodal pairs are a typed error ([`crate::error::CurveError::Antipodal`],
//!   within [`ANTIPODAL_TOLERANCE`]). Inputs of curves are normalised on entry; the algebra of
//!   any quaternion (`quat::*_checked`, issue 13) normalises nothing.
//! - Derivatives are d/dt of the local parameter, as 4-vectors dq/dt = q ω (ω pure).
//!
//! ## Module map
//! - [`quat`] — the algebra (1.3): product, conjugate, inverse, norm, exp, log, powers — of unit
//!   quaternions, and (the `*_checked` functions) of any quaternion, unit or not.
//! - [`slerp`] — [`slerp::slerp_points`] and [`slerp::slerp_orientations`], the hoisted
//!   [`slerp::GreatArc`] with its derivatives, Double and Bisect (3.2.2).
//! - [`bezier`] — Algorithm 1 (3.1.2) for the generalized Bernstein basis of any degree:
//!   [`bezier::SphereBezier`], its point, derivative and end tangents (3-7..3-9).
//! - [`joining`] — Theorem 1 (3.2.1): the G¹ joining of two Algorithm-1 curves, and its check.
//! - [`spline`] — G¹ interpolating spline of cubic segments (3.2): [`spline::SphereSpline`],
//!   its inner Bézier points, end tangents, joint ratios μ_i, chord- and arc-length knots.
//! - [`cumulative`] — the cumulative-basis λμ-B quaternion curve (3.4) with Q′, Q″:
//!   [`cumulative::CumulativeCurve`].
//! - [`projection`] — S³ → R³ (drop-the-fourth-component "w=0" view of the thesis's figures,
//!   stereographic from either pole), a 4D rotation applied first, and adaptive sampling into
//!   polylines that break where the curve nears the projection pole.
//! - [`batch`] — evaluation at many caller-given t on the fast kernels (points) and the
//!   hoisted exact formulas (derivatives, the cumulative curve); compiled with the cargo
//!   feature `api` only (the library module), so that the S³ viewer module stays in budget.
//! - [`sampling`] — the one adaptive sampler of projected curves, writing into a sink
//!   (polylines for the API, f32 segments for the viewer).
//! - [`kinds`] — the table of S³ curve kinds: ids, labels, point counts, parameter labels,
//!   boxes and hard ranges, validation; [`warnings`] — what is said of parameters outside
//!   their box.
//! - [`curve`] — [`curve::S3Curve`], one curve of any kind, with the spline's chain rule.
//! - [`drag`] — the point of S³ under a dragged pointer; [`grid`] — arcs and reference grid.
//! - [`viewer`] — the viewer's allocation-free sampler of one curve and its outputs.
//! - [`flat`] — the stateless entry points on flat scalar-first arrays (the API's functions);
//!   [`constructions`] — the same for the constructions of chapter 3 (the library's `s3c`).
//! - [`examples`] — the data of the thesis's examples 1–3 (3.3).
//! - `arena` — the rotation-spline arena (issue 16): the standard methods of animation and
//!   ours on the same keyframes, with their measurements (cargo feature `api` only).
//!
//! Every curve implements [`SphereCurve`], against which sampling is written once.

pub mod arena;
#[cfg(feature = "api")]
pub mod batch;
pub mod bezier;
pub mod constructions;
pub mod cumulative;
pub mod curve;
pub mod drag;
pub mod examples;
pub mod fast_slerp;
pub mod fast_trig;
pub mod flat;
pub mod grid;
pub mod joining;
pub mod kinds;
pub mod lanes;
pub mod projection;
pub mod quat;
pub mod sampling;
pub mod slerp;
pub mod spline;
pub mod viewer;
pub mod warnings;

use glam::{DQuat, DVec3};

use crate::error::CurveError;

/// Two points of S³ closer than this (in angle, radians) to antipodal are treated as
/// antipodal: the great circle through them — needed by slerp, Bisect and the log of their
/// quotient — is then determined only to about ε/1e-8 ≈ 2e-8, so we report an error instead.
pub const ANTIPODAL_TOLERANCE: f64 = 1e-8;

/// A parametric curve on S³ (the S³ analogue of [`crate::analysis::ParamCurve3`]).
pub trait SphereCurve {
    /// The parameter interval [t_start, t_end] (local [0, 1] for single curves, the knot
    /// range for splines).
    fn domain(&self) -> (f64, f64);

    /// The point q(t) ∈ S³.
    fn point(&self, t: f64) -> Result<DQuat, CurveError>;

    /// The first derivative dq/dt, a 4-vector tangent to S³ at q(t).
    fn derivative(&self, t: f64) -> Result<DQuat, CurveError>;

    /// The angular velocity ω(t) = q(t)⁻¹ q′(t) (pure, so returned as its vector part):
    /// q′ = q ω.
    fn angular_velocity(&self, t: f64) -> Result<DVec3, CurveError> {
        let (q, d) = (self.point(t)?, self.derivative(t)?);
        Ok(quat::vector_part(quat::mul(quat::conj(q), d)))
    }
}
