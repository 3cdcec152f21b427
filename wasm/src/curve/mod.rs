//! Curves built on a basis: the Bézier curve of any [`crate::basis::Basis`], the degree
//! elevation of a generalized Bernstein curve to an ordinary Bézier curve, the G¹/G² joining
//! of λμ-B segments (2.2.1) and the Gamma- (2.1) and Beta-splines (2.2) built from them; and
//! the curve trait they implement, [`ParamCurve3`], with the local differential geometry it
//! offers — [`curvature`](mod@curvature) (κ = |r′×r″|/|r′|³ and the curvature vector, MATH.md
//! "Conventions"), [`torsion`](mod@torsion) (τ = (r′×r″)·r‴ / |r′×r″|²) and
//! [`third_derivative`] (the numerical r‴ behind [`ParamCurve3::d3`]); the ordinary Bézier
//! form of a polynomial segment with its exact derivatives ([`bezier_form`]), the global
//! parameter of a piecewise curve ([`global_parameter`]), the λμ-B end curvatures of 2.1.2
//! ([`end_curvature`]), one G² joint by the Beta-constraints ([`beta_joint`]) and the Gamma-
//! and Beta-splines' own quantities ([`gamma_quantities`], [`beta_quantities`]).

pub mod batch;
pub mod beta_joint;
pub mod beta_quantities;
pub mod beta_spline;
pub mod bezier;
pub mod bezier_form;
pub mod curvature;
pub mod degree_elevation;
pub mod end_curvature;
pub mod gamma_quantities;
pub mod gamma_spline;
pub mod global_parameter;
pub mod joining;
pub mod param_curve;
pub mod piecewise;
pub mod third_derivative;
pub mod torsion;

pub use beta_spline::{beta_spline, BetaJoint, BetaSpline};
pub use bezier::BasisBezier;
pub use degree_elevation::{de_casteljau, elevate};
pub use gamma_spline::{gamma_spline, GammaSpline};
pub use param_curve::ParamCurve3;
pub use piecewise::Piecewise;
