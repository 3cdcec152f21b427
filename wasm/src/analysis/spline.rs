//! [`Spline`]: a curve of any registry family built once from its flat inputs (the layout
//! the facade shares with JS: `family`, `degree`, the control polygon xyz after xyz,
//! `closed`, and the global, segment and joint parameters in registry order), every input
//! validated by the registry ([`crate::registry::FamilySpec::build`]). It keeps its inputs,
//! so that each quantity of chapters 1–2 the R³ constructions of the library API report
//! (issue 13) is one call on it: the segments' ordinary Bézier forms
//! ([`crate::curve::bezier_form`]), the geometry at the global parameter
//! ([`super::spline_geometry`]), the λμ-B end curvatures of 2.1.2
//! ([`crate::curve::end_curvature`]), the Gamma- and Beta-splines' own constructions (2.1.2,
//! 2.2.2) and the joint continuity ([`super::continuity`]).

use glam::DVec3;

use super::continuity::{piecewise_continuity, JointContinuity, Tolerances};
use super::spline_geometry::{geometry_at, segment_bezier_forms, GlobalGeometry};
use crate::basis::LambdaMu;
use crate::curve::end_curvature::{end_curvatures, EndCurvatures};
use crate::curve::{BetaJoint, BetaSpline, GammaSpline, Piecewise};
use crate::error::CurveError;
use crate::registry::{self, build, control_points, FamilySpec, Inputs};

/// A registry spline, validated and built, with the inputs it was built from.
#[derive(Clone, Debug)]
pub struct Spline {
    /// The family's registry entry.
    pub spec: &'static FamilySpec,
    /// The degree n, checked against the family's range.
    pub degree: usize,
    /// The control polygon.
    pub points: Vec<DVec3>,
    /// Whether the polygon is closed.
    pub closed: bool,
    /// Global parameters, in registry order.
    pub global: Vec<f64>,
    /// Segment parameters (segment i at i·k..(i+1)·k).
    pub segment: Vec<f64>,
    /// Joint parameters, laid out like `segment`.
    pub joint: Vec<f64>,
    /// The curve itself, in the shared piecewise form.
    pub curve: Piecewise,
}

impl Spline {
    /// Validates the flat inputs of family `family` (its id) and builds its curve: errors as
    /// the registry gives them (unknown family, degree, point count, coordinates, every
    /// parameter against its hard range, the construction's own).
    pub fn new(
        family: &str,
        degree: i64,
        points: &[f64],
        closed: bool,
        global: &[f64],
        segment: &[f64],
        joint: &[f64],
    ) -> Result<Spline, CurveError> {
        let spec = registry::family(family)?;
        let degree = spec.check_degree(degree)?;
        let mut s = Spline {
            spec,
            degree,
            points: control_points(points, points.len() / 3)?,
            closed,
            global: global.to_vec(),
            segment: segment.to_vec(),
            joint: joint.to_vec(),
            curve: Piecewise::uniform(Vec::new(), false),
        };
        let mut curve = Piecewise::uniform(Vec::new(), false);
        spec.build(&s.inputs(), &mut curve)?;
        s.curve = curve;
        Ok(s)
    }

    /// The inputs as the registry reads them.
    pub fn inputs(&self) -> Inputs<'_> {
        Inputs {
            degree: self.degree,
            points: &self.points,
            closed: self.closed,
            global: &self.global,
            segment: &self.segment,
            joint: &self.joint,
        }
    }

    /// The Bernstein degree D of every segment's polynomial
    /// ([`FamilySpec::segment_bezier_degree`]).
    pub fn bezier_degree(&self) -> usize {
        self.spec.segment_bezier_degree(self.degree)
    }

    /// Each segment's ordinary Bézier points Q_0..Q_D (P(t) = Σ Q_j B_{j,D}(t)).
    pub fn bezier_forms(&self) -> Result<Vec<Vec<DVec3>>, CurveError> {
        segment_bezier_forms(&self.curve, self.bezier_degree())
    }

    /// The geometry at each global parameter u ∈ [0, Σ Δ_i] ([`geometry_at`]).
    pub fn geometry_at(&self, us: &[f64]) -> Result<Vec<GlobalGeometry>, CurveError> {
        geometry_at(&self.curve, &self.bezier_forms()?, us)
    }

    /// κ(0), κ(1) of every λμ-B segment by the formulas of 2.1.2 beside the measured ones
    /// ([`end_curvatures`]), each segment with its own λ, μ (a single curve's: the global
    /// ones). A family without λμ-B segments is an `unknown-family` error.
    pub fn end_curvatures(&self) -> Result<Vec<EndCurvatures>, CurveError> {
        if !self.spec.lambda_mu_segments(self.degree) {
            return Err(CurveError::UnknownFamily {
                id: format!("{} (no λμ-B segments)", self.spec.id),
            });
        }
        let single = self.segment.is_empty();
        let k = if single {
            2
        } else {
            self.segment.len() / self.curve.len()
        };
        Ok(self
            .curve
            .segments
            .iter()
            .enumerate()
            .map(|(i, seg)| {
                let lm = if single {
                    &self.global[..2]
                } else {
                    &self.segment[i * k..i * k + 2]
                };
                let p: [DVec3; 4] = [0, 1, 2, 3].map(|j| seg.points()[j]);
                end_curvatures(&p, LambdaMu::new(lm[0], lm[1]))
            })
            .collect())
    }

    /// `Ok` when this is a spline of the family `id`, whose own construction is asked for.
    fn expect_family(&self, id: &str, what: &str) -> Result<(), CurveError> {
        if self.spec.id == id {
            return Ok(());
        }
        Err(CurveError::UnknownFamily {
            id: format!("{} (not a {what})", self.spec.id),
        })
    }

    /// The Gamma-spline's construction (2.1.2; family `gamma` only).
    pub fn gamma(&self) -> Result<GammaSpline, CurveError> {
        self.expect_family("gamma", "Gamma-spline")?;
        build::gamma_construction(self.spec, &self.inputs())
    }

    /// The Beta-spline's construction and its joints (2.2.2; family `beta` only).
    pub fn beta(&self) -> Result<(BetaSpline, Vec<BetaJoint>), CurveError> {
        self.expect_family("beta", "Beta-spline")?;
        build::beta_construction(self.spec, &self.inputs())
    }

    /// The continuity of every joint at the default tolerances ([`piecewise_continuity`]).
    pub fn continuity(&self) -> Vec<JointContinuity> {
        piecewise_continuity(&self.curve, &Tolerances::default())
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    fn polygon(count: usize) -> Vec<f64> {
        (0..count)
            .flat_map(|i| {
                let a = i as f64 * 0.8;
                [3.0 * a.cos(), 2.0 * a.sin(), 0.3 * i as f64]
            })
            .collect()
    }

    /// The Gamma-spline's end curvatures by the formula of 2.1.2 equal the measured ones.
    #[test]
    fn end_curvature_formulas_match_the_measured_curvature() {
        let s = Spline::new(
            "gamma",
            3,
            &polygon(6),
            false,
            &[],
            &[0.5, -1.0, 1.0, 2.0, 0.3, 0.7, -0.5, 1.5, 1.2],
            &[0.8, 1.3],
        )
        .unwrap();
        let e = s.end_curvatures().unwrap();
        assert_eq!(e.len(), 3);
        for c in e {
            for k in 0..2 {
                let (f, m) = (c.formula[k].unwrap(), c.measured[k].unwrap());
                assert!((f - m).abs() <= 1e-9 * m.abs().max(1.0), "{f} vs {m}");
            }
        }
    }

    /// A family's own construction is refused with a typed error for another family, and a
    /// family without λμ-B segments has no end curvatures.
    #[test]
    fn constructions_of_another_family_are_typed_errors() {
        let s = Spline::new("liu_tan_cubic", 3, &polygon(5), false, &[], &[0.5; 3], &[]).unwrap();
        for code in [
            s.gamma().err().map(|e| e.code()),
            s.beta().err().map(|e| e.code()),
            s.end_curvatures().err().map(|e| e.code()),
        ] {
            assert_eq!(code, Some("unknown-family"));
        }
    }
}
