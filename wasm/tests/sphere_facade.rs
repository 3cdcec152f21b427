//! The S³ facade as JS sees it (run by `wasm-pack test --node -- --test sphere_facade`):
//! flat scalar-first Float64Arrays in and out, JS `Error`s with `code` (and `param`, `value`,
//! `min`, `max` for ranges, `index` for projection failures), and the `S3Sampler` buffers.
#![cfg(target_arch = "wasm32")]

use js_sys::Reflect;
use shape_splines::js::sphere::{
    s3_angular_velocity, s3_end_tangents, s3_evaluate, s3_examples, s3_g1_residuals,
    s3_kind_numbers, s3_kind_text, s3_knots, s3_param_warnings, s3_project, s3_rotation,
    s3_slerp_orientations, s3_slerp_points, s3_unproject, S3Sampler,
};
use shape_splines::sphere::projection::Rotation4;
use shape_splines::sphere::quat::{from_wxyz, to_wxyz};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

/// Example 1 of 3.3 as printed (normalised on entry).
const EX1: [f64; 16] = [
    12.0, 3.0, 1.0, 0.0, 4.0, 2.0, 4.0, 0.0, -1.0, 1.0, 1.0, 0.0, -2.0, 5.0, 1.0, 0.0,
];
/// Example 3 of 3.3.
const EX3: [f64; 24] = [
    0.953,
    0.095,
    0.286,
    0.0,
    0.632,
    0.632,
    0.447,
    0.0,
    0.0,
    2.0,
    -1.0,
    0.0,
    -0.635,
    0.629,
    0.449,
    0.0,
    -0.880,
    0.176,
    -0.440,
    0.0,
    -1.732_050_807_568_877_2,
    1.0,
    -1.0,
    0.0,
];
const EX3_C: [f64; 15] = [
    -2.0, -1.0, 0.5, 0.5, 2.0, -1.5, 1.0, -3.0, 1.0, -1.0, 0.0, -2.5, 0.8, 1.5, 0.2,
];

fn field(e: &JsValue, k: &str) -> JsValue {
    Reflect::get(e, &JsValue::from_str(k)).unwrap()
}

fn norm(q: &[f64]) -> f64 {
    q.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn unit(q: &[f64]) -> Vec<f64> {
    let n = norm(q);
    q.iter().map(|x| x / n).collect()
}

#[wasm_bindgen_test]
fn bezier_points_are_unit_interpolate_and_keep_z_zero() {
    let ts: Vec<f64> = (0..=20).map(|k| k as f64 / 20.0).collect();
    let q = s3_evaluate("bezier", &EX1, &[-2.8, -2.6, -2.6], 1.0, &ts, 0).unwrap();
    assert_eq!(q.len(), 4 * 21);
    for c in q.chunks_exact(4) {
        assert!((norm(c) - 1.0).abs() < 1e-14);
        assert_eq!(c[3], 0.0);
    }
    let p0 = unit(&EX1[0..4]);
    let p3 = unit(&EX1[12..16]);
    for k in 0..4 {
        assert!((q[k] - p0[k]).abs() < 1e-15 && (q[80 + k] - p3[k]).abs() < 1e-15);
    }
    // End tangents against central differences.
    let t = s3_end_tangents("bezier", &EX1, &[-2.8, -2.6, -2.6], 1.0).unwrap();
    let h = 1e-6;
    let a = s3_evaluate("bezier", &EX1, &[-2.8, -2.6, -2.6], 1.0, &[-h, h], 0).unwrap();
    for k in 0..4 {
        assert!(((a[4 + k] - a[k]) / (2.0 * h) - t[k]).abs() < 1e-6);
    }
    let d = s3_evaluate("bezier", &EX1, &[-2.8, -2.6, -2.6], 1.0, &[0.0, 1.0], 1).unwrap();
    for k in 0..8 {
        assert!((d[k] - t[k]).abs() < 1e-12);
    }
    // ω = q⁻¹q′ is pure, with |ω| = |q′| on S³.
    let w = s3_angular_velocity("bezier", &EX1, &[0.0; 3], 1.0, &[0.4]).unwrap();
    let d = s3_evaluate("bezier", &EX1, &[0.0; 3], 1.0, &[0.4], 1).unwrap();
    assert!((norm(&w) - norm(&d)).abs() < 1e-12);
}

#[wasm_bindgen_test]
fn spline_knots_and_g1() {
    let k = s3_knots(&EX3, &EX3_C, 1.0).unwrap();
    assert_eq!(k.len(), 6);
    let q = s3_evaluate("spline", &EX3, &EX3_C, 1.0, &k, 0).unwrap();
    for i in 0..6 {
        let d = unit(&EX3[4 * i..4 * i + 4]);
        for c in 0..4 {
            assert!((q[4 * i + c] - d[c]).abs() < 1e-12);
        }
    }
    let g = s3_g1_residuals(&EX3, &EX3_C, 1.0).unwrap();
    assert_eq!(g.len(), 4);
    assert!(g.iter().all(|r| (0.0..=1e-9).contains(r)));
    let z = s3_g1_residuals(&EX3, &EX3_C, 0.0).unwrap();
    assert!(z.iter().all(|r| *r == -1.0), "{z:?}");
}

#[wasm_bindgen_test]
fn cumulative_second_derivative_only_there() {
    let p = [0.5, -1.0];
    assert_eq!(
        s3_evaluate("cumulative", &EX1, &p, 1.0, &[0.3], 2)
            .unwrap()
            .len(),
        4
    );
    let e = s3_evaluate("bezier", &EX1, &[0.0; 3], 1.0, &[0.3], 2).unwrap_err();
    assert_eq!(field(&e, "code"), JsValue::from_str("count-out-of-range"));
    let e = s3_evaluate("cumulative", &EX1[..12], &p, 1.0, &[0.3], 0).unwrap_err();
    assert_eq!(field(&e, "code"), JsValue::from_str("point-count"));
}

#[wasm_bindgen_test]
fn errors_are_typed() {
    // Beyond the hard range (the box widened by twice its width).
    let e = s3_evaluate("bezier", &EX1, &[0.0, 0.0, 9.5], 1.0, &[0.5], 0).unwrap_err();
    assert_eq!(field(&e, "code"), JsValue::from_str("param-out-of-range"));
    assert_eq!(field(&e, "param"), JsValue::from_str("λ3"));
    assert_eq!(field(&e, "min"), JsValue::from_f64(-11.0));
    assert_eq!(field(&e, "max"), JsValue::from_f64(9.0));
    // Antipodal end points of the point slerp; the orientation slerp is fine.
    let a = [0.5, 0.5, -0.5, 0.5];
    let b = [-0.5, -0.5, 0.5, -0.5];
    let e = s3_slerp_points(&a, &b, &[0.5]).unwrap_err();
    assert_eq!(field(&e, "code"), JsValue::from_str("antipodal"));
    let o = s3_slerp_orientations(&a, &b, &[0.5]).unwrap();
    assert!((norm(&o) - 1.0).abs() < 1e-15);
    assert!(s3_evaluate("nope", &EX1, &[], 1.0, &[0.5], 0).is_err());
    assert!(s3_evaluate("bezier", &EX1, &[0.0; 3], 1.0, &[f64::NAN], 0).is_err());
    // The pole of the stereographic projection: a typed error with the index.
    let e = s3_project(
        "stereo-neg",
        &[],
        &[1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0],
    )
    .unwrap_err();
    assert_eq!(field(&e, "code"), JsValue::from_str("projection-pole"));
    assert_eq!(field(&e, "index"), JsValue::from_f64(1.0));
    let e = s3_unproject("w0", &[], &[2.0, 0.0, 0.0]).unwrap_err();
    assert_eq!(field(&e, "code"), JsValue::from_str("projection-domain"));
    assert!(s3_project("mercator", &[], &[1.0, 0.0, 0.0, 0.0]).is_err());
}

#[wasm_bindgen_test]
fn projections_rotations_and_ranges() {
    let q = unit(&[0.3, -0.4, 0.5, 0.2]);
    for pr in ["stereo-neg", "stereo-pos"] {
        let p = s3_project(pr, &[], &q).unwrap();
        let back = s3_unproject(pr, &[], &p).unwrap();
        for k in 0..4 {
            assert!((back[k] - q[k]).abs() < 1e-14);
        }
    }
    let p = s3_project("w0", &[], &q).unwrap();
    for k in 0..3 {
        assert!((p[k] - q[k]).abs() < 1e-15);
    }
    // A rotation of π/2 in the wz plane moves the identity to k, which stereo-neg shows at z = 1.
    let r = s3_rotation(&[0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0]).unwrap();
    let p = s3_project("stereo-neg", &r, &[1.0, 0.0, 0.0, 0.0]).unwrap();
    assert!((p[2] - 1.0).abs() < 1e-15 && p[0].abs() < 1e-15);
    // The kind table: Algorithm 1 of degree 3 has the boxes [−3, 1], [−3, 3], [−3, 1],
    // widened by twice their widths; the viewer's spline takes up to 64 points.
    let n = s3_kind_numbers();
    let at = 3 + (1 + 4) + (1 + 8);
    assert_eq!(n[at], 3.0);
    assert_eq!(
        n[at + 1..at + 13],
        [-3.0, 1.0, -11.0, 9.0, -3.0, 3.0, -15.0, 15.0, -3.0, 1.0, -11.0, 9.0]
    );
    assert!(s3_kind_text().contains("\nspline\tG¹ spherical spline\t3.2\tlambda,\tλ,\n"));
    let w = s3_param_warnings("bezier", 4, &[0.96, 0.0, 1.2]).unwrap();
    assert_eq!(w.len(), 1);
    assert!(s3_examples().contains("\"example3\""));
}

/// The projection from a chosen pole through the facade: `stereo-neg` after the rotation of
/// [`Rotation4::with_pole`] (what web/src/core/s3pole.ts composes) round-trips, puts −P at
/// the origin and refuses P itself (`projection-pole`: rounding leaves P a vector part of
/// ~1e-17, an image beyond 1e15); the sampler given that rotation draws a point dragged to the
/// origin at −P.
#[wasm_bindgen_test]
fn projection_from_a_chosen_pole() {
    let pole = unit(&[0.3, 0.5, -0.2, 0.8]);
    let p4 = from_wxyz([pole[0], pole[1], pole[2], pole[3]]);
    let r = s3_rotation(&[0.2, -0.4, 0.1, 0.3, 0.0, 0.5]).unwrap();
    let q = unit(&[0.9, -0.1, 0.35, 0.2]);
    let user = Rotation4::from_wxyz([r[0], r[1], r[2], r[3]], [r[4], r[5], r[6], r[7]]).unwrap();
    let mut last = Vec::new();
    for user in [Rotation4::IDENTITY, user] {
        let w = user.with_pole(p4).unwrap();
        let rot: Vec<f64> = [to_wxyz(w.left()), to_wxyz(w.right())].concat();
        let p = s3_project("stereo-neg", &rot, &q).unwrap();
        let back = s3_unproject("stereo-neg", &rot, &p).unwrap();
        for k in 0..4 {
            assert!((back[k] - q[k]).abs() < 1e-14, "{back:?}");
        }
        let minus: Vec<f64> = pole.iter().map(|c| -c).collect();
        let o = s3_project("stereo-neg", &rot, &minus).unwrap();
        assert!(o.iter().all(|c| c.abs() < 1e-14), "{o:?}");
        let e = s3_project("stereo-neg", &rot, &pole).unwrap_err();
        assert_eq!(field(&e, "code").as_string().unwrap(), "projection-pole");
        let origin = s3_unproject("stereo-neg", &rot, &[0.0; 3]).unwrap();
        for k in 0..4 {
            assert!((origin[k] + pole[k]).abs() < 1e-14);
        }
        last = rot;
    }
    let c = &last;
    let mut s = S3Sampler::new();
    s.set_rotation(c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7])
        .unwrap();
    s.configure("bezier", 4).unwrap();
    assert!(s.move_point(2, 0.0, 0.0, 0.0));
    s.update(64).unwrap();
    // Control point 2 is drawn at the origin (x, y, z, visible).
    let c = unsafe { std::slice::from_raw_parts(s.control_ptr(), s.control_len()) };
    assert_eq!(c[4 * 2 + 3], 1.0);
    assert!(
        c[8].abs() < 1e-6 && c[9].abs() < 1e-6 && c[10].abs() < 1e-6,
        "{c:?}"
    );
}

#[wasm_bindgen_test]
fn sampler_outputs() {
    let mut s = S3Sampler::new();
    assert_eq!(s.configure("spline", 6).unwrap(), 15);
    assert!(s.configure("cumulative", 5).is_err());
    assert!(s.set_projection("stereo-zero").is_err());
    s.set_projection("stereo-neg").unwrap();
    // Inputs are written by JS through views; here through raw pointers' owners is not
    // possible, so write the curve by moving points from their projected positions.
    s.configure("bezier", 4).unwrap();
    s.update(64).unwrap();
    assert_eq!(s.quats_len(), 4 * 64);
    assert_eq!(s.omega_len(), 64);
    assert_eq!(s.control_len(), 16);
    // Identity points: a constant curve at the origin, |ω| = 0, nothing long.
    assert_eq!(s.max_omega(), 0.0);
    assert!(s.norm_error() < 1e-15);
    assert!(s.grid_len() > 0);
    assert!(s.move_point(3, 1.0, 0.0, 0.0));
    s.update(64).unwrap();
    assert!(s.max_omega() > 0.0);
    assert!(s.line_len() > 0);
    assert!(s.longest_segment() <= s.max_chord());
    assert!(s.evaluate_at(1.0));
    assert!(!s.evaluate_at(f64::NAN));
    assert!(s.update(1).is_err());
    assert!(s.set_tangent_scale(5.0).is_err());
    assert!(s.set_clip(-1.0, 0.1).is_err());
    assert!(s
        .set_rotation(0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0)
        .is_err());
    s.set_rotation_angles(0.1, 0.2, 0.3, 0.4, 0.5, 0.6).unwrap();
    assert_eq!(s.hidden_radius(0), -1.0);
    s.set_projection("w0").unwrap();
    assert!(s.hidden_radius(0) >= 0.0);
}

#[wasm_bindgen_test]
fn the_fast_bezier_sampler_matches_s3_evaluate() {
    use shape_splines::js::sphere::{s3_evaluate, s3_sample_bezier};
    let pts = [
        12.0, 3.0, 1.0, 0.0, 4.0, 2.0, 4.0, 0.0, -1.0, 1.0, 1.0, 0.0, -2.0, 5.0, 1.0, 0.0,
    ];
    let params = [-2.8, -2.6, -2.6];
    let n = 257u32;
    let ts: Vec<f64> = (0..n).map(|i| i as f64 / (n - 1) as f64).collect();
    let a = s3_sample_bezier(&pts, &params, n).unwrap();
    let b = s3_evaluate("bezier", &pts, &params, 1.0, &ts, 0).unwrap();
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() < 1e-13, "{x} vs {y}");
    }
    assert!(s3_sample_bezier(&pts, &params, 1).is_err());
    assert!(s3_sample_bezier(&pts[..4], &params, 8).is_err());
    // λ beyond its hard range is refused here as by s3Evaluate.
    let mut far = params;
    far[0] = 99.0;
    assert!(s3_sample_bezier(&pts, &far, 8).is_err());
    assert!(s3_evaluate("bezier", &pts, &far, 1.0, &[0.5], 0).is_err());
}

/// The SIMD lanes of the fast path (blocks of 32 groups of 8 parameters, then a scalar tail)
/// against the exact path, for every degree and for spread, clustered and repeated points.
#[wasm_bindgen_test]
fn the_simd_fast_path_matches_the_exact_path_for_every_degree() {
    use shape_splines::js::sphere::{s3_evaluate, s3_sample_bezier};
    let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
    let mut rnd = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for n in 1..=10usize {
        for spread in [1e-9, 1e-3, 0.4, 1.2] {
            let base = [1.0, rnd(), rnd(), rnd()];
            let mut pts: Vec<f64> = (0..=n)
                .flat_map(|_| (0..4).map(|c| base[c] + spread * rnd()).collect::<Vec<_>>())
                .collect();
            if n >= 2 {
                // A repeated control point: an arc of length zero.
                let p1: Vec<f64> = pts[4..8].to_vec();
                pts[8..12].copy_from_slice(&p1);
            }
            let params: Vec<f64> = (0..n).map(|_| 0.5 * rnd()).collect();
            let samples = 1000 + n as u32; // not a multiple of the 8 lanes
            let ts: Vec<f64> = (0..samples)
                .map(|i| i as f64 / (samples - 1) as f64)
                .collect();
            let Ok(b) = s3_evaluate("bezier", &pts, &params, 1.0, &ts, 0) else {
                continue;
            };
            let a = s3_sample_bezier(&pts, &params, samples).unwrap();
            for (i, (x, y)) in a.chunks(4).zip(b.chunks(4)).enumerate() {
                let e = x
                    .iter()
                    .zip(y)
                    .map(|(u, v)| (u - v).abs())
                    .fold(0.0, f64::max);
                assert!(e < 1e-13, "n={n} spread={spread} sample {i}: {e:e}");
                assert!(
                    (norm(x) - 1.0).abs() < 1e-14,
                    "n={n} spread={spread} sample {i}: norm error {:e}",
                    norm(x) - 1.0
                );
            }
        }
    }
}

/// A long spline's chord-length domain passes 10³: its whole domain stays evaluable.
#[wasm_bindgen_test]
fn a_long_spline_is_evaluable_over_its_whole_domain() {
    use shape_splines::js::sphere::{s3_evaluate, s3_knots};
    let k = 1200;
    let keys: Vec<f64> = (0..=k)
        .flat_map(|j| {
            let a = 0.9 * j as f64;
            [a.cos(), 0.6 * a.sin(), 0.8 * a.sin(), 0.0]
        })
        .collect();
    let params = vec![0.0; 3 * k];
    let knots = s3_knots(&keys, &params, 1.0).unwrap();
    let end = *knots.last().unwrap();
    assert!(end > 1e3, "domain end {end}");
    let q = s3_evaluate("spline", &keys, &params, 1.0, &[end], 0).unwrap();
    let last = &keys[4 * k..];
    for c in 0..4 {
        assert!((q[c] - last[c]).abs() < 1e-12);
    }
    assert!(s3_evaluate("spline", &keys, &params, 1.0, &[3.0 * end], 0).is_err());
}

#[wasm_bindgen_test]
fn the_arena_runs_example_3_and_throws_coded_errors() {
    use shape_splines::js::arena::s3_arena;
    let out = s3_arena(
        &EX3,
        "chordal",
        &[],
        "predecessor",
        "slerp,squad,kim-kim-shin",
        &[],
        20,
        0,
    )
    .unwrap();
    assert_eq!(&out[..3], &[6.0, 3.0, 20.0]);
    // the aligned keyframes are unit, the times start at 0 and increase
    let (times, keys) = (&out[3..9], &out[9..33]);
    assert_eq!(times[0], 0.0);
    assert!(times.windows(2).all(|w| w[1] > w[0]));
    assert!(keys.chunks(4).all(|q| (norm(q) - 1.0).abs() < 1e-12));
    let e = s3_arena(
        &EX3[..8],
        "given",
        &[0.0, 0.0],
        "given",
        "slerp",
        &[],
        20,
        -1,
    )
    .unwrap_err();
    assert_eq!(field(&e, "code"), JsValue::from_str("not-positive"));
    let e = s3_arena(&EX3, "uniform", &[], "given", "hermite", &[], 20, -1).unwrap_err();
    assert_eq!(field(&e, "code"), JsValue::from_str("unknown-family"));
    let e = s3_arena(
        &EX3,
        "uniform",
        &[],
        "given",
        "cumulative",
        &[0.0, 0.0],
        20,
        -1,
    )
    .unwrap_err();
    assert_eq!(field(&e, "code"), JsValue::from_str("wrong-length"));
}
