//! The R³ constructions of chapters 1–2 in the library module (cargo feature `api`, issue 13):
//! every quantity of a spline family in f64, as JS objects with named fields (arrays as
//! `Float64Array`, xyz per point; NaN where a quantity is undefined), validated through the
//! registry like every other function and failing with the same typed `CurveError`s.
//!
//! A spline is passed once, as the registry's flat inputs, to the constructor of
//! [`R3Spline`] (the core's [`Spline`]: validated and built there); each construction is a
//! method of it that delegates to the core and names the fields:
//! - [`R3Spline::bezier_points`] — [`Spline::bezier_forms`]
//! - [`R3Spline::geometry`] — [`crate::analysis::spline_geometry`]
//! - [`R3Spline::end_curvatures`] — [`crate::curve::end_curvature`]
//! - [`R3Spline::gamma_quantities`] — [`crate::curve::gamma_quantities`]
//! - [`R3Spline::beta_quantities`] — [`crate::curve::beta_quantities`]
//! - [`R3Spline::continuity`] — [`crate::analysis::continuity`]
//!
//! and two functions take no spline: [`segment_basis_values`]
//! ([`crate::registry::flat::segment_basis_values`]) and [`beta_joint`]
//! ([`crate::curve::beta_joint`]).

use glam::DVec3;
use js_sys::{Array, Float64Array, Object, Reflect};
use wasm_bindgen::prelude::*;

use super::error::to_js;
use crate::analysis::continuity::Residual;
use crate::analysis::spline::Spline;
use crate::analysis::spline_geometry::GlobalGeometry;
use crate::analysis::ParamCurve3;
use crate::curve::beta_joint as core_beta_joint;
use crate::curve::beta_quantities::AbsoluteResidual;
use crate::error::CurveError;
use crate::registry::{control_points, flat};

// ---------------------------------------------------------------------------------------
// JS values.

fn object(fields: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in fields {
        // Reflect::set fails only on frozen objects; a fresh one is not.
        let _ = Reflect::set(&o, &JsValue::from_str(k), v);
    }
    o.into()
}

fn f64s(v: &[f64]) -> JsValue {
    Float64Array::from(v).into()
}

fn xyz(points: &[DVec3]) -> JsValue {
    let flat: Vec<f64> = points.iter().flat_map(|p| p.to_array()).collect();
    f64s(&flat)
}

fn num(v: f64) -> JsValue {
    JsValue::from_f64(v)
}

fn opt(v: Option<f64>) -> JsValue {
    num(v.unwrap_or(f64::NAN))
}

fn indices(v: &[usize]) -> JsValue {
    v.iter().map(|i| num(*i as f64)).collect::<Array>().into()
}

fn list(items: impl IntoIterator<Item = JsValue>) -> JsValue {
    items.into_iter().collect::<Array>().into()
}

fn residual(value: f64, relative: f64) -> JsValue {
    object(&[("value", num(value)), ("relative", num(relative))])
}

fn opt_residual(r: Option<Residual>) -> JsValue {
    r.map_or(JsValue::NULL, |r| residual(r.value, r.relative))
}

fn abs_residual(r: AbsoluteResidual) -> JsValue {
    residual(r.value, r.relative)
}

// ---------------------------------------------------------------------------------------
// The spline and its constructions.

/// A spline of any registry family, validated and built once from its flat inputs; each
/// construction of chapters 1–2 is a method. Free it (`free()`) when done.
#[wasm_bindgen]
pub struct R3Spline(Spline);

#[wasm_bindgen]
impl R3Spline {
    /// The spline of `family` at `degree` on the control polygon `points` (xyz), open or
    /// `closed`, with its `global`, `segment` (segment i at i·k..) and `joint` parameters in
    /// registry order: every input validated (a typed `CurveError` otherwise).
    #[wasm_bindgen(constructor)]
    pub fn new(
        family: &str,
        degree: i32,
        points: &[f64],
        closed: bool,
        global: &[f64],
        segment: &[f64],
        joint: &[f64],
    ) -> Result<R3Spline, JsValue> {
        Spline::new(
            family,
            degree.into(),
            points,
            closed,
            global,
            segment,
            joint,
        )
        .map(R3Spline)
        .map_err(to_js)
    }

    /// Per segment: `{ segment, knot, span, controlPoints, bezierDegree, bezierPoints }` — the
    /// points the segment's basis weights (λμ-B Bézier points P_{3j}..P_{3j+3} for the λμ-B
    /// splines of 2.1, 2.2; the de Boor window for Liu–Tan, Xu–Wang), its ordinary Bézier points
    /// Q_0..Q_D (P(t) = Σ Q_j B_{j,D}(t), D = 4 for λμ-B segments, the family degree for the
    /// B-spline-like ones), and its knot u_i and span Δ_i of the global parameter.
    #[wasm_bindgen(js_name = bezierPoints)]
    pub fn bezier_points(&self) -> Result<JsValue, JsValue> {
        let (c, d) = (&self.0.curve, self.0.bezier_degree());
        let (forms, knots) = (self.0.bezier_forms().map_err(to_js)?, c.knots());
        Ok(list(c.segments.iter().zip(&forms).enumerate().map(
            |(i, (seg, q))| {
                object(&[
                    ("segment", num(i as f64)),
                    ("knot", num(knots[i])),
                    ("span", num(c.spans[i])),
                    ("controlPoints", xyz(seg.points())),
                    ("bezierDegree", num(d as f64)),
                    ("bezierPoints", xyz(q)),
                ])
            },
        )))
    }

    /// The local geometry at each global parameter u ∈ [0, Σ Δ_i] (segment i on
    /// [u_i, u_i + Δ_i]; a joint's u belongs to the outgoing segment): `{ segment, t, point,
    /// d1, d2, d3, curvature, curvatureVector, torsion }`, each a `Float64Array` (xyz per u for
    /// the vectors). r⁽ᵏ⁾(u) = S_i⁽ᵏ⁾(t)/Δ_iᵏ, r‴ exact from the segment's Bézier form; κ, the
    /// curvature vector and τ (NaN where undefined) as in [`crate::analysis::spline_geometry`].
    pub fn geometry(&self, us: &[f64]) -> Result<JsValue, JsValue> {
        let g = self.0.geometry_at(us).map_err(to_js)?;
        let col = |f: &dyn Fn(&GlobalGeometry) -> f64| f64s(&g.iter().map(f).collect::<Vec<_>>());
        let vec = |f: &dyn Fn(&GlobalGeometry) -> DVec3| xyz(&g.iter().map(f).collect::<Vec<_>>());
        Ok(object(&[
            ("segment", col(&|x| x.segment as f64)),
            ("t", col(&|x| x.t)),
            ("point", vec(&|x| x.point)),
            ("d1", vec(&|x| x.derivatives[0])),
            ("d2", vec(&|x| x.derivatives[1])),
            ("d3", vec(&|x| x.derivatives[2])),
            ("curvature", col(&|x| x.curvature.unwrap_or(f64::NAN))),
            (
                "curvatureVector",
                vec(&|x| x.curvature_vector.unwrap_or(DVec3::NAN)),
            ),
            ("torsion", col(&|x| x.torsion.unwrap_or(f64::NAN))),
        ]))
    }

    /// Per λμ-B segment (the λμ-B curve, the joined λμ-B segments, Gamma- and Beta-splines):
    /// `{ segment, formula: [κ(0), κ(1)], measured: [κ(0), κ(1)] }` — κ(0) = 6/(3+λ)² ·
    /// |ΔP0×ΔP1|/|ΔP0|³, κ(1) = 6/(3+μ)² · |ΔP1×ΔP2|/|ΔP2|³ (2.1.2, from eq. 2-6) beside
    /// |r′×r″|/|r′|³ of the segment's derivatives (NaN where undefined). A family without
    /// λμ-B segments is an `unknown-family` error.
    #[wasm_bindgen(js_name = endCurvatures)]
    pub fn end_curvatures(&self) -> Result<JsValue, JsValue> {
        let e = self.0.end_curvatures().map_err(to_js)?;
        let pair = |k: [Option<f64>; 2]| f64s(&k.map(|v| v.unwrap_or(f64::NAN)));
        Ok(list(e.iter().enumerate().map(|(i, e)| {
            object(&[
                ("segment", num(i as f64)),
                ("formula", pair(e.formula)),
                ("measured", pair(e.measured)),
            ])
        })))
    }

    /// The Gamma-spline's own quantities (2.1.2; family `gamma` only): `{ knots, joints: [{
    /// joint, vertex, r, rIncomingEdge, rOutgoingEdge, c1Ratio, c1RatioMeasured }] }` — r given
    /// and read back from the Bézier points on both edges at the joint's vertex d_{i+2}, and
    /// the C¹ ratio a1/a2 of eq. 2-1 by its formula and measured.
    #[wasm_bindgen(js_name = gammaQuantities)]
    pub fn gamma_quantities(&self) -> Result<JsValue, JsValue> {
        let g = self.0.gamma().map_err(to_js)?;
        let joints = g.joint_quantities(&self.0.points, &self.0.joint);
        Ok(object(&[
            ("knots", f64s(&self.0.curve.knots())),
            (
                "joints",
                list(joints.iter().map(|q| {
                    object(&[
                        ("joint", num(q.joint as f64)),
                        ("vertex", num(q.vertex as f64)),
                        ("r", num(q.r)),
                        ("rIncomingEdge", num(q.r_incoming_edge)),
                        ("rOutgoingEdge", num(q.r_outgoing_edge)),
                        ("c1Ratio", num(q.c1_ratio)),
                        ("c1RatioMeasured", num(q.c1_ratio_measured)),
                    ])
                })),
            ),
        ]))
    }

    /// The Beta-spline's own quantities and labelling (2.2.2; family `beta` only): `{ segments:
    /// [{ segment, polygon: [j..j+3], edge: [j+1, j+2] }], joints: [{ joint, thesisIndex,
    /// incoming, outgoing, vertex, beta1, beta2, muIn, lambdaOut, gammaTilde, k, point, e,
    /// constraints: { position, first, second } }] }` (indices mod N when closed; our joint i
    /// is the thesis's joint i + 1; each constraint residual `{ value, relative }`).
    #[wasm_bindgen(js_name = betaQuantities)]
    pub fn beta_quantities(&self) -> Result<JsValue, JsValue> {
        let (b, joints) = self.0.beta().map_err(to_js)?;
        let n = self.0.points.len();
        let segments = b.segment_labels(n).into_iter().map(|l| {
            object(&[
                ("segment", num(l.segment as f64)),
                ("polygon", indices(&l.polygon)),
                ("edge", indices(&l.edge)),
            ])
        });
        let joints = b.joint_quantities(&joints, n).into_iter().map(|q| {
            object(&[
                ("joint", num(q.joint as f64)),
                ("thesisIndex", num(q.thesis_index as f64)),
                ("incoming", num(q.incoming as f64)),
                ("outgoing", num(q.outgoing as f64)),
                ("vertex", num(q.vertex as f64)),
                ("beta1", num(q.beta.beta1)),
                ("beta2", num(q.beta.beta2)),
                ("muIn", num(q.mu_in)),
                ("lambdaOut", num(q.lambda_out)),
                ("gammaTilde", num(q.gamma_tilde)),
                ("k", num(q.k)),
                ("point", xyz(&[q.point])),
                ("e", xyz(&[q.e])),
                (
                    "constraints",
                    object(&[
                        ("position", abs_residual(q.constraints[0])),
                        ("first", abs_residual(q.constraints[1])),
                        ("second", abs_residual(q.constraints[2])),
                    ]),
                ),
            ])
        });
        Ok(object(&[
            ("segments", list(segments)),
            ("joints", list(joints)),
        ]))
    }

    /// The continuity of every joint, in the order of the joints (closed: last → first too),
    /// absolute and relative (`wasm/src/analysis/continuity.rs`): `{ incoming, outgoing,
    /// point, scale, position, tangentAngle, d1, d2, curvatureVector, cLevel, gLevel,
    /// cUndefined, gUndefined }` — `position`, `d1`, `d2`, `curvatureVector` are `{ value,
    /// relative }` (null where undefined), the angle in radians (NaN where undefined), the
    /// levels 0..2 (null: not even C0/G0), the reasons null or a sentence.
    pub fn continuity(&self) -> JsValue {
        let level = |l: Option<u8>| l.map_or(JsValue::NULL, |l| num(f64::from(l)));
        let reason = |d: Option<crate::analysis::Degeneracy>| {
            d.map_or(JsValue::NULL, |d| JsValue::from_str(d.reason()))
        };
        list(self.0.continuity().into_iter().map(|j| {
            object(&[
                ("incoming", num(j.incoming as f64)),
                ("outgoing", num(j.outgoing as f64)),
                (
                    "point",
                    xyz(&[self.0.curve.segments[j.outgoing].point(0.0)]),
                ),
                ("scale", num(j.scale)),
                ("position", residual(j.position.value, j.position.relative)),
                ("tangentAngle", opt(j.tangent_angle)),
                ("d1", opt_residual(j.d1)),
                ("d2", opt_residual(j.d2)),
                ("curvatureVector", opt_residual(j.curvature_vector)),
                ("cLevel", level(j.c_level)),
                ("gLevel", level(j.g_level)),
                ("cUndefined", reason(j.c_undefined)),
                ("gUndefined", reason(j.g_undefined)),
            ])
        }))
    }
}

/// Values (order 0) or derivatives (1, 2) of one segment's basis functions at each t, for any
/// family (a spline family's segment basis from that segment's parameters — the Liu–Tan and
/// Xu–Wang bases of 1.2.3, 1.2.4, the λμ-B basis of a Gamma-/Beta-spline segment; a single
/// curve's from its global parameters): one row of values per t.
#[wasm_bindgen(js_name = segmentBasisValues)]
pub fn segment_basis_values(
    family: &str,
    degree: i32,
    params: &[f64],
    ts: &[f64],
    order: u32,
) -> Result<Vec<f64>, JsValue> {
    flat::segment_basis_values(family, degree, params, ts, order).map_err(to_js)
}

/// One G² joint by the Beta-constraints (2.2.1, eqs. 2-7, 2-8 with β1²): from `p` = P1, P2, P3
/// (xyz), μ1 of the incoming segment, λ2 of the outgoing one and β1 > 0, β2: `{ p4, p5, e,
/// gammaTilde, k }` (E where the lines P1P2 and P5P4 meet, figure 2-12). λ, μ in [−3, 5].
#[wasm_bindgen(js_name = betaJoint)]
pub fn beta_joint(
    p: &[f64],
    mu1: f64,
    lambda2: f64,
    beta1: f64,
    beta2: f64,
) -> Result<JsValue, JsValue> {
    let run = || -> Result<JsValue, CurveError> {
        let pts = control_points(p, 3)?;
        let j = core_beta_joint::beta_joint([pts[0], pts[1], pts[2]], mu1, lambda2, beta1, beta2)?;
        Ok(object(&[
            ("p4", xyz(&[j.p4])),
            ("p5", xyz(&[j.p5])),
            ("e", xyz(&[j.e])),
            ("gammaTilde", num(j.gamma_tilde)),
            ("k", num(j.k)),
        ]))
    };
    run().map_err(to_js)
}
