//! The basis laws, checked once for every entry of the registry (instead of once per family
//! file): partition of unity, derivatives against central differences, the end values, the
//! family's symmetry, non-negativity on the non-negativity box (inside and on its faces) and
//! the tightness of every face of that box (just outside it some function is negative).
//!
//! A family's basis parameters are the registry parameters that have a non-negativity range
//! (the others — β1, β2, Δ, r — shape the spline, not the basis). What is specific to a family
//! — its end values and its symmetry — is in [`Laws::of`], keyed by the registry id, with the
//! thesis section and MATH.md's statement; an entry without laws fails the suite.
#![cfg(not(target_arch = "wasm32"))]

use glam::DVec3;
use shape_splines::basis::{SharedBasis, MAX_FUNCTIONS};
use shape_splines::curve::Piecewise;
use shape_splines::registry::{self, FamilySpec, Inputs, ParamSpec, Scope, Topology};

/// The registry entries this suite runs over.
fn entries() -> impl Iterator<Item = &'static FamilySpec> {
    registry::FAMILIES.iter()
}

/// The basis parameters of `spec` at degree n: its parameters with a non-negativity range
/// narrower than their hard range, in registry order.
fn basis_params(spec: &FamilySpec, n: usize) -> Vec<ParamSpec> {
    spec.params(n)
        .into_iter()
        .filter(|p| p.min != p.hard_min || p.max != p.hard_max)
        .collect()
}

/// The basis `spec` builds at degree n for the values of its basis parameters — the one place
/// that knows how the registry constructs a basis. Through the public API: a single curve's
/// basis directly, a spline's as the basis of its first segment (built on the default polygon,
/// every segment with these values, every other parameter at its default). `None` where the
/// registry refuses the values (beyond the hard range).
fn basis_of(spec: &FamilySpec, n: usize, values: &[f64]) -> Option<SharedBasis> {
    if spec.topology == Topology::Single {
        return spec.basis(n as i64, values).ok();
    }
    let all = spec.params(n);
    let basis = basis_params(spec, n);
    let value = |p: &ParamSpec| {
        basis
            .iter()
            .position(|b| b.key == p.key)
            .map_or(p.default, |k| values[k])
    };
    let scoped =
        |scope: Scope| -> Vec<f64> { all.iter().filter(|p| p.scope == scope).map(value).collect() };
    let count = spec.control_points(n);
    let points: Vec<DVec3> = (0..count)
        .map(|i| {
            let a = i as f64;
            DVec3::new(a, (a * 1.3).sin() * 2.0, (a * 0.7).cos())
        })
        .collect();
    let segments = spec.segments(n, count, false).ok()?;
    let joints = spec.joints(segments, false);
    let (seg, joint) = (scoped(Scope::Segment), scoped(Scope::Joint));
    let inputs = Inputs {
        degree: n,
        points: &points,
        closed: false,
        global: &scoped(Scope::Global),
        segment: &seg.repeat(segments),
        joint: &joint.repeat(joints),
    };
    let mut out = Piecewise::uniform(Vec::new(), false);
    spec.build(&inputs, &mut out).ok()?;
    Some(out.segments.first()?.shared_basis().clone())
}

/// What a family's functions are at t = 0 and t = 1, and how its symmetry maps parameters.
struct Laws {
    /// b_i(0), i = 0..count.
    at0: Vec<f64>,
    /// b_i(1).
    at1: Vec<f64>,
    /// The symmetry b_i(t; p) = b_{count−1−i}(1 − t; mirror(p)).
    mirror: fn(usize, &[f64]) -> Vec<f64>,
}

/// δ_{ij} as a vector of length `len`.
fn unit(len: usize, j: usize) -> Vec<f64> {
    (0..len).map(|i| if i == j { 1.0 } else { 0.0 }).collect()
}

/// λμ-B (1.1): b_i(t; λ, μ) = b_{3−i}(1 − t; μ, λ).
fn swap_pair(_n: usize, p: &[f64]) -> Vec<f64> {
    vec![p[1], p[0]]
}

/// One λ that maps to itself (Wu 1.2.1, Liu–Tan 1.2.3, Xu–Wang 1.2.4).
fn same(_n: usize, p: &[f64]) -> Vec<f64> {
    p.to_vec()
}

/// Generalized Bernstein (3.1.1, MATH.md): λ′_k = λ_{n+1−k}, the middle one negated for odd n.
fn reverse_negate_middle(n: usize, p: &[f64]) -> Vec<f64> {
    let mut q: Vec<f64> = p.iter().rev().copied().collect();
    if n % 2 == 1 {
        let m = n.div_ceil(2);
        q[m - 1] = -q[m - 1];
    }
    q
}

/// Wu–Xia (1.2.2): λ and μ swapped; for odd n = 2m+1 the free λ_{m+1} becomes
/// μ_{m+1} = −λ_{m+1}. Flat layout [λ1..λ_L, μ1..μ_M], L = ⌈n/2⌉, M = ⌊n/2⌋.
fn swap_lambda_mu(n: usize, p: &[f64]) -> Vec<f64> {
    let (l, m) = (n.div_ceil(2), n / 2);
    let (lam, mu) = p.split_at(l);
    let mut q: Vec<f64> = mu.to_vec();
    if n % 2 == 1 {
        q.push(-lam[m]);
    }
    q.extend_from_slice(&lam[..m]);
    q
}

impl Laws {
    /// The laws of the registry entry `id` at degree n (count = n + 1 or the window).
    fn of(id: &str, count: usize) -> Laws {
        let bezier = |mirror| Laws {
            at0: unit(count, 0),
            at1: unit(count, count - 1),
            mirror,
        };
        match id {
            // Bézier-type bases interpolate their end points: b_i(0) = δ_{i0}, b_i(1) = δ_{in}.
            "lambda_mu" | "lambda_mu_g1" | "lambda_mu_g2" | "gamma" | "beta" => bezier(swap_pair),
            "gen_bernstein" => bezier(reverse_negate_middle),
            "wu_b" | "wu_u" => bezier(same),
            "wu_xia" => bezier(swap_lambda_mu),
            // Liu–Tan: a segment starts and ends at the midpoints of its legs.
            "liu_tan_cubic" | "liu_tan_quartic" => Laws {
                at0: vec![0.5, 0.5, 0.0],
                at1: vec![0.0, 0.5, 0.5],
                mirror: same,
            },
            // Xu–Wang: the B-spline end weights (1, 4, 1)/6.
            "xu_wang_cubic" | "xu_wang_quartic" => Laws {
                at0: vec![1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0],
                at1: vec![0.0, 1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0],
                mirror: same,
            },
            other => panic!("registry entry {other} has no basis laws in this suite"),
        }
    }
}

/// The registry entries whose segments are λμ-B curves.
const SPLINES_OF_LAMBDA_MU: [&str; 4] = ["lambda_mu_g1", "lambda_mu_g2", "gamma", "beta"];

/// A small deterministic generator (xorshift64*), so the suite needs no seed and runs the same.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// One basis to check: an entry, a degree and its basis parameters.
struct Case {
    spec: &'static FamilySpec,
    n: usize,
    params: Vec<ParamSpec>,
}

fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    for spec in entries() {
        for n in spec.min_degree..=spec.max_degree {
            let params = basis_params(spec, n);
            out.push(Case { spec, n, params });
        }
    }
    out
}

impl Case {
    fn name(&self) -> String {
        format!("{} n={}", self.spec.id, self.n)
    }

    fn basis(&self, values: &[f64]) -> SharedBasis {
        basis_of(self.spec, self.n, values)
            .unwrap_or_else(|| panic!("{}: refused {values:?}", self.name()))
    }

    /// The basis inside or on the box, or `None` where the registry refuses the values for a
    /// documented reason: the λμ-B splines refuse λ or μ = −3 (an end tangent vanishes and a
    /// joint ratio divides by 3 + λ: MATH.md, Gamma- and Beta-splines); that face is the
    /// `lambda_mu` entry's too, checked there.
    fn basis_on_box(&self, values: &[f64]) -> Option<SharedBasis> {
        let b = basis_of(self.spec, self.n, values);
        if b.is_none() {
            assert!(
                SPLINES_OF_LAMBDA_MU.contains(&self.spec.id) && values.contains(&-3.0),
                "{}: refused {values:?}",
                self.name()
            );
        }
        b
    }

    /// Random values in the hard range.
    fn hard(&self, rng: &mut Rng) -> Vec<f64> {
        let v = self.params.iter();
        v.map(|p| rng.uniform(p.hard_min, p.hard_max)).collect()
    }

    /// Random values in the non-negativity box.
    fn in_box(&self, rng: &mut Rng) -> Vec<f64> {
        self.params
            .iter()
            .map(|p| rng.uniform(p.min, p.max))
            .collect()
    }

    /// The defaults of the basis parameters.
    fn defaults(&self) -> Vec<f64> {
        self.params.iter().map(|p| p.default).collect()
    }
}

fn eval(b: &SharedBasis, t: f64, order: usize) -> [f64; MAX_FUNCTIONS] {
    b.eval_array(t, order)
}

/// max_i |b_i⁽ᵒʳᵈᵉʳ⁾(t)|, at least 1: the scale of rounding errors.
fn scale(v: &[f64]) -> f64 {
    v.iter().fold(1.0f64, |m, x| m.max(x.abs()))
}

const RANDOM_SETS: usize = 40;
const RANDOM_TS: usize = 25;

#[test]
fn every_registry_entry_has_basis_parameters_and_laws() {
    for c in cases() {
        assert!(!c.params.is_empty(), "{}: no basis parameter", c.name());
        let b = c.basis(&c.defaults());
        let _ = Laws::of(c.spec.id, b.count());
    }
}

#[test]
fn partition_of_unity() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for c in cases() {
        for _ in 0..RANDOM_SETS {
            let p = c.hard(&mut rng);
            let b = c.basis(&p);
            for _ in 0..RANDOM_TS {
                let t = rng.next();
                for order in 0..=2 {
                    let v = eval(&b, t, order);
                    let sum: f64 = v[..b.count()].iter().sum();
                    let want = if order == 0 { 1.0 } else { 0.0 };
                    let tol = 1e-13 * scale(&v) * b.count() as f64;
                    assert!(
                        (sum - want).abs() <= tol,
                        "{} {p:?} t={t} order {order}: Σ = {sum}",
                        c.name()
                    );
                }
            }
        }
    }
}

#[test]
fn derivatives_match_central_differences() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let h = 1e-5;
    for c in cases() {
        for _ in 0..RANDOM_SETS {
            let p = c.hard(&mut rng);
            let b = c.basis(&p);
            for _ in 0..RANDOM_TS {
                let t = rng.uniform(0.01, 0.99);
                for order in 1..=2 {
                    let (hi, lo) = (eval(&b, t + h, order - 1), eval(&b, t - h, order - 1));
                    let exact = eval(&b, t, order);
                    // Truncation h²/6·|b‴| and rounding ε|b|/h, both well under 1e-6 of the
                    // scale of the lower derivative for these degrees and ranges.
                    let tol = 1e-6 * (scale(&exact) + scale(&hi));
                    for i in 0..b.count() {
                        let num = (hi[i] - lo[i]) / (2.0 * h);
                        assert!(
                            (num - exact[i]).abs() <= tol,
                            "{} {p:?} t={t} order {order} b{i}: {num} vs {}",
                            c.name(),
                            exact[i]
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn end_values() {
    let mut rng = Rng(0x0bad_cafe_dead_beef);
    for c in cases() {
        for _ in 0..RANDOM_SETS {
            let p = c.hard(&mut rng);
            let b = c.basis(&p);
            let laws = Laws::of(c.spec.id, b.count());
            for (t, want) in [(0.0, &laws.at0), (1.0, &laws.at1)] {
                let v = eval(&b, t, 0);
                for (i, w) in want.iter().enumerate() {
                    // A function that vanishes or is 1 at an end does so exactly.
                    let exact = *w == 0.0 || *w == 1.0;
                    let tol = if exact { 0.0 } else { 1e-15 };
                    assert!(
                        (v[i] - w).abs() <= tol,
                        "{} {p:?}: b{i}({t}) = {} (want {w})",
                        c.name(),
                        v[i]
                    );
                }
            }
        }
    }
}

#[test]
fn symmetry() {
    let mut rng = Rng(0x5eed_0000_0000_0001);
    for c in cases() {
        for _ in 0..RANDOM_SETS {
            let p = c.hard(&mut rng);
            let b = c.basis(&p);
            let laws = Laws::of(c.spec.id, b.count());
            let q = (laws.mirror)(c.n, &p);
            let Some(m) = basis_of(c.spec, c.n, &q) else {
                // The mirrored values lie outside the hard range (a hard range that is not
                // symmetric, as for the splines' λ, μ ∈ [−3, 5]): nothing to compare.
                continue;
            };
            let k = b.count();
            for _ in 0..RANDOM_TS {
                let t = rng.next();
                let (x, y) = (eval(&b, t, 0), eval(&m, 1.0 - t, 0));
                for i in 0..k {
                    assert!(
                        (x[i] - y[k - 1 - i]).abs() <= 1e-13 * scale(&x),
                        "{} {p:?} t={t}: b{i} = {} but mirrored {}",
                        c.name(),
                        x[i],
                        y[k - 1 - i]
                    );
                }
            }
        }
    }
}

/// The smallest value of any function of `b` over a grid of [0, 1] refined towards both ends
/// (where a function that vanishes to high order turns negative first).
fn min_value(b: &SharedBasis) -> f64 {
    min_value_on(b, 4000)
}

/// [`min_value`] on a grid of `steps` + 1 points (and the refinements towards the ends).
fn min_value_on(b: &SharedBasis, steps: usize) -> f64 {
    let mut ts: Vec<f64> = (0..=steps).map(|j| j as f64 / steps as f64).collect();
    for e in 4..=12 {
        let t = 10f64.powi(-e);
        ts.extend([t, 1.0 - t]);
    }
    ts.iter()
        .flat_map(|&t| eval(b, t, 0).into_iter().take(b.count()))
        .fold(f64::INFINITY, f64::min)
}

/// Rounding allowance for non-negativity: the two-term bases are exactly ≥ 0; the dense ones
/// (Liu–Tan, Xu–Wang) touch 0 inside (0, 1) at their sharp lower ends, up to rounding.
const ROUNDING: f64 = 1e-13;

#[test]
fn non_negative_inside_the_box_and_on_its_faces() {
    let mut rng = Rng(0xfeed_face_0000_0042);
    for c in cases() {
        let mut sets: Vec<Vec<f64>> = (0..RANDOM_SETS).map(|_| c.in_box(&mut rng)).collect();
        for k in 0..c.params.len() {
            for end in [c.params[k].min, c.params[k].max] {
                for _ in 0..3 {
                    let mut p = c.in_box(&mut rng);
                    p[k] = end;
                    sets.push(p);
                }
            }
        }
        for p in sets {
            let Some(b) = c.basis_on_box(&p) else {
                continue;
            };
            let v = min_value_on(&b, 1000);
            assert!(v >= -ROUNDING, "{} {p:?}: a value {v} < 0", c.name());
        }
    }
}

#[test]
fn non_negative_at_every_corner_of_the_box() {
    // Where each function's coefficients are affine in the parameters (every family here),
    // the smallest value over the box at a fixed t is attained at a corner: all 2^k corners.
    for c in cases() {
        let k = c.params.len();
        for mask in 0u32..(1 << k) {
            let p: Vec<f64> = (0..k)
                .map(|j| {
                    let s = &c.params[j];
                    if mask & (1 << j) == 0 {
                        s.min
                    } else {
                        s.max
                    }
                })
                .collect();
            let Some(b) = c.basis_on_box(&p) else {
                continue;
            };
            let v = min_value_on(&b, 400);
            assert!(v >= -ROUNDING, "{} corner {p:?}: a value {v} < 0", c.name());
        }
    }
}

#[test]
fn every_face_of_the_box_is_tight() {
    // For each face (one parameter at an end of its range, the others at their defaults),
    // the point a little outside it makes some function negative, beyond rounding.
    let mut report = Vec::new();
    for c in cases() {
        for k in 0..c.params.len() {
            let s = &c.params[k];
            let step = 1e-2 * (s.max - s.min);
            for (face, outside) in [(s.min, s.min - step), (s.max, s.max + step)] {
                let mut p = c.defaults();
                p[k] = outside;
                match basis_of(c.spec, c.n, &p) {
                    None => report.push(format!(
                        "{} {} = {face}: the hard range ends at the face (outside refused)",
                        c.name(),
                        s.key
                    )),
                    Some(b) => {
                        let v = min_value(&b);
                        assert!(
                            v < 0.0,
                            "{} {} = {outside} (outside the face {face}): min {v} ≥ 0 — not tight",
                            c.name(),
                            s.key
                        );
                    }
                }
            }
        }
    }
    // The only faces this suite cannot cross are the λμ-B splines' λ, μ = −3 (their hard
    // range starts there: the end tangent vanishes); the same face is crossed, and tight, in
    // the `lambda_mu` entry.
    for r in &report {
        assert!(
            SPLINES_OF_LAMBDA_MU
                .iter()
                .any(|id| r.starts_with(&format!("{id} ")))
                && r.contains("= -3"),
            "{r}"
        );
    }
}
