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
//!   polynomial of the family's degree n (Liu–Tan and Xu–Wang, cubic and quartic, 1.2.3, 1.2.4);
//!   a single curve's two-term basis is a staircase of degree n + 1 (λμ-B, generalized
//!   Bernstein, Wu, Wu–Xia: [`crate::basis::form`]).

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

    /// The Bernstein degree D of a segment's polynomial (module doc): n + 1 for the
    /// two-term (staircase) bases of the single curves and the λμ-B segments
    /// ([`crate::basis::form`]), n for the B-spline-like families.
    pub fn segment_bezier_degree(&self, n: usize) -> usize {
        if self.topology == Topology::Single || self.lambda_mu_segments(n) {
            n + 1
        } else {
            n
        }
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
        assert_eq!(degree("beta"), 4);
        assert_eq!(degree("liu_tan_cubic"), 3);
        assert_eq!(degree("lambda_mu"), 4);
        assert!(family("gamma").unwrap().lambda_mu_segments(3));
        assert!(family("lambda_mu").unwrap().lambda_mu_segments(3));
        assert!(!family("xu_wang_cubic").unwrap().lambda_mu_segments(3));
        let e = family("liu_tan_cubic").unwrap().segment_basis(3, &[99.0]);
        assert_eq!(e.err().unwrap().code(), "param-out-of-range");
    }

    /// The Bernstein degree of every family's segments is right: the Bézier form read off
    /// the ends at that degree is the segment, values and derivatives, at every t (a degree
    /// too small would miss the top coefficient).
    #[test]
    fn every_segment_is_its_bezier_form_at_the_stated_degree() {
        use crate::analysis::spline_geometry::segment_bezier_forms;
        use crate::curve::bezier_form::{bezier_derivative, MAX_END_DEGREE};
        use crate::curve::{ParamCurve3, Piecewise};
        use crate::registry::{Inputs, Scope};
        use glam::DVec3;
        for f in FAMILIES {
            for n in f.min_degree..=f.max_degree {
                let d = f.segment_bezier_degree(n);
                if d > MAX_END_DEGREE {
                    continue;
                }
                let count = f.control_points(n);
                let points: Vec<DVec3> = (0..count)
                    .map(|i| DVec3::new((i as f64).cos(), (1.3 * i as f64).sin(), 0.1 * i as f64))
                    .collect();
                let segs = f.segments(n, count, false).unwrap();
                // Parameters away from their defaults (inside the box).
                let k = |scope, copies: usize| -> Vec<f64> {
                    let specs = f.scoped(n, scope);
                    (0..copies)
                        .flat_map(|_| {
                            specs
                                .iter()
                                .map(|p| p.default + 0.3 * (p.max.min(p.hard_max) - p.default))
                        })
                        .collect()
                };
                let (g, s, j) = (
                    k(Scope::Global, 1),
                    k(Scope::Segment, segs),
                    k(Scope::Joint, f.joints(segs, false)),
                );
                let inputs = Inputs {
                    degree: n,
                    points: &points,
                    closed: false,
                    global: &g,
                    segment: &s,
                    joint: &j,
                };
                let mut c = Piecewise::uniform(Vec::new(), false);
                f.build(&inputs, &mut c).unwrap();
                let forms = segment_bezier_forms(&c, d).unwrap();
                for (seg, q) in c.segments.iter().zip(&forms) {
                    for i in 0..=20 {
                        let t = i as f64 / 20.0;
                        for order in 0..=2 {
                            let (a, b) = (bezier_derivative(q, t, order), seg.eval(t, order));
                            assert!(
                                (a - b).length() < 1e-11 * (1.0 + b.length()),
                                "{} n={n} order {order} t {t}: {a} vs {b}",
                                f.id
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn segment_basis_refuses_bad_parameters() {
        let e = family("liu_tan_cubic").unwrap().segment_basis(3, &[99.0]);
        assert_eq!(e.err().unwrap().code(), "param-out-of-range");
    }
}
