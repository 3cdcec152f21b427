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

const FAMILIES: [&str; 14] = [
    "lambda_mu",
    "gen_bernstein",
    "wu_b",
    "wu_u",
    "wu_xia",
    "liu_tan_cubic",
    "liu_tan_quartic",
    "xu_wang_cubic",
    "xu_wang_quartic",
    "lambda_mu_g1",
    "lambda_mu_g2",
    "gamma",
    "beta",
    "no-such-family",
];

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
    for _ in 0..cases() {
        let family = FAMILIES[r.below(FAMILIES.len())];
        // Half the cases have the right shape (degree, counts) with values from the mix;
        // the other half are shapeless.
        let shaped = r.below(2) == 0;
        let degree = if shaped {
            [3, 1 + r.below(10) as i32, 4, 4, 1 + r.below(10) as i32][r.below(5)]
        } else {
            r.below(13) as i32 - 1
        };
        let nparams = if shaped {
            match family {
                "lambda_mu" => 2,
                "wu_b" | "wu_u" => 1,
                _ => degree.max(0) as usize,
            }
        } else {
            r.below(12)
        };
        let params: Vec<f64> = if shaped && r.below(2) == 0 {
            (0..nparams).map(|_| 2.0 * (r.unit() - 0.5)).collect()
        } else {
            r.values(nparams)
        };
        let npts = if shaped {
            degree.max(0) as usize + 1
        } else {
            r.below(13)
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
    for case in 0..cases() / 20 {
        let family = FAMILIES[r.below(FAMILIES.len())];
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
        let mut value = |r: &mut Rng| {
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
}
