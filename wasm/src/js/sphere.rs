//! The S³ half of the wasm facade: curves of unit quaternions (thesis chapter 3) for JS. It
//! converts (flat scalar-first arrays ↔ [`glam::DQuat`]), validates at the boundary and hands out
//! views; every algorithm is in [`crate::sphere`]: the kinds and their parameter ranges in
//! [`crate::sphere::kinds`] (published by `s3KindNumbers` / `s3KindText`), the curves in
//! [`crate::sphere::curve`], the viewer's sampler in [`crate::sphere::viewer`].
//!
//! Conventions at this boundary (MATH.md): quaternions are flat scalar-first arrays
//! `[w0, x0, y0, z0, w1, …]` (f64), normalised on entry; points of S³ are not orientations
//! (no hemisphere flip; antipodal neighbours are a typed error). Curve kinds (`kind`):
//! `bezier` (Algorithm 1, 3.1.2, degree n = points − 1, λ1..λn), `spline` (the G¹ spline of
//! 3.2, λ1, λ2, λ3 per segment, flat, and a tangent scale s ∈ [0, 4]; its parameter is the
//! global chord-length u ∈ [0, t_m]), `cumulative` (3.4, four points, λ, μ). Parameters
//! beyond their hard range ([`crate::sphere::kinds::hard_range`]), NaN or ±∞ are refused
//! with a `param-out-of-range` error naming the parameter and the range.
//!
//! *Projections* are named by [`crate::sphere::projection::Projection::id`]: `stereo-neg` (default, from −1), `stereo-pos`
//! (from +1), `w0` (drop the fourth component: the thesis's figures). A 4D rotation p ↦ l p r
//! (two unit quaternions, 8 f64: l then r, each wxyz) is applied before projecting; the
//! projection from any unit pole P is `stereo-neg` after [`Rotation4::with_pole`]
//! ([`s3_pole_rotation`]).

use glam::DVec3;
use wasm_bindgen::prelude::*;

use super::error::{coded_error, set_field, to_js};
#[cfg(all(doc, feature = "api"))]
use crate::sphere::bezier::SphereBezier;
use crate::sphere::examples;
/// Re-exported from their old place: the argument parsers are in the core now.
pub use crate::sphere::flat::{self, projection_arg, rotation_arg};
/// Re-exported for the uniform sampler ([`super::uniform`]).
pub use crate::sphere::kinds::{check_params, Kind};
use crate::sphere::projection::{rotation_from_angles, Rotation4};
use crate::sphere::viewer::{ViewSampler, MAX_S3_PARAMS, MAX_S3_POINTS};
use crate::sphere::warnings::warnings;

/// The viewer's sampler of one S³ curve ([`ViewSampler`]): inputs and outputs in wasm memory,
/// read and written by JS through typed-array views.
#[wasm_bindgen]
pub struct S3Sampler(ViewSampler);

wrapper!(S3Sampler(ViewSampler));

#[wasm_bindgen]
impl S3Sampler {
    /// A sampler for a cubic Algorithm 1 curve on four identity quaternions, λ = 0, the default
    /// projection (stereographic from −1), no rotation, clip radius 12 and chord 0.03.
    #[wasm_bindgen(constructor)]
    pub fn new() -> S3Sampler {
        S3Sampler(ViewSampler::new())
    }

    /// Chooses the kind (`bezier`, `spline`, `cumulative`) and the number of points; returns
    /// the number of shape parameters to write at `paramsPtr`. The inputs keep their values.
    pub fn configure(&mut self, kind: &str, points: u32) -> Result<usize, JsValue> {
        let kind = Kind::from_id(kind).map_err(to_js)?;
        self.0.configure(kind, points as usize).map_err(to_js)
    }

    /// Sets the spline's tangent scale s ∈ [0, 4] (1: the thesis; 1/3: Catmull-Rom).
    #[wasm_bindgen(js_name = setTangentScale)]
    pub fn set_tangent_scale(&mut self, s: f64) -> Result<(), JsValue> {
        self.0.set_tangent_scale(s).map_err(to_js)
    }

    /// Chooses the projection by id (`stereo-neg`, `stereo-pos`, `w0`).
    #[wasm_bindgen(js_name = setProjection)]
    pub fn set_projection(&mut self, id: &str) -> Result<(), JsValue> {
        self.0.set_projection(projection_arg(id).map_err(to_js)?);
        Ok(())
    }

    /// The 4D rotation p ↦ l p r applied before projecting (l, r normalised).
    #[wasm_bindgen(js_name = setRotation)]
    #[allow(clippy::too_many_arguments)]
    pub fn set_rotation(
        &mut self,
        lw: f64,
        lx: f64,
        ly: f64,
        lz: f64,
        rw: f64,
        rx: f64,
        ry: f64,
        rz: f64,
    ) -> Result<(), JsValue> {
        let r = Rotation4::from_wxyz([lw, lx, ly, lz], [rw, rx, ry, rz]).map_err(to_js)?;
        self.0.set_rotation(r);
        Ok(())
    }

    /// The 4D rotation by angles (radians) in the planes wx, wy, wz, xy, xz, yz, in that order.
    #[wasm_bindgen(js_name = setRotationAngles)]
    pub fn set_rotation_angles(
        &mut self,
        wx: f64,
        wy: f64,
        wz: f64,
        xy: f64,
        xz: f64,
        yz: f64,
    ) -> Result<(), JsValue> {
        let r = rotation_from_angles(&[wx, wy, wz, xy, xz, yz]).map_err(to_js)?;
        self.0.set_rotation(r);
        Ok(())
    }

    /// Clip radius (points farther from the origin are not drawn) and the longest drawn
    /// segment, both > 0.
    #[wasm_bindgen(js_name = setClip)]
    pub fn set_clip(&mut self, clip_radius: f64, max_chord: f64) -> Result<(), JsValue> {
        self.0.set_clip(clip_radius, max_chord).map_err(to_js)
    }

    /// Validates the inputs, builds the curve and samples it (`samples` uniform parameter
    /// values, 2..8192). On invalid input it throws a CurveError and keeps the previous curve
    /// and outputs; if sampling itself fails (extreme parameters), the outputs are emptied.
    pub fn update(&mut self, samples: u32) -> Result<(), JsValue> {
        self.0.rebuild().map_err(to_js)?;
        self.0.sample(samples as usize).map_err(to_js)
    }

    /// Evaluates the curve at a fraction f ∈ [0, 1] of its domain (clamped) into the probe;
    /// false (probe unchanged) before the first successful update or for a non-finite f.
    /// Returns a plain bool, not a Result, so that the player's per-frame call allocates
    /// nothing on the JS side.
    #[wasm_bindgen(js_name = evaluateAt)]
    pub fn evaluate_at(&mut self, fraction: f64) -> bool {
        self.0.evaluate_at(fraction).is_ok()
    }

    /// Moves point `index` to the point of S³ shown at (x, y, z) in the current view
    /// ([`crate::sphere::drag::unproject_drag`]: stereographic inverse, or for `w0` within
    /// the point's slice), writing its quaternion into the point input. False if (x, y, z) is
    /// not finite.
    #[wasm_bindgen(js_name = movePoint)]
    pub fn move_point(&mut self, index: usize, x: f64, y: f64, z: f64) -> bool {
        self.0.move_point(index, DVec3::new(x, y, z))
    }

    /// For `w0`: the radius √(1 − h²) of the sphere in R³ on which point `index` can be
    /// dragged (h its hidden component after rotation); −1 for the stereographic projections.
    #[wasm_bindgen(js_name = hiddenRadius)]
    pub fn hidden_radius(&self, index: usize) -> f64 {
        self.0.hidden_radius(index)
    }

    /// The messages for those parameters (allocates: call when the count is > 0).
    pub fn warnings(&self) -> Vec<String> {
        let s = &self.0;
        warnings(s.kind(), s.point_count(), s.params(), super::num)
    }

    /// The labels of the parameters [`S3Sampler::warnings`] speaks of, in the same order
    /// (allocates: call when the count is > 0), for messages composed in another language.
    #[wasm_bindgen(js_name = warningLabels)]
    pub fn warning_labels(&self) -> Vec<String> {
        self.0
            .warning_fields()
            .into_iter()
            .map(|w| w.label)
            .collect()
    }
}

getters!(S3Sampler {
    "Number of points (control or data points)."
    point_count pointCount -> usize = |s| s.0.point_count();
    "Number of shape parameters of the current kind and point count."
    param_count paramCount -> usize = |s| s.0.params().len();
    "Capacity of the point input, in quaternions (64)."
    max_points maxPoints -> usize = |_s| MAX_S3_POINTS;
    "Capacity of the parameter input (192)."
    max_params maxParams -> usize = |_s| MAX_S3_PARAMS;
    "The clip radius."
    clip_radius clipRadius -> f64 = |s| s.projector.options.clip_radius;
    "The longest segment drawn."
    max_chord maxChord -> f64 = |s| s.projector.options.max_chord;
    "The end of the parameter domain (1, or the spline's last knot t_m)."
    domain_end domainEnd -> f64 = |s| s.0.domain_end();
    "Largest |‖q‖ − 1| over the sampled quaternions."
    norm_error normError -> f64 = |s| s.0.norm_error;
    "Largest |ω| over the samples."
    max_omega maxOmega -> f64 = |s| s.0.max_omega;
    "Number of separate polylines of the projected curve (more than 1 where it was split)."
    runs runs -> usize = |s| s.stats.runs;
    "The longest segment of the projected curve."
    longest_segment longestSegment -> f64 = |s| s.stats.longest;
    "Number of parameters outside their non-negativity box (last successful update)."
    warning_count warningCount -> usize = |s| s.0.warning_count;
    "Five values per warning, in the order of [`S3Sampler::warnings`]: value, min, max of the"
    "non-negativity box, and the index i and value of the slerp weight w_i that leaves [0, 1]"
    "(NaN, NaN for the cumulative curve)."
    warning_values warningValues -> Vec<f64> = |s| s.0.warning_values();
});

buffer_views!(S3Sampler {
    "Pointer to the point input: 4·64 f64, wxyz per point (normalised when read)."
    points_in: f64 => points_ptr pointsPtr;
    "Pointer to the parameter input: 3·64 f64 (λ1..λn; per segment λ1, λ2, λ3; or λ, μ)."
    params_in: f64 => params_ptr paramsPtr;
    "Pointer to the probe, 10 f64: q(t) wxyz, its projection xyz, visible (1/0), |ω(t)|,"
    "and the parameter t itself."
    probe: f64 => probe_ptr probePtr;
    "Pointer to the projected curve in segment layout (f32, 6 per segment)."
    line: f32 => line_ptr linePtr, line_len lineLen;
    "Pointer to the control polygon (great arcs between consecutive points), segment layout."
    polygon: f32 => polygon_ptr polygonPtr, polygon_len polygonLen;
    "Pointer to the nets (segment layout): Algorithm 1's elevated points Q⁰_0..Q⁰_{n+1}, or each spline segment's [q_i, v_i, ω_{i+1}, q_{i+1}]; empty for the cumulative curve."
    net: f32 => net_ptr netPtr, net_len netLen;
    "Pointer to the reference grid (segment layout): the unit sphere S² for `w0`, six rotated projected great circles for the stereographic projections."
    grid: f32 => grid_ptr gridPtr, grid_len gridLen;
    "Pointer to the projected points: 4 f32 each, x, y, z, visible (0: at the pole or beyond the clip radius, then x = y = z = 0)."
    control: f32 => control_ptr controlPtr, control_len controlLen;
    "Pointer to the sampled quaternions q(t_k), wxyz f64, at the uniform parameters t_k = t_0 + (t_end − t_0)·k/(samples − 1) (not rotated: the curve itself)."
    quats: f64 => quats_ptr quatsPtr, quats_len quatsLen;
    "Pointer to |ω(t_k)| (f32, one per sample), ω = q⁻¹q′ (the body turns at 2|ω|)."
    omega: f32 => omega_ptr omegaPtr, omega_len omegaLen;
    "Pointer to the spline's chord-length knots t_0..t_m (f64; empty for other kinds)."
    knots: f64 => knots_ptr knotsPtr, knots_len knotsLen;
    "Pointer to the keyframe times as fractions of the domain (f64, one per point): the knots t_i/t_m for a spline; i/(count − 1) for the other kinds."
    key_times: f64 => key_times_ptr keyTimesPtr, key_times_len keyTimesLen;
    "Pointer to the G¹ residual (radians) at each interior spline joint (f64; −1 where a tangent vanishes and the angle is undefined)."
    g1: f64 => g1_ptr g1Ptr, g1_len g1Len;
});

// ---------------------------------------------------------------------------------------
// Stateless functions: delegates to [`crate::sphere::flat`]
// ---------------------------------------------------------------------------------------

/// A JS `Error` named `CurveError` with a `code` and the `index` of the offending entry, for
/// the two projection failures that are not [`crate::error::CurveError`]s of the core.
fn projection_error(code: &str, message: String, index: usize) -> JsValue {
    let err = coded_error(&message, code);
    set_field(&err, "index", JsValue::from_f64(index as f64));
    err.into()
}

/// Points (order 0), first (1) or second (2, cumulative only) derivatives of a curve on S³
/// at each t: 4 values (wxyz) per t. For a spline t is the global chord-length parameter
/// u ∈ [0, t_m] (clamped; see `s3Knots`); otherwise t ∈ [0, 1] (outside it extrapolates).
#[wasm_bindgen(js_name = s3Evaluate)]
pub fn s3_evaluate(
    kind: &str,
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
    ts: &[f64],
    order: u32,
) -> Result<Vec<f64>, JsValue> {
    flat::evaluate(kind, points, params, tangent_scale, ts, order).map_err(to_js)
}

/// The Algorithm-1 curve (kind `bezier`) at `samples` uniform t ∈ [0, 1] — the fast path
/// ([`SphereBezier::sample_uniform`]: first level hoisted, one `sin_cos` per slerp), wxyz per
/// sample. Same values as `s3Evaluate` to 1e-13. In the library module only (feature `api`):
/// the viewer does not sample this way, and its S³ module's size is capped.
#[cfg(feature = "api")]
#[wasm_bindgen(js_name = s3SampleBezier)]
pub fn s3_sample_bezier(points: &[f64], params: &[f64], samples: u32) -> Result<Vec<f64>, JsValue> {
    let mut out = Vec::new();
    crate::sphere::batch::sample_bezier(points, params, samples, &mut out).map_err(to_js)?;
    Ok(out)
}

/// The angular velocity ω(t) = q(t)⁻¹q′(t) (pure: its xyz) at each t: 3 values per t.
#[wasm_bindgen(js_name = s3AngularVelocity)]
pub fn s3_angular_velocity(
    kind: &str,
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
    ts: &[f64],
) -> Result<Vec<f64>, JsValue> {
    flat::angular_velocity(kind, points, params, tangent_scale, ts).map_err(to_js)
}

/// The end tangents q′(start), q′(end): 8 values (wxyz, wxyz). Algorithm 1: (3-8), (3-9) in
/// general degree; cumulative: (3+λ) q0 ln(q0⁻¹q1), (3+μ) q3 ln(q2⁻¹q3); spline: in u.
#[wasm_bindgen(js_name = s3EndTangents)]
pub fn s3_end_tangents(
    kind: &str,
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
) -> Result<Vec<f64>, JsValue> {
    flat::end_tangents(kind, points, params, tangent_scale).map_err(to_js)
}

/// The spline's chord-length knots t_0 = 0 < … < t_m.
#[wasm_bindgen(js_name = s3Knots)]
pub fn s3_knots(points: &[f64], params: &[f64], tangent_scale: f64) -> Result<Vec<f64>, JsValue> {
    flat::spline(points, params, tangent_scale)
        .map(|c| c.knots().to_vec())
        .map_err(to_js)
}

/// The G¹ residual (radians) at each interior joint of the spline; −1 where a tangent
/// vanishes (λ1 or λ3 = −3, or s = 0) and the angle is undefined.
#[wasm_bindgen(js_name = s3G1Residuals)]
pub fn s3_g1_residuals(
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
) -> Result<Vec<f64>, JsValue> {
    flat::g1_residuals(points, params, tangent_scale).map_err(to_js)
}

/// Slerp(a, b, t) for points of S³ at each t (no hemisphere flip; an `antipodal` error for
/// a ≈ −b): 4 values per t.
#[wasm_bindgen(js_name = s3SlerpPoints)]
pub fn s3_slerp_points(a: &[f64], b: &[f64], ts: &[f64]) -> Result<Vec<f64>, JsValue> {
    flat::slerp_points_at(a, b, ts).map_err(to_js)
}

/// The shortest-path slerp for orientations (b replaced by −b when a·b < 0).
#[wasm_bindgen(js_name = s3SlerpOrientations)]
pub fn s3_slerp_orientations(a: &[f64], b: &[f64], ts: &[f64]) -> Result<Vec<f64>, JsValue> {
    flat::slerp_orientations_at(a, b, ts).map_err(to_js)
}

/// Projects quaternions (normalised; rotated by `rotation` = l, r wxyz, or none) to R³:
/// 3 values per quaternion. A quaternion at the projection pole throws an error with code
/// `projection-pole` and its `index`.
#[wasm_bindgen(js_name = s3Project)]
pub fn s3_project(projection: &str, rotation: &[f64], quats: &[f64]) -> Result<Vec<f64>, JsValue> {
    flat::project(projection, rotation, quats).map_err(to_js)?.map_err(|i| {
        projection_error(
            "projection-pole",
            format!("quaternion {i} lies at the pole of the {projection} projection: its image is at infinity"),
            i,
        )
    })
}

/// The inverse of [`s3_project`]: the quaternion (wxyz) shown at each point (xyz). Defined
/// on all of R³ for the stereographic projections; for `w0` on the unit ball (lifted to the
/// hemisphere z ≥ 0 before un-rotating), else a `projection-domain` error with its `index`.
#[wasm_bindgen(js_name = s3Unproject)]
pub fn s3_unproject(
    projection: &str,
    rotation: &[f64],
    points: &[f64],
) -> Result<Vec<f64>, JsValue> {
    flat::unproject(projection, rotation, points).map_err(to_js)?.map_err(|i| {
        projection_error(
            "projection-domain",
            format!("point {i} is not the image of any point of S³ under the {projection} projection"),
            i,
        )
    })
}

/// The rotation by angles (radians) in the planes wx, wy, wz, xy, xz, yz (in that order) as
/// p ↦ l p r: 8 values, l then r (wxyz).
#[wasm_bindgen(js_name = s3Rotation)]
pub fn s3_rotation(angles: &[f64]) -> Result<Vec<f64>, JsValue> {
    flat::rotation(angles).map_err(to_js)
}

/// Warnings for valid parameters outside their non-negativity box (empty when none).
#[wasm_bindgen(js_name = s3ParamWarnings)]
pub fn s3_param_warnings(kind: &str, points: u32, params: &[f64]) -> Result<Vec<String>, JsValue> {
    flat::param_warnings(kind, points, params, super::num).map_err(to_js)
}

/// `rotation` (l then r, 8 values; none: the identity) followed by the rotation sending the
/// image of the unit `pole` (wxyz) to −1 ([`Rotation4::with_pole`]: p ↦ (−q̄ l) p r with
/// q = l P̂ r): the 4D rotation after which `stereo-neg` is the stereographic projection from
/// `pole`, P at infinity, −P at the origin. 8 values, l then r.
#[wasm_bindgen(js_name = s3PoleRotation)]
pub fn s3_pole_rotation(rotation: &[f64], pole: &[f64]) -> Result<Vec<f64>, JsValue> {
    flat::pole_rotation(rotation, pole).map_err(to_js)
}

/// The numbers of the table of S³ kinds ([`crate::sphere::kinds::table_numbers`]), the
/// spline's maximum being the viewer's ([`MAX_S3_POINTS`]).
#[wasm_bindgen(js_name = s3KindNumbers)]
pub fn s3_kind_numbers() -> Vec<f64> {
    crate::sphere::kinds::table_numbers(MAX_S3_POINTS)
}

/// The text of the table of S³ kinds ([`crate::sphere::kinds::TABLE_TEXT`]).
#[wasm_bindgen(js_name = s3KindText)]
pub fn s3_kind_text() -> String {
    crate::sphere::kinds::TABLE_TEXT.to_owned()
}

/// The data of the thesis's examples 1–3 (3.3) as JSON, scalar-first and *as printed*
/// ([`examples::to_json`]): both readings of 1 B and 2 B; Example 3's sets are ours.
#[wasm_bindgen(js_name = s3Examples)]
pub fn s3_examples() -> String {
    examples::to_json(super::num)
}
