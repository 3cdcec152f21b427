//! The wasm facade as JS sees it (run by `wasm-pack test --node -- --test facade`): typed
//! arrays in and out, and JS `Error`s with `code`, `param`, `value`, `min`, `max` — no panic.
#![cfg(target_arch = "wasm32")]

use js_sys::Reflect;
use shape_splines::js::api::{basis_values, curvature_at, elevate_degree, evaluate, families};
use shape_splines::js::Sampler;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

const PTS: [f64; 12] = [0.0, 0.0, 0.0, 1.0, 2.0, 0.0, 3.0, 2.0, 0.0, 4.0, 0.0, 1.0];

fn field(e: &JsValue, k: &str) -> JsValue {
    Reflect::get(e, &JsValue::from_str(k)).unwrap()
}

#[wasm_bindgen_test]
fn evaluates_points_and_derivatives() {
    let ts = [0.0, 0.5, 1.0];
    let p = evaluate("lambda_mu", 3, &[1.0, -2.0], &PTS, &ts, 0).unwrap();
    assert_eq!(p.len(), 9);
    assert_eq!(&p[0..3], &PTS[0..3]);
    assert_eq!(&p[6..9], &PTS[9..12]);
    let d = evaluate("lambda_mu", 3, &[1.0, -2.0], &PTS, &[0.0], 1).unwrap();
    // P′(0) = (3+λ)(P1 − P0) = 4·(1, 2, 0).
    assert!((d[0] - 4.0).abs() < 1e-12 && (d[1] - 8.0).abs() < 1e-12);
    let k = curvature_at("lambda_mu", 3, &[0.0, 0.0], &PTS, &ts).unwrap();
    assert!(k.iter().all(|v| v.is_finite() && *v > 0.0));
}

#[wasm_bindgen_test]
fn basis_and_elevation() {
    let b = basis_values("gen_bernstein", 4, &[1.0, -2.0, 0.5, 0.0], &[0.3], 0).unwrap();
    assert_eq!(b.len(), 5);
    assert!((b.iter().sum::<f64>() - 1.0).abs() < 1e-14);
    let q = elevate_degree(3, &[0.0, 0.0, 0.0], &PTS).unwrap();
    assert_eq!(q.len(), 15);
    assert!(families().contains("gen_bernstein"));
}

#[wasm_bindgen_test]
fn out_of_range_parameter_is_a_typed_error() {
    let e = evaluate("lambda_mu", 3, &[0.0, 42.0], &PTS, &[0.5], 0).unwrap_err();
    assert_eq!(field(&e, "code"), JsValue::from_str("param-out-of-range"));
    assert_eq!(field(&e, "param"), JsValue::from_str("μ"));
    assert_eq!(field(&e, "value"), JsValue::from_f64(42.0));
    assert_eq!(field(&e, "min"), JsValue::from_f64(-7.0));
    assert_eq!(field(&e, "max"), JsValue::from_f64(5.0));
    let msg = js_sys::Error::from(e).message();
    assert_eq!(
        String::from(msg),
        "μ = 42 is outside the allowed range [-7, 5]"
    );
}

#[wasm_bindgen_test]
fn malformed_inputs_are_errors_not_panics() {
    assert!(evaluate("nope", 3, &[0.0, 0.0], &PTS, &[0.5], 0).is_err());
    assert!(evaluate("lambda_mu", 3, &[0.0], &PTS, &[0.5], 0).is_err());
    assert!(evaluate("lambda_mu", 3, &[0.0, 0.0], &PTS[..9], &[0.5], 0).is_err());
    assert!(evaluate("lambda_mu", 3, &[f64::NAN, 0.0], &PTS, &[0.5], 0).is_err());
    assert!(evaluate("lambda_mu", 3, &[0.0, 0.0], &PTS, &[f64::INFINITY], 0).is_err());
    assert!(evaluate("lambda_mu", 3, &[0.0, 0.0], &PTS, &[0.5], 3).is_err());
    assert!(evaluate("gen_bernstein", 0, &[], &PTS[..3], &[0.5], 0).is_err());
    assert!(evaluate("gen_bernstein", 11, &[0.0; 11], &[0.0; 36], &[0.5], 0).is_err());
    assert!(elevate_degree(-1, &[], &[]).is_err());
    let mut pts = PTS;
    pts[4] = f64::NAN;
    assert!(evaluate("lambda_mu", 3, &[0.0, 0.0], &pts, &[0.5], 0).is_err());
}

#[wasm_bindgen_test]
fn sampler_fills_its_buffers_and_keeps_them_on_error() {
    let mut s = Sampler::new();
    s.set_family("lambda_mu", 3).unwrap();
    assert_eq!((s.point_count(), s.param_count()), (4, 2));
    assert!(s.set_family("lambda_mu", 5).is_err());
    assert!(s.set_topology(5, false).is_err());
    // Inputs are written by JS through views; here the core is fed through the same API.
    let ok = s.update(100, 64, 0, 1.0);
    assert!(ok.is_ok());
    assert_eq!(s.points_len(), 300);
    assert_eq!(s.line_len(), 6 * 99);
    assert_eq!(s.polygon_len(), 6 * 3);
    assert_eq!(s.basis_len(), 5 * 64);
    // All control points at the origin: a degenerate curve with undefined curvature, no NaN.
    assert_eq!(s.undefined_curvature(), 100);
    assert!(s.update(1, 64, 0, 1.0).is_err());
    assert_eq!(s.points_len(), 300);
}

#[wasm_bindgen_test]
fn sample_points_matches_evaluate_in_both_code_paths() {
    // Under `RUSTFLAGS=-C target-feature=+simd128` (as scripts/test.sh runs it) this checks
    // the f64x2 path; the scalar fallback is checked by the native `cargo test`.
    let mut s = Sampler::new();
    s.set_family("lambda_mu", 3).unwrap();
    for n in [2u32, 3, 64, 1001] {
        for (l, m) in [(0.0, 0.0), (1.0, -2.0), (3.0, -6.5)] {
            let pts = [0.0, 0.0, 0.0, 1.0, 2.0, 0.5, 3.0, 2.0, -0.5, 4.0, 0.0, 1.0];
            let ts: Vec<f64> = (0..n).map(|i| i as f64 / (n - 1) as f64).collect();
            let expected = evaluate("lambda_mu", 3, &[l, m], &pts, &ts, 0).unwrap();
            set_inputs(&mut s, &pts, &[l, m]);
            s.sample_points(n).unwrap();
            let got = sampled(&s);
            assert_eq!(got.len(), expected.len());
            for (a, b) in got.iter().zip(&expected) {
                assert!(
                    (a - b).abs() <= 1e-14 * (1.0 + b.abs()),
                    "n={n} λ={l} μ={m}: {a} vs {b}"
                );
            }
        }
    }
}

fn set_inputs(s: &mut Sampler, pts: &[f64], params: &[f64]) {
    // The facade's inputs live in wasm memory; in a wasm test the pointers are plain addresses.
    let mem = wasm_bindgen::memory().unchecked_into::<js_sys::WebAssembly::Memory>();
    let f64s = js_sys::Float64Array::new(&mem.buffer());
    f64s.subarray(
        s.control_ptr() as u32 / 8,
        s.control_ptr() as u32 / 8 + pts.len() as u32,
    )
    .copy_from(pts);
    f64s.subarray(
        s.params_ptr() as u32 / 8,
        s.params_ptr() as u32 / 8 + params.len() as u32,
    )
    .copy_from(params);
}

fn sampled(s: &Sampler) -> Vec<f64> {
    let mem = wasm_bindgen::memory().unchecked_into::<js_sys::WebAssembly::Memory>();
    let f64s = js_sys::Float64Array::new(&mem.buffer());
    let start = s.points_ptr() as u32 / 8;
    f64s.subarray(start, start + s.points_len() as u32).to_vec()
}
