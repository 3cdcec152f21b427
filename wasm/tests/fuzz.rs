//! Fuzzing the R³ wasm facade with random and adversarial input (run by `wasm-pack test
//! --node -- --test fuzz`; `npm run fuzz` runs more cases): NaN and ±Inf, huge and tiny
//! magnitudes, coincident and collinear control points, zero-length segments, β1 → 0,
//! parameters at and beyond their range ends, wrong lengths, empty and 10⁵-point input.
//! Every call must return a typed error or finite output — a panic aborts the test.
#![cfg(target_arch = "wasm32")]

use js_sys::Reflect;
use shape_splines::js::api::{
    basis_values, curvature_at, elevate_degree, evaluate, families, param_warnings,
};
use shape_splines::js::Sampler;
use shape_splines::registry::{family as spec_of, Scope, FAMILIES};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

/// Cases per run: `FUZZ_CASES` at build time (npm run fuzz), else 100 000 (split over tests).
fn cases() -> usize {
    option_env!("FUZZ_CASES")
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000)
}

/// xorshift64*: deterministic, seedable.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A number from a mix of ordinary, edge and hostile values.
    fn value(&mut self) -> f64 {
        match self.below(16) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => 1e300 * (self.unit() - 0.5),
            4 => 1e-300 * (self.unit() - 0.5),
            5 => 0.0,
            6 => -3.0,
            7 => 1.0,
            8 => 5.0,
            9 => -7.0,
            10 => f64::MIN_POSITIVE,
            _ => 20.0 * (self.unit() - 0.5),
        }
    }
    fn values(&mut self, n: usize) -> Vec<f64> {
        (0..n).map(|_| self.value()).collect()
    }
    /// Control points: random, coincident, collinear, huge, or with hostile entries.
    fn points(&mut self, n: usize) -> Vec<f64> {
        match self.below(6) {
            0 => vec![1.5; 3 * n],
            1 => (0..n)
                .flat_map(|i| [i as f64, 2.0 * i as f64, 0.0])
                .collect(),
            2 => (0..3 * n).map(|_| 1e150 * (self.unit() - 0.5)).collect(),
            3 => self.values(3 * n),
            _ => (0..3 * n).map(|_| 10.0 * (self.unit() - 0.5)).collect(),
        }
    }
}

/// Every family of the registry (the table `families()` publishes), and an unknown id: a
/// family added to the registry is fuzzed without being listed here.
fn family_ids() -> Vec<&'static str> {
    let mut ids: Vec<&'static str> = FAMILIES.iter().map(|f| f.id).collect();
    ids.push("no-such-family");
    ids
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn is_typed_error(e: &JsValue) -> bool {
    e.is_instance_of::<js_sys::Error>()
        && Reflect::get(e, &JsValue::from_str("code"))
            .map(|c| c.is_string())
            .unwrap_or(false)
}

#[wasm_bindgen_test]
fn stateless_functions_never_panic_and_never_return_nan() {
    let mut r = Rng(0x9E37_79B9_7F4A_7C15);
    let (mut ok, mut err) = (0usize, 0usize);
    let ids = family_ids();
    for _ in 0..cases() {
        let family = ids[r.below(ids.len())];
        // Half the cases have the right shape (a degree of the family, its parameter and
        // point counts) with values from the mix; the other half are shapeless.
        let spec = spec_of(family).ok().filter(|_| r.below(2) == 0);
        let degree = match spec {
            Some(f) => (f.min_degree + r.below(f.max_degree - f.min_degree + 1)) as i32,
            None => r.below(13) as i32 - 1,
        };
        let nparams = match spec {
            Some(f) => f.scoped(degree as usize, Scope::Global).len(),
            None => r.below(12),
        };
        let params: Vec<f64> = if spec.is_some() && r.below(2) == 0 {
            (0..nparams).map(|_| 2.0 * (r.unit() - 0.5)).collect()
        } else {
            r.values(nparams)
        };
        let npts = match spec {
            Some(f) => f.control_points(degree as usize),
            None => r.below(13),
        };
        let pts = r.points(npts);
        let ts: Vec<f64> = (0..r.below(6))
            .map(|_| if r.below(8) == 0 { r.value() } else { r.unit() })
            .collect();
        let order = r.below(4) as u32;
        let results = [
            evaluate(family, degree, &params, &pts, &ts, order),
            basis_values(family, degree, &params, &ts, order),
            elevate_degree(degree, &params, &pts),
        ];
        for res in results {
            match res {
                Ok(v) => {
                    assert!(
                        finite(&v),
                        "{family} n={degree} params={params:?} pts={pts:?} t={ts:?}: {v:?}"
                    );
                    ok += 1;
                }
                Err(e) => {
                    assert!(is_typed_error(&e));
                    err += 1;
                }
            }
        }
        // Curvature is NaN exactly where it is undefined (documented); anything else is finite.
        if let Ok(k) = curvature_at(family, degree, &params, &pts, &ts) {
            assert!(k.iter().all(|x| x.is_nan() || (x.is_finite() && *x >= 0.0)));
        }
        let _ = param_warnings(family, degree, &params);
    }
    assert!(
        ok > 1000 && err > 1000,
        "the fuzzer must reach both outcomes: ok {ok}, err {err}"
    );
    assert!(families().starts_with('['));
}

#[wasm_bindgen_test]
fn the_sampler_survives_hostile_inputs_and_keeps_its_buffers_finite() {
    let mut r = Rng(0xD1B5_4A32_D192_ED03);
    let mut s = Sampler::new();
    let mut updated = 0usize;
    let ids = family_ids();
    let mut updated_per_family = vec![0usize; ids.len()];
    for case in 0..cases() / 20 {
        let which = r.below(ids.len());
        let family = ids[which];
        let _ = s.set_family(family, r.below(12) as i32);
        // Mostly the family's own point count (so updates are reached), sometimes hostile.
        let points = match r.below(10) {
            0 => 0,
            1 => 100_000,
            2 | 3 => r.below(12),
            _ => s.point_count() + r.below(3),
        };
        let mild = r.below(2) == 0;
        let closed = r.below(3) == 0;
        if s.set_topology(points as u32, closed).is_err() {
            continue;
        }
        let n = s.point_count();
        let pts = r.points(n.min(64));
        for (i, c) in pts.chunks_exact(3).enumerate() {
            s.set_point(i as u32, c[0], c[1], c[2]).unwrap();
        }
        let value = |r: &mut Rng| {
            if mild {
                1.0 + 0.5 * (r.unit() - 0.5)
            } else {
                r.value()
            }
        };
        for k in 0..s.param_count() {
            let v = value(&mut r);
            s.set_param(0, 0, k as u32, v).unwrap();
        }
        for at in 0..s.segment_count() {
            for k in 0..s.segment_param_count() {
                let v = value(&mut r);
                s.set_param(1, at as u32, k as u32, v).unwrap();
            }
        }
        // β1 → 0 and friends: joint values from the hostile mix.
        for at in 0..s.joint_count() {
            for k in 0..s.joint_param_count() {
                let v = if r.below(4) == 0 {
                    1e-300
                } else {
                    value(&mut r)
                };
                s.set_param(2, at as u32, k as u32, v).unwrap();
            }
        }
        assert!(
            s.set_param(0, 0, 99, 0.0).is_err() && s.set_point(n as u32, 0.0, 0.0, 0.0).is_err()
        );
        let samples = [2u32, 3, 17, 64, 1, 0, 200_000][r.below(7)];
        let result = if case % 2 == 0 {
            s.update(samples, 16, r.below(4) as u32, r.value())
        } else {
            s.sample_points(samples)
        };
        match result {
            Ok(()) => {
                updated += 1;
                updated_per_family[which] += 1;
                assert!(
                    s.outputs_finite(),
                    "{family}: a non-finite value in an output buffer"
                );
            }
            Err(e) => assert!(is_typed_error(&e), "{family}: untyped error"),
        }
    }
    assert!(
        updated > 100,
        "the fuzzer must reach valid updates: {updated}"
    );
    // Every registry family reached valid updates, not only its errors.
    for (id, n) in ids.iter().zip(&updated_per_family).take(FAMILIES.len()) {
        assert!(*n > 0, "{id}: no valid update was fuzzed");
    }
}

/// Unit quaternions (flat wxyz) from the hostile mix: random, identical, antipodal pairs,
/// non-unit, zero, huge, or with NaN / ±∞ entries.
fn quats(r: &mut Rng, n: usize) -> Vec<f64> {
    let mut v: Vec<f64> = (0..4 * n).map(|_| r.unit() - 0.5).collect();
    match r.below(8) {
        0 if n >= 2 => {
            // identical consecutive points
            let (a, b) = v.split_at_mut(4);
            b[..4].copy_from_slice(a);
        }
        1 if n >= 2 => {
            // an antipodal pair
            for k in 0..4 {
                v[4 + k] = -v[k];
            }
        }
        2 => v.iter_mut().for_each(|x| *x *= 1e150),
        3 => v.iter_mut().for_each(|x| *x *= 1e-300),
        4 => {
            let i = r.below(v.len().max(1));
            if let Some(x) = v.get_mut(i) {
                *x = r.value();
            }
        }
        5 => v.iter_mut().for_each(|x| *x = 0.0),
        _ => {}
    }
    v
}

#[wasm_bindgen_test]
fn the_s3_facade_never_panics_and_its_outputs_are_finite_and_unit() {
    use shape_splines::js::sphere::{
        s3_angular_velocity, s3_end_tangents, s3_evaluate, s3_g1_residuals, s3_project,
        s3_slerp_orientations, s3_slerp_points, s3_unproject,
    };
    use shape_splines::sphere::kinds::{Kind, KINDS};
    let mut r = Rng(0xA076_1D64_78BD_642F);
    let (mut ok, mut err) = (0usize, 0usize);
    // Every kind of the table, and an unknown one.
    let kinds: Vec<&str> = KINDS.iter().map(|k| k.id).chain(["nope"]).collect();
    let projections = ["stereo-neg", "stereo-pos", "w0", "bad"];
    for _ in 0..cases() / 10 {
        let kind = kinds[r.below(kinds.len())];
        let n = if r.below(4) == 0 {
            r.below(70)
        } else {
            [2, 3, 4, 5, 6][r.below(5)]
        };
        let pts = quats(&mut r, n);
        let nparams = Kind::from_id(kind).map_or(n.saturating_sub(1), |k| k.param_count(n));
        let mild = r.below(2) == 0;
        let params: Vec<f64> = (0..if r.below(6) == 0 { r.below(8) } else { nparams })
            .map(|_| {
                if mild {
                    2.0 * (r.unit() - 0.5)
                } else {
                    r.value()
                }
            })
            .collect();
        let s = if r.below(4) == 0 { r.value() } else { 1.0 };
        let ts: Vec<f64> = (0..r.below(6))
            .map(|_| {
                if r.below(12) == 0 {
                    r.value()
                } else {
                    r.unit()
                }
            })
            .collect();
        let unit = |v: &[f64]| {
            v.chunks_exact(4).all(|q| {
                ((q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt() - 1.0).abs() < 1e-12
            })
        };
        match s3_evaluate(kind, &pts, &params, s, &ts, 0) {
            Ok(v) => {
                assert!(
                    finite(&v) && unit(&v),
                    "{kind}: {pts:?} {params:?} {ts:?} → {v:?}"
                );
                ok += 1;
            }
            Err(e) => {
                assert!(is_typed_error(&e));
                err += 1;
            }
        }
        for res in [
            s3_evaluate(kind, &pts, &params, s, &ts, r.below(4) as u32),
            s3_angular_velocity(kind, &pts, &params, s, &ts),
            s3_end_tangents(kind, &pts, &params, s),
        ] {
            match res {
                Ok(v) => assert!(finite(&v), "{kind}: non-finite derivative"),
                Err(e) => assert!(is_typed_error(&e)),
            }
        }
        if let Ok(v) = s3_g1_residuals(&pts, &params, s) {
            assert!(v.iter().all(|x| x.is_finite()));
        }
        let (a, b) = (quats(&mut r, 1), quats(&mut r, 1));
        for res in [
            s3_slerp_points(&a, &b, &ts),
            s3_slerp_orientations(&a, &b, &ts),
        ] {
            match res {
                Ok(v) => assert!(finite(&v) && unit(&v), "slerp {a:?} {b:?} {ts:?} → {v:?}"),
                Err(e) => assert!(is_typed_error(&e)),
            }
        }
        let proj = projections[r.below(projections.len())];
        let rot = quats(&mut r, 2);
        if let Ok(v) = s3_project(proj, &rot, &pts) {
            assert!(finite(&v), "projection {proj}: non-finite");
        }
        let p3: Vec<f64> = (0..3 * n).map(|_| r.value()).collect();
        if let Ok(v) = s3_unproject(proj, &rot, &p3) {
            assert!(finite(&v), "unprojection {proj}: non-finite");
        }
    }
    assert!(
        ok > 500 && err > 500,
        "the fuzzer must reach both outcomes: ok {ok}, err {err}"
    );
}

#[wasm_bindgen_test]
fn the_arena_never_panics_and_its_output_is_finite() {
    use shape_splines::js::arena::s3_arena;
    use shape_splines::sphere::arena::METHODS;
    let mut r = Rng(0x9E37_79B9_7F4A_7C15);
    let (mut ok, mut err) = (0usize, 0usize);
    let times = ["uniform", "chordal", "centripetal", "given", "bad"];
    let aligns = ["given", "predecessor", "bad"];
    for _ in 0..cases() / 200 {
        let n = if r.below(6) == 0 {
            r.below(12)
        } else {
            [2, 3, 4, 5][r.below(4)]
        };
        let pts = quats(&mut r, n);
        let time = times[r.below(times.len())];
        let given: Vec<f64> = if r.below(3) == 0 {
            (0..n + r.below(2)).map(|_| r.value()).collect()
        } else {
            (0..n).map(|i| i as f64 + r.unit()).collect()
        };
        let mut ids = Vec::new();
        let mut params = Vec::new();
        for _ in 0..1 + r.below(4) {
            let (id, count) = if r.below(20) == 0 {
                ("nope", 0)
            } else {
                METHODS[r.below(METHODS.len())]
            };
            ids.push(id);
            let mild = r.below(2) == 0;
            for k in 0..count + usize::from(r.below(15) == 0) {
                params.push(if mild {
                    if id == "shape-spline" && k == 3 {
                        1.0
                    } else {
                        r.unit() - 0.5
                    }
                } else {
                    r.value()
                });
            }
        }
        let samples = if r.below(10) == 0 {
            r.below(4) as u32
        } else {
            2 + r.below(40) as u32
        };
        let reference = r.below(6) as i32 - 1;
        let align = aligns[r.below(aligns.len())];
        match s3_arena(
            &pts,
            time,
            &given,
            align,
            &ids.join(","),
            &params,
            samples,
            reference,
        ) {
            Ok(v) => {
                assert!(finite(&v), "arena {ids:?} {pts:?} → non-finite");
                ok += 1;
            }
            Err(e) => {
                assert!(is_typed_error(&e));
                err += 1;
            }
        }
    }
    assert!(
        ok > 20 && err > 20,
        "the fuzzer must reach both outcomes: ok {ok}, err {err}"
    );
}
