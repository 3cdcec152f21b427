//! The R³ constructions of chapters 1–2 in the library module (cargo feature `api`, issue 13):
//! every quantity of a spline family in f64, as JS objects with named fields (arrays as
//! `Float64Array`, xyz per point; NaN where a quantity is undefined), validated through the
//! registry like every other function and failing with the same typed `CurveError`s.
//!
//! A spline is passed as the registry's flat inputs: `family`, `degree`, the control polygon
//! `points` (xyz), `closed`, and the `global`, `segment` (segment i at i·k..) and `joint`
//! parameters. The mathematics is in the core; each function here converts, delegates and
//! names the fields:
//! - [`spline_bezier_points`] — [`crate::curve::bezier_form`], [`crate::curve::global_parameter`]
//! - [`spline_geometry`] — [`crate::analysis::spline_geometry`]
//! - [`segment_basis_values`] — [`crate::registry::FamilySpec::segment_basis`]
//! - [`lambda_mu_end_curvatures`] — [`crate::curve::end_curvature`]
//! - [`gamma_spline_quantities`] — [`crate::curve::gamma_quantities`]
//! - [`beta_spline_quantities`] — [`crate::curve::beta_quantities`]
//! - [`beta_joint`] — [`crate::curve::beta_joint`]
//! - [`joint_continuity`] — [`crate::analysis::continuity`]

use glam::DVec3;
use js_sys::{Array, Float64Array, Object, Reflect};
use wasm_bindgen::prelude::*;

use super::api::{check_order, check_ts};
use super::error::to_js;
use crate::analysis::continuity::{piecewise_continuity, Residual, Tolerances};
use crate::analysis::spline_geometry::{geometry_at, segment_bezier_forms};
use crate::analysis::ParamCurve3;
use crate::curve::beta_quantities::AbsoluteResidual;
use crate::curve::end_curvature::end_curvatures;
use crate::curve::{beta_joint as core_beta_joint, Piecewise};
use crate::error::CurveError;
use crate::registry::{self, build, control_points, FamilySpec, Inputs};

/// A spline of the registry, validated and built.
struct Spline {
    spec: &'static FamilySpec,
    degree: usize,
    points: Vec<DVec3>,
    curve: Piecewise,
}

fn spline(
    family: &str,
    degree: i32,
    points: &[f64],
    closed: bool,
    global: &[f64],
    segment: &[f64],
    joint: &[f64],
) -> Result<Spline, CurveError> {
    let spec = registry::family(family)?;
    let degree = spec.check_degree(degree as i64)?;
    let pts = control_points(points, points.len() / 3)?;
    let inputs = Inputs {
        degree,
        points: &pts,
        closed,
        global,
        segment,
        joint,
    };
    let mut curve = Piecewise::uniform(Vec::new(), false);
    spec.build(&inputs, &mut curve)?;
    Ok(Spline {
        spec,
        degree,
        points: pts,
        curve,
    })
}

fn with_inputs<T>(
    s: &Spline,
    closed: bool,
    global: &[f64],
    segment: &[f64],
    joint: &[f64],
    f: impl FnOnce(&Inputs) -> Result<T, CurveError>,
) -> Result<T, CurveError> {
    f(&Inputs {
        degree: s.degree,
        points: &s.points,
        closed,
        global,
        segment,
        joint,
    })
}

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
// The functions.

/// Per segment of any family: `{ segment, knot, span, controlPoints, bezierDegree,
/// bezierPoints }` — the points the segment's basis weights (λμ-B Bézier points P_{3j}..P_{3j+3}
/// for the λμ-B splines of 2.1, 2.2; the de Boor window for Liu–Tan, Xu–Wang), its ordinary
/// Bézier points Q_0..Q_D (P(t) = Σ Q_j B_{j,D}(t), D = 4 for λμ-B segments, the family degree
/// for the B-spline-like ones), and its knot u_i and span Δ_i of the global parameter.
#[wasm_bindgen(js_name = splineBezierPoints)]
pub fn spline_bezier_points(
    family: &str,
    degree: i32,
    points: &[f64],
    closed: bool,
    global: &[f64],
    segment: &[f64],
    joint: &[f64],
) -> Result<JsValue, JsValue> {
    let run = || -> Result<JsValue, CurveError> {
        let s = spline(family, degree, points, closed, global, segment, joint)?;
        let d = s.spec.segment_bezier_degree(s.degree);
        let forms = segment_bezier_forms(&s.curve, d)?;
        let knots = s.curve.knots();
        Ok(list(s.curve.segments.iter().zip(&forms).enumerate().map(
            |(i, (seg, q))| {
                object(&[
                    ("segment", num(i as f64)),
                    ("knot", num(knots[i])),
                    ("span", num(s.curve.spans[i])),
                    ("controlPoints", xyz(seg.points())),
                    ("bezierDegree", num(d as f64)),
                    ("bezierPoints", xyz(q)),
                ])
            },
        )))
    };
    run().map_err(to_js)
}

/// The local geometry at each global parameter u ∈ [0, Σ Δ_i] (segment i on [u_i, u_i + Δ_i];
/// a joint's u belongs to the outgoing segment): `{ segment, t, point, d1, d2, d3, curvature,
/// curvatureVector, torsion }`, each a `Float64Array` (xyz per u for the vectors). r⁽ᵏ⁾(u) =
/// S_i⁽ᵏ⁾(t)/Δ_iᵏ, r‴ exact from the segment's Bézier form; κ, the curvature vector and τ (NaN
/// where undefined) as in [`crate::analysis::spline_geometry`].
#[wasm_bindgen(js_name = splineGeometry)]
#[allow(clippy::too_many_arguments)]
pub fn spline_geometry(
    family: &str,
    degree: i32,
    points: &[f64],
    closed: bool,
    global: &[f64],
    segment: &[f64],
    joint: &[f64],
    us: &[f64],
) -> Result<JsValue, JsValue> {
    let run = || -> Result<JsValue, CurveError> {
        let s = spline(family, degree, points, closed, global, segment, joint)?;
        let forms = segment_bezier_forms(&s.curve, s.spec.segment_bezier_degree(s.degree))?;
        let g = geometry_at(&s.curve, &forms, us)?;
        let col = |f: &dyn Fn(&crate::analysis::spline_geometry::GlobalGeometry) -> f64| {
            f64s(&g.iter().map(f).collect::<Vec<f64>>())
        };
        let vec = |f: &dyn Fn(&crate::analysis::spline_geometry::GlobalGeometry) -> DVec3| {
            xyz(&g.iter().map(f).collect::<Vec<DVec3>>())
        };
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
    };
    run().map_err(to_js)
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
    let run = || -> Result<Vec<f64>, CurveError> {
        let basis = registry::family(family)?.segment_basis(degree as i64, params)?;
        let order = check_order(order)?;
        check_ts(ts)?;
        let k = basis.count();
        Ok(ts
            .iter()
            .flat_map(|&t| basis.eval_array(t, order)[..k].to_vec())
            .collect())
    };
    run().map_err(to_js)
}

/// Per λμ-B segment (the λμ-B curve, the joined λμ-B segments, Gamma- and Beta-splines):
/// `{ segment, formula: [κ(0), κ(1)], measured: [κ(0), κ(1)] }` — κ(0) = 6/(3+λ)² ·
/// |ΔP0×ΔP1|/|ΔP0|³, κ(1) = 6/(3+μ)² · |ΔP1×ΔP2|/|ΔP2|³ (2.1.2, from eq. 2-6) beside
/// |r′×r″|/|r′|³ of the segment's derivatives (NaN where undefined). A family without λμ-B
/// segments is an `unknown-family` error.
#[wasm_bindgen(js_name = lambdaMuEndCurvatures)]
pub fn lambda_mu_end_curvatures(
    family: &str,
    degree: i32,
    points: &[f64],
    closed: bool,
    global: &[f64],
    segment: &[f64],
    joint: &[f64],
) -> Result<JsValue, JsValue> {
    let run = || -> Result<JsValue, CurveError> {
        let s = spline(family, degree, points, closed, global, segment, joint)?;
        if !s.spec.lambda_mu_segments(s.degree) {
            return Err(CurveError::UnknownFamily {
                id: format!("{family} (no λμ-B segments)"),
            });
        }
        let single = segment.is_empty();
        let k = if single {
            2
        } else {
            segment.len() / s.curve.len()
        };
        Ok(list(s.curve.segments.iter().enumerate().map(|(i, seg)| {
            let (l, m) = if single {
                (global[0], global[1])
            } else {
                (segment[i * k], segment[i * k + 1])
            };
            let p: [DVec3; 4] = [0, 1, 2, 3].map(|j| seg.points()[j]);
            let e = end_curvatures(&p, crate::basis::LambdaMu::new(l, m));
            object(&[
                ("segment", num(i as f64)),
                ("formula", f64s(&e.formula.map(|v| v.unwrap_or(f64::NAN)))),
                ("measured", f64s(&e.measured.map(|v| v.unwrap_or(f64::NAN)))),
            ])
        })))
    };
    run().map_err(to_js)
}

/// The Gamma-spline's own quantities (2.1.2), for the inputs of family `gamma`: `{ knots,
/// joints: [{ joint, vertex, r, rIncomingEdge, rOutgoingEdge, c1Ratio, c1RatioMeasured }] }` —
/// r given and read back from the Bézier points on both edges at the joint's vertex d_{i+2},
/// and the C¹ ratio a1/a2 of eq. 2-1 by its formula and measured.
#[wasm_bindgen(js_name = gammaSplineQuantities)]
pub fn gamma_spline_quantities(
    points: &[f64],
    closed: bool,
    segment: &[f64],
    joint: &[f64],
) -> Result<JsValue, JsValue> {
    let run = || -> Result<JsValue, CurveError> {
        let s = spline("gamma", 3, points, closed, &[], segment, joint)?;
        let g = with_inputs(&s, closed, &[], segment, joint, |i| {
            build::gamma_construction(s.spec, i)
        })?;
        let joints = g.joint_quantities(&s.points, joint);
        Ok(object(&[
            ("knots", f64s(&s.curve.knots())),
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
    };
    run().map_err(to_js)
}

/// The Beta-spline's own quantities and labelling (2.2.2), for the inputs of family `beta`:
/// `{ segments: [{ segment, polygon: [j..j+3], edge: [j+1, j+2] }], joints: [{ joint,
/// thesisIndex, incoming, outgoing, vertex, beta1, beta2, muIn, lambdaOut, gammaTilde, k,
/// point, e, constraints: { position, first, second } }] }` (indices mod N when closed; our
/// joint i is the thesis's joint i + 1; each constraint residual `{ value, relative }`).
#[wasm_bindgen(js_name = betaSplineQuantities)]
pub fn beta_spline_quantities(
    points: &[f64],
    closed: bool,
    segment: &[f64],
    joint: &[f64],
) -> Result<JsValue, JsValue> {
    let run = || -> Result<JsValue, CurveError> {
        let s = spline("beta", 3, points, closed, &[], segment, joint)?;
        let (b, joints) = with_inputs(&s, closed, &[], segment, joint, |i| {
            build::beta_construction(s.spec, i)
        })?;
        let segments = b.segment_labels(s.points.len()).into_iter().map(|l| {
            object(&[
                ("segment", num(l.segment as f64)),
                ("polygon", indices(&l.polygon)),
                ("edge", indices(&l.edge)),
            ])
        });
        let joints = b
            .joint_quantities(&joints, s.points.len())
            .into_iter()
            .map(|q| {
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
    };
    run().map_err(to_js)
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

/// The continuity of every joint of any family, in the order of the joints (closed: last →
/// first too), absolute and relative (`wasm/src/analysis/continuity.rs`): `{ incoming,
/// outgoing, point, scale, position, tangentAngle, d1, d2, curvatureVector, cLevel, gLevel,
/// cUndefined, gUndefined }` — `position`, `d1`, `d2`, `curvatureVector` are `{ value,
/// relative }` (null where undefined), the angle in radians (NaN where undefined), the levels
/// 0..2 (null: not even C0/G0), the reasons null or a sentence.
#[wasm_bindgen(js_name = jointContinuity)]
pub fn joint_continuity(
    family: &str,
    degree: i32,
    points: &[f64],
    closed: bool,
    global: &[f64],
    segment: &[f64],
    joint: &[f64],
) -> Result<JsValue, JsValue> {
    let run = || -> Result<JsValue, CurveError> {
        let s = spline(family, degree, points, closed, global, segment, joint)?;
        let level = |l: Option<u8>| l.map_or(JsValue::NULL, |l| num(f64::from(l)));
        let reason = |d: Option<crate::analysis::Degeneracy>| {
            d.map_or(JsValue::NULL, |d| JsValue::from_str(d.reason()))
        };
        Ok(list(
            piecewise_continuity(&s.curve, &Tolerances::default())
                .into_iter()
                .map(|j| {
                    object(&[
                        ("incoming", num(j.incoming as f64)),
                        ("outgoing", num(j.outgoing as f64)),
                        ("point", xyz(&[s.curve.segments[j.outgoing].point(0.0)])),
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
                }),
        ))
    };
    run().map_err(to_js)
}
