//! What a family's segments are, read off its registry entry: the basis of one segment from
//! that segment's parameters (so that a spline family's basis can be evaluated like a single
//! curve's), whether the segments are cubic λμ-B (1.1), and the Bernstein degree of their
//! polynomials (for their ordinary Bézier form, [`crate::curve::bezier_form`]).
//!
//! The rules use only the entry's data: its topology, construction and parameter keys.
//! - A segment is λμ-B when it has 4 functions and its parameters begin with the keys
//!   `lambda`, `mu` (the λμ-B curve itself and the joined, Gamma- and Beta-splines of 2.1, 2.2,
//!   whose builders make λμ-B segments from exactly those two).
//! - The λμ-B basis is the staircase of degree n + 1 = 4 (it is the generalized Bernstein basis
//!   of degree 3 with λ1 = λ, λ2 = 0, λ3 = μ, 3.1.1); a B-spline-like family's segment is a
//!   polynomial of the family's degree n (Liu–Tan and Xu–Wang, cubic and quartic, 1.2.3, 1.2.4).

use super::{Construction, FamilySpec, Scope, Topology};
use crate::basis::{shared, LambdaMu, SharedBasis};
use crate::error::CurveError;

impl FamilySpec {
    /// The parameters one segment's basis depends on: the global ones of a single curve, the
    /// segment ones of a spline.
    fn segment_scope(&self) -> Scope {
        match self.topology {
            Topology::Single => Scope::Global,
            Topology::Spline { .. } => Scope::Segment,
        }
    }

    /// Whether the segments are cubic λμ-B segments (module doc).
    pub fn lambda_mu_segments(&self, n: usize) -> bool {
        let window = match self.topology {
            Topology::Single => n + 1,
            Topology::Spline { window, .. } => window,
        };
        let keys: Vec<String> = self
            .scoped(n, self.segment_scope())
            .into_iter()
            .map(|p| p.key)
            .collect();
        window == 4 && keys.len() >= 2 && keys[0] == "lambda" && keys[1] == "mu"
    }

    /// The Bernstein degree D of a segment's polynomial for a spline family (module doc);
    /// `None` for a single curve.
    pub fn segment_bezier_degree(&self, n: usize) -> Option<usize> {
        if self.topology == Topology::Single {
            return None;
        }
        Some(if self.lambda_mu_segments(n) { n + 1 } else { n })
    }

    /// The validated basis of one segment at degree n from that segment's parameters (every
    /// segment-scope parameter of the family, in registry order; a single curve's global
    /// ones): `Segments` families by their constructor, λμ-B segments as [`LambdaMu`].
    pub fn segment_basis(&self, n: i64, values: &[f64]) -> Result<SharedBasis, CurveError> {
        let n = self.check_degree(n)?;
        super::validate_values(&self.scoped(n, self.segment_scope()), values)?;
        match self.construction {
            Construction::Single(basis) => Ok(basis(n, values)),
            Construction::Segments(basis) => Ok(basis(values)),
            Construction::Curve(_) if self.lambda_mu_segments(n) => {
                Ok(shared(LambdaMu::new(values[0], values[1])))
            }
            Construction::Curve(_) => Err(CurveError::NotSingle { family: self.id }),
        }
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::super::{family, FAMILIES};

    #[test]
    fn every_spline_family_has_a_segment_basis_and_degree() {
        for f in FAMILIES {
            let n = f.default_degree;
            let values: Vec<f64> = f
                .scoped(n, f.segment_scope())
                .into_iter()
                .map(|p| p.default)
                .collect();
            let b = f.segment_basis(n as i64, &values).unwrap();
            let sum: f64 = b.eval_array(0.3, 0).iter().sum();
            assert!((sum - 1.0).abs() < 1e-14, "{}", f.id);
        }
        let degree = |id| family(id).unwrap().segment_bezier_degree(3);
        assert_eq!(degree("beta"), Some(4));
        assert_eq!(degree("liu_tan_cubic"), Some(3));
        assert_eq!(degree("lambda_mu"), None);
        assert!(family("gamma").unwrap().lambda_mu_segments(3));
        assert!(family("lambda_mu").unwrap().lambda_mu_segments(3));
        assert!(!family("xu_wang_cubic").unwrap().lambda_mu_segments(3));
        let e = family("liu_tan_cubic").unwrap().segment_basis(3, &[99.0]);
        assert_eq!(e.err().unwrap().code(), "param-out-of-range");
    }
}
