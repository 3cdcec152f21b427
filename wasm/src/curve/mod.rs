//! Curves built on a basis: the Bézier curve of any [`crate::basis::Basis`], the degree
//! elevation of a generalized Bernstein curve to an ordinary Bézier curve, the G¹/G² joining
//! of λμ-B segments (2.2.1) and the Gamma- (2.1) and Beta-splines (2.2) built from them.

pub mod batch;
pub mod beta_spline;
pub mod bezier;
pub mod degree_elevation;
pub mod gamma_spline;
pub mod joining;
pub mod piecewise;

pub use beta_spline::{beta_spline, BetaJoint, BetaSpline};
pub use bezier::BasisBezier;
pub use degree_elevation::{de_casteljau, elevate};
pub use gamma_spline::{gamma_spline, GammaSpline};
pub use piecewise::Piecewise;
