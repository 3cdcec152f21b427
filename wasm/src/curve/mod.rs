//! Curves built on a basis: the Bézier curve of any [`crate::basis::Basis`] and the degree
//! elevation of a generalized Bernstein curve to an ordinary Bézier curve.

pub mod bezier;
pub mod degree_elevation;
pub mod piecewise;

pub use bezier::BasisBezier;
pub use degree_elevation::{de_casteljau, elevate};
pub use piecewise::Piecewise;
