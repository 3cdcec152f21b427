//! The R³ constructions of the library module (`shape_splines::js::r3_constructions`) with
//! random and adversarial input (run by `wasm-pack test --node -- --test r3_constructions`):
//! every call returns a typed error or a value, never a panic; valid splines get finite Bézier
//! points and the Beta-constraints hold at every Beta-spline joint (their residuals read by name).
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Float64Array, Reflect};
use shape_splines::js::r3_constructions::{beta_joint, segment_basis_values, R3Spline};
use shape_splines::registry::{Scope, Topology, FAMILIES};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

/// xorshift64*.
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
    /// Mostly ordinary values, sometimes hostile ones.
    fn value(&mut self, lo: f64, hi: f64) -> f64 {
        match self.below(12) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => 1e300,
            3 => 0.0,
            4 => -3.0,
            _ => lo + (hi - lo) * self.unit(),
        }
    }
}

fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(key)).unwrap()
}

fn is_typed_error(e: &JsValue) -> bool {
    e.is_instance_of::<js_sys::Error>() && get(e, "code").is_string()
}

fn typed<T>(r: Result<T, JsValue>) -> Option<T> {
    match r {
        Ok(v) => Some(v),
        Err(e) => {
            assert!(is_typed_error(&e));
            None
        }
    }
}

#[wasm_bindgen_test]
fn every_construction_returns_a_value_or_a_typed_error() {
    let mut r = Rng(0x2545_F491_4F6C_DD1D);
    let (mut ok, mut err) = (0usize, 0usize);
    for _ in 0..4000 {
        let f = &FAMILIES[r.below(FAMILIES.len())];
        let n = f.min_degree + r.below(f.max_degree - f.min_degree + 1);
        let closable = matches!(f.topology, Topology::Spline { closable: true, .. });
        let closed = closable && r.below(2) == 0;
        let count = f.control_points(n) + r.below(3);
        let hostile = r.below(4) == 0;
        let pts: Vec<f64> = (0..3 * count)
            .map(|_| {
                if hostile {
                    r.value(-5.0, 5.0)
                } else {
                    10.0 * (r.unit() - 0.5)
                }
            })
            .collect();
        let segs = f.segments(n, count, closed).unwrap_or(1);
        let joints = f.joints(segs, closed);
        let scoped = |r: &mut Rng, scope, copies: usize| -> Vec<f64> {
            (0..copies)
                .flat_map(|_| f.scoped(n, scope))
                .map(|p| {
                    if hostile {
                        r.value(p.hard_min, p.hard_max)
                    } else {
                        p.min.max(p.hard_min)
                            + (p.max.min(p.hard_max) - p.min.max(p.hard_min)) * r.unit()
                    }
                })
                .collect()
        };
        let g = scoped(&mut r, Scope::Global, 1);
        let s = scoped(&mut r, Scope::Segment, segs);
        let j = scoped(&mut r, Scope::Joint, joints);
        let us: Vec<f64> = (0..4).map(|_| r.value(0.0, segs as f64)).collect();
        let (d, id) = (n as i32, f.id);
        // The spline of `family` at `degree` on these inputs (the Gamma- and Beta-splines' on
        // every family's polygon and parameters too).
        let on = |family: &str, degree: i32| {
            typed(R3Spline::new(family, degree, &pts, closed, &g, &s, &j))
        };
        let spline = on(id, d);
        let with = |sp: &Option<R3Spline>, f: &dyn Fn(&R3Spline) -> Result<JsValue, JsValue>| {
            sp.as_ref().and_then(|sp| typed(f(sp)))
        };
        let (gamma, beta) = (on("gamma", 3), on("beta", 3));
        let results = [
            with(&spline, &|sp| sp.bezier_points()),
            with(&spline, &|sp| sp.geometry(&us)),
            with(&spline, &|sp| sp.end_curvatures()),
            with(&spline, &|sp| Ok(sp.continuity())),
            with(&gamma, &|sp| sp.gamma_quantities()),
            with(&beta, &|sp| sp.beta_quantities()),
            typed(beta_joint(
                &pts[..9.min(pts.len())],
                r.value(-3.0, 5.0),
                r.value(-3.0, 5.0),
                r.value(0.05, 10.0),
                r.value(-40.0, 40.0),
            )),
        ];
        for v in &results {
            if v.is_some() {
                ok += 1;
            } else {
                err += 1;
            }
        }
        // Another family's own quantities: a typed error, never a panic.
        let _ = with(&spline, &|sp| sp.gamma_quantities());
        let _ = with(&spline, &|sp| sp.beta_quantities());
        let _ = typed(segment_basis_values(
            id,
            d,
            &s[..s.len().min(f.scoped(n, Scope::Segment).len())],
            &us,
            r.below(4) as u32,
        ));
        // Valid spline input: finite Bézier points.
        if let Some(segments) = &results[0] {
            for seg in Array::from(segments).iter() {
                let q: Float64Array = get(&seg, "bezierPoints").unchecked_into();
                assert!(q.to_vec().iter().all(|x| x.is_finite()), "{id}");
            }
        }
        // The Beta-spline's constraints hold whenever it is built from ordinary values.
        if let (Some(b), false) = (&results[5], hostile) {
            for jq in Array::from(&get(b, "joints")).iter() {
                let c = get(&jq, "constraints");
                for k in ["position", "first", "second"] {
                    let rel = get(&get(&c, k), "relative").as_f64().unwrap();
                    assert!(rel < 1e-9, "{k}: {rel}");
                }
            }
        }
    }
    assert!(ok > 1000 && err > 1000, "ok {ok}, err {err}");
}
