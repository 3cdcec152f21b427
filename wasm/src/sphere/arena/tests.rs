//! The arena against the mathematics: interpolation where claimed, unit norm, ω against
//! finite differences of q, ω̇ against finite differences of ω, the measured continuity of
//! each method, KB(0, 0, 0) = Catmull–Rom, hand-computable metrics (one great circle at
//! uniform speed), metrics against dense-sample integration, the hemisphere switch, and
//! typed errors for bad input.

use glam::{DQuat, DVec3};

use super::measure::{Continuity, Metrics};
use super::run::{run, ArenaRun};
use super::*;
use crate::sphere::quat::{exp_pure, mul, pure};
use crate::sphere::slerp::angle_between;

struct Rng(u64);
impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn vec(&mut self) -> DVec3 {
        DVec3::new(self.unit() - 0.5, self.unit() - 0.5, self.unit() - 0.5)
    }
}

/// `n` keyframes, consecutive ones 0.2..1.2 rad apart on S³ in random directions.
fn walk(seed: u64, n: usize) -> Vec<DQuat> {
    let mut r = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let mut q = exp_pure(r.vec() * 3.0);
    let mut out = vec![q];
    for _ in 1..n {
        let step = 0.2 + r.unit();
        q = mul(q, exp_pure(r.vec().normalize() * step));
        out.push(q);
    }
    out
}

fn all_methods(n: usize) -> Vec<MethodSpec> {
    let mut m = vec![
        MethodSpec::Slerp,
        MethodSpec::Squad,
        MethodSpec::CatmullRom,
        MethodSpec::KochanekBartels {
            tension: 0.3,
            continuity: -0.4,
            bias: 0.5,
        },
        MethodSpec::BarryGoldman,
        MethodSpec::KimKimShin,
        MethodSpec::ShapeSpline {
            lambdas: [0.5, -1.0, 0.25],
            s: 1.0,
        },
    ];
    if n == 4 {
        m.push(MethodSpec::Cumulative {
            lambda: 0.5,
            mu: -1.0,
        });
    }
    m
}

const TIMES: [Times; 3] = [Times::Uniform, Times::Chordal, Times::Centripetal];

fn arena(keys: &[DQuat], times: &Times, methods: &[MethodSpec]) -> ArenaRun {
    run(keys, times, Alignment::AsGiven, methods, 400, Some(0)).unwrap()
}

fn metrics<'a>(r: &'a ArenaRun, id: &str) -> &'a Metrics {
    &r.methods
        .iter()
        .find(|m| m.curve.id() == id)
        .unwrap()
        .metrics
}

#[test]
fn interpolating_methods_pass_through_every_keyframe_and_all_stay_unit() {
    for seed in 0..6 {
        for n in [2, 3, 4, 7] {
            let keys = walk(seed, n);
            for times in &TIMES {
                let r = arena(&keys, times, &all_methods(n));
                let (q, t) = (r.track.keys(), r.track.times());
                for m in &r.methods {
                    for s in &m.samples.q {
                        assert!(
                            (s.length() - 1.0).abs() < 1e-12,
                            "{} not unit",
                            m.curve.id()
                        );
                    }
                    let c = m.curve.as_ref();
                    if c.interpolates() {
                        for i in 0..n {
                            let d = (c.point(t[i]).unwrap() - q[i]).length();
                            assert!(d < 1e-12, "{} misses key {i} by {d}", c.id());
                            // and the left piece reaches it too
                            if i > 0 {
                                let (ql, _) = c.piece_eval(i - 1, t[i]).unwrap();
                                assert!((ql - q[i]).length() < 1e-12, "{} left {i}", c.id());
                            }
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn omega_matches_finite_differences_of_q_and_omega_dot_those_of_omega() {
    for seed in 0..4 {
        let keys = walk(seed, 4);
        for times in &TIMES {
            let r = arena(&keys, times, &all_methods(4));
            for m in &r.methods {
                let c = m.curve.as_ref();
                let b = c.breaks();
                for k in 0..b.len() - 1 {
                    for f in [0.13, 0.5, 0.91] {
                        let t = b[k] + f * (b[k + 1] - b[k]);
                        let h = 1e-5 * (b[k + 1] - b[k]);
                        let q = c.point(t).unwrap();
                        let fd = (c.point(t + h).unwrap() - c.point(t - h).unwrap()) / (2.0 * h);
                        let w_fd = omega_of(q, fd);
                        let w = c.angular_velocity(t).unwrap();
                        assert!(
                            (w - w_fd).length() < 1e-7 * (1.0 + w.length()),
                            "{} ω at {t}: {w} vs {w_fd}",
                            c.id()
                        );
                        let a = c.angular_acceleration(t).unwrap();
                        let hh = 1e-4 * (b[k + 1] - b[k]);
                        let a_fd = (c.angular_velocity(t + hh).unwrap()
                            - c.angular_velocity(t - hh).unwrap())
                            / (2.0 * hh);
                        assert!(
                            (a - a_fd).length() < 1e-5 * (1.0 + a.length()),
                            "{} ω̇ at {t}: {a} vs {a_fd}",
                            c.id()
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn kochanek_bartels_with_zero_tcb_is_catmull_rom() {
    for seed in 0..5 {
        let keys = walk(seed, 6);
        for times in &TIMES {
            let kb = MethodSpec::KochanekBartels {
                tension: 0.0,
                continuity: 0.0,
                bias: 0.0,
            };
            let r = arena(&keys, times, &[MethodSpec::CatmullRom, kb]);
            let (a, b) = (&r.methods[0].samples.q, &r.methods[1].samples.q);
            for (p, q) in a.iter().zip(b) {
                assert!((*p - *q).length() < 1e-14);
            }
            // and a non-zero tension makes a different curve
            let r = arena(
                &keys,
                times,
                &[
                    MethodSpec::CatmullRom,
                    MethodSpec::from_id("kochanek-bartels", &[0.5, 0.0, 0.0]).unwrap(),
                ],
            );
            assert!(r.methods[1].metrics.max_angle_to_reference > 1e-3);
        }
    }
}

#[test]
fn measured_continuity_of_each_method() {
    for seed in 0..5 {
        let keys = walk(seed, 6);
        for times in &TIMES {
            let r = arena(&keys, times, &all_methods(6));
            assert_eq!(metrics(&r, "slerp").class, Continuity::C0);
            for j in &metrics(&r, "slerp").joints {
                assert!(j.omega_jump > 1e-3 && j.tangent_angle > 1e-3);
            }
            assert_eq!(
                metrics(&r, "catmull-rom").class,
                Continuity::C1,
                "{times:?}"
            );
            assert_eq!(
                metrics(&r, "barry-goldman").class,
                Continuity::C1,
                "{times:?}"
            );
            assert_eq!(
                metrics(&r, "kim-kim-shin").class,
                Continuity::C2,
                "{times:?}"
            );
            // KB with continuity ≠ 0: the tangent direction jumps
            assert_eq!(metrics(&r, "kochanek-bartels").class, Continuity::C0);
            // the thesis's spline: G¹ at least, by construction
            assert!(metrics(&r, "shape-spline").class >= Continuity::G1);
            let squad = metrics(&r, "squad");
            if *times == Times::Uniform {
                assert!(
                    squad.class >= Continuity::C1,
                    "squad uniform {:?}",
                    squad.class
                );
            } else {
                assert_eq!(squad.class, Continuity::G1, "squad {times:?}");
            }
            // KKS's ω̇ jumps are rounding only; Catmull–Rom's are not
            for j in &metrics(&r, "kim-kim-shin").joints {
                assert!(
                    j.omega_dot_jump < 1e-9 * (1.0 + j.omega_dot),
                    "{}",
                    j.omega_dot_jump
                );
            }
            assert!(metrics(&r, "catmull-rom")
                .joints
                .iter()
                .any(|j| j.omega_dot_jump > 1e-2));
        }
    }
}

#[test]
fn kim_kim_shin_approximates_but_keeps_the_ends_and_barry_goldman_is_not_catmull_rom() {
    for seed in 0..5 {
        let keys = walk(seed, 6);
        let r = arena(
            &keys,
            &Times::Centripetal,
            &[
                MethodSpec::CatmullRom,
                MethodSpec::BarryGoldman,
                MethodSpec::KimKimShin,
            ],
        );
        let (q, t) = (r.track.keys(), r.track.times());
        let kks = r.methods[2].curve.as_ref();
        assert!(!kks.interpolates());
        assert!((kks.point(t[0]).unwrap() - q[0]).length() < 1e-12);
        assert!((kks.point(t[5]).unwrap() - q[5]).length() < 1e-12);
        let miss = (1..5)
            .map(|i| (kks.point(t[i]).unwrap() - q[i]).length())
            .fold(0.0, f64::max);
        assert!(miss > 1e-2, "KKS interpolates? {miss}");
        // Barry–Goldman interpolates (checked above) and is another curve on non-uniform times
        assert!(r.methods[1].metrics.max_angle_to_reference > 1e-3);
    }
}

/// q_i = q0 exp(iθn): every keyframe on one great circle, θ apart.
fn great_circle(n: usize, theta: f64) -> Vec<DQuat> {
    let q0 = exp_pure(DVec3::new(0.3, -0.2, 0.5));
    let axis = DVec3::new(1.0, 2.0, -2.0) / 3.0;
    (0..n)
        .map(|i| mul(q0, exp_pure(axis * (theta * i as f64))))
        .collect()
}

#[test]
fn one_great_circle_at_uniform_speed_gives_the_hand_computed_metrics() {
    let (n, theta) = (5, 0.7);
    let keys = great_circle(n, theta);
    for times in &TIMES {
        let r = arena(&keys, times, &all_methods(n));
        let speed = match times {
            Times::Uniform => theta,
            Times::Chordal => 1.0,
            _ => theta.sqrt(),
        };
        let total = (n - 1) as f64 * theta;
        for id in [
            "slerp",
            "squad",
            "catmull-rom",
            "barry-goldman",
            "kim-kim-shin",
        ] {
            let m = metrics(&r, id);
            assert!(
                (m.turning - total).abs() < 1e-9,
                "{id} turning {}",
                m.turning
            );
            assert!(
                (m.max_omega - speed).abs() < 1e-9,
                "{id} |ω| {}",
                m.max_omega
            );
            assert!(m.spread < 1e-7, "{id} spread {}", m.spread);
            assert!(m.energy < 1e-12, "{id} energy {}", m.energy);
            assert!(m.max_omega_dot < 1e-6, "{id} max ω̇ {}", m.max_omega_dot);
            assert!(m.max_angle_to_reference < 1e-9, "{id} off the slerp");
        }
        // the slerp's measured class is C² here: nothing jumps on one circle at one speed
        assert_eq!(metrics(&r, "slerp").class, Continuity::C2);
    }
}

#[test]
fn slerp_energy_is_the_sum_of_its_squared_jumps() {
    // Two arcs at right angles, θ each, uniform times: ω jumps from θ e1 to θ e2.
    let t = 0.6;
    let keys = [
        DQuat::IDENTITY,
        exp_pure(DVec3::X * t),
        mul(exp_pure(DVec3::X * t), exp_pure(DVec3::Y * t)),
    ];
    let r = arena(&keys, &Times::Uniform, &[MethodSpec::Slerp]);
    let m = &r.methods[0].metrics;
    assert!((m.energy - 2.0 * t * t).abs() < 1e-12, "{}", m.energy);
    assert!((m.turning - 2.0 * t).abs() < 1e-12);
    let j = &m.joints[0];
    assert!((j.tangent_angle - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    assert!((j.omega_jump - t * std::f64::consts::SQRT_2).abs() < 1e-12);
}

#[test]
fn metrics_agree_with_dense_sample_integration() {
    for seed in 0..2 {
        let keys = walk(seed, 5);
        let r = run(
            &keys,
            &Times::Chordal,
            Alignment::AsGiven,
            &all_methods(5),
            10_001,
            None,
        )
        .unwrap();
        let ts = &r.ts;
        for m in &r.methods {
            // turning = the length on S³ of the sampled polygon
            // (the chords cut O(h²) off, and each corner of a C⁰ method O(h), h the step)
            let len: f64 = m
                .samples
                .q
                .windows(2)
                .map(|w| angle_between(w[0], w[1]))
                .sum();
            let corners = m
                .metrics
                .joints
                .iter()
                .filter(|j| j.class < Continuity::G1)
                .count() as f64;
            let h = ts[1] - ts[0];
            assert!(
                (m.metrics.turning - len).abs() < 1e-7 * len + corners * h * m.metrics.max_omega,
                "{} turning {} vs {len}",
                m.curve.id(),
                m.metrics.turning
            );
            // energy interior, turning and spread by the trapezoid rule inside each piece
            // (its one-sided values at the breaks), 2000 panels a piece
            let c = m.curve.as_ref();
            let br = c.breaks();
            let (mut e, mut w1, mut w2) = (0.0, 0.0, 0.0);
            for k in 0..br.len() - 1 {
                let p = 2000;
                let dt = (br[k + 1] - br[k]) / p as f64;
                for i in 0..=p {
                    let t = br[k] + dt * i as f64;
                    let wt = if i == 0 || i == p { 0.5 * dt } else { dt };
                    let w = c.piece_omega(k, t).unwrap().length();
                    let a = c.piece_omega_dot(k, t).unwrap().length();
                    e += wt * a * a;
                    w1 += wt * w;
                    w2 += wt * w * w;
                }
            }
            let x = &m.metrics;
            let id = c.id();
            assert!(
                (x.energy_interior - e).abs() < 1e-5 * (1.0 + e),
                "{id} energy {} vs {e}",
                x.energy_interior
            );
            assert!(
                (x.turning - w1).abs() < 2e-6 * w1,
                "{id} turning {} vs {w1}",
                x.turning
            );
            let span = br[br.len() - 1] - br[0];
            let spread = (w2 / span - (w1 / span).powi(2)).max(0.0).sqrt();
            assert!(
                (x.spread - spread).abs() < 1e-5 * (1.0 + spread),
                "{id} spread {} vs {spread}",
                x.spread
            );
            // max |ω| is at least every sample's, and beyond them by at most h max|ω̇|
            let smax = m.samples.omega.iter().copied().fold(0.0, f64::max);
            let h = ts[1] - ts[0];
            assert!(x.max_omega >= smax && x.max_omega <= smax + h * x.max_omega_dot + 1e-12);
        }
    }
}

#[test]
fn the_hemisphere_switch_flips_each_keyframe_to_its_predecessor() {
    let mut keys = walk(3, 5);
    keys[2] = -keys[2];
    keys[3] = -keys[3] * 2.0; // and not unit
    let given = Track::new(&keys, &Times::Uniform, Alignment::AsGiven).unwrap();
    let aligned = Track::new(&keys, &Times::Uniform, Alignment::Predecessor).unwrap();
    assert!(given.keys()[1].dot(given.keys()[2]) < 0.0);
    for i in 1..5 {
        assert!(aligned.keys()[i].dot(aligned.keys()[i - 1]) >= 0.0);
        // the same rotation: ±
        let (a, g) = (aligned.keys()[i], given.keys()[i]);
        assert!((a - g).length() < 1e-15 || (a + g).length() < 1e-15);
    }
    assert_eq!(aligned.keys()[2], -given.keys()[2]);
    let ms = [MethodSpec::Slerp];
    let turn = |al| {
        run(&keys, &Times::Uniform, al, &ms, 100, None)
            .unwrap()
            .methods[0]
            .metrics
            .turning
    };
    let (long, short) = (turn(Alignment::AsGiven), turn(Alignment::Predecessor));
    assert!(long > short + 1.0, "{long} vs {short}");
}

#[test]
fn given_times_are_the_keyframe_times_and_the_cumulative_curve_takes_four_keys() {
    let keys = walk(1, 4);
    let t = vec![-1.0, 0.5, 0.75, 4.0];
    let r = arena(&keys, &Times::Given(t.clone()), &all_methods(4));
    assert_eq!(r.track.times(), &t[..]);
    for m in &r.methods {
        let c = m.curve.as_ref();
        assert_eq!(c.domain(), (-1.0, 4.0));
        if c.interpolates() {
            assert!((c.point(0.75).unwrap() - r.track.keys()[2]).length() < 1e-12);
        }
    }
    let cum = r
        .methods
        .iter()
        .find(|m| m.curve.id() == "cumulative")
        .unwrap();
    assert!(!cum.metrics.interpolates && cum.metrics.joints.is_empty());
    assert!((cum.curve.point(-1.0).unwrap() - r.track.keys()[0]).length() < 1e-12);
    assert!((cum.curve.point(4.0).unwrap() - r.track.keys()[3]).length() < 1e-12);
    let five = walk(1, 5);
    let e = run(
        &five,
        &Times::Uniform,
        Alignment::AsGiven,
        &[MethodSpec::Cumulative {
            lambda: 0.0,
            mu: 0.0,
        }],
        10,
        None,
    );
    assert!(matches!(
        e,
        Err(CurveError::WrongLength {
            expected: 4,
            given: 5,
            ..
        })
    ));
}

#[test]
fn bad_input_gives_typed_errors() {
    let keys = walk(2, 4);
    let ms = [MethodSpec::CatmullRom];
    let go = |k: &[DQuat], t: &Times, ms: &[MethodSpec], n: usize| {
        run(k, t, Alignment::AsGiven, ms, n, None)
            .err()
            .map(|e| e.code())
    };
    assert_eq!(
        go(&keys[..1], &Times::Uniform, &ms, 10),
        Some("count-out-of-range")
    );
    assert_eq!(
        go(&[], &Times::Uniform, &ms, 10),
        Some("count-out-of-range")
    );
    let mut bad = keys.clone();
    bad[1].x = f64::NAN;
    assert_eq!(go(&bad, &Times::Uniform, &ms, 10), Some("not-finite"));
    bad[1] = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);
    assert_eq!(go(&bad, &Times::Uniform, &ms, 10), Some("zero-norm"));
    bad[1] = -keys[0];
    assert_eq!(go(&bad, &Times::Uniform, &ms, 10), Some("antipodal"));
    assert_eq!(
        go(&keys, &Times::Given(vec![0.0, 1.0, 1.0, 2.0]), &ms, 10),
        Some("not-positive")
    );
    assert_eq!(
        go(&keys, &Times::Given(vec![0.0, 2.0, 1.0, 3.0]), &ms, 10),
        Some("not-positive")
    );
    assert_eq!(
        go(
            &keys,
            &Times::Given(vec![0.0, 1.0, f64::INFINITY, 3.0]),
            &ms,
            10
        ),
        Some("not-finite")
    );
    assert_eq!(
        go(&keys, &Times::Given(vec![0.0, 1.0]), &ms, 10),
        Some("wrong-length")
    );
    let dup = [keys[0], keys[0], keys[1]];
    assert_eq!(go(&dup, &Times::Chordal, &ms, 10), Some("not-positive"));
    assert!(
        go(&dup, &Times::Uniform, &ms, 10).is_none(),
        "equal keys at uniform times are fine"
    );
    assert_eq!(
        go(&keys, &Times::Uniform, &ms, 1),
        Some("count-out-of-range")
    );
    assert_eq!(
        go(&keys, &Times::Uniform, &[], 10),
        Some("count-out-of-range")
    );
    let kb = MethodSpec::KochanekBartels {
        tension: 2.0,
        continuity: 0.0,
        bias: f64::NAN,
    };
    assert_eq!(
        go(&keys, &Times::Uniform, &[kb], 10),
        Some("param-out-of-range")
    );
    let sp = MethodSpec::ShapeSpline {
        lambdas: [f64::NAN, 0.0, 0.0],
        s: 1.0,
    };
    assert_eq!(
        go(&keys, &Times::Uniform, &[sp], 10),
        Some("param-out-of-range")
    );
    let e = run(&keys, &Times::Uniform, Alignment::AsGiven, &ms, 10, Some(1))
        .err()
        .unwrap();
    assert_eq!(e.code(), "count-out-of-range");
    assert_eq!(
        MethodSpec::from_id("hermite", &[]).unwrap_err().code(),
        "unknown-family"
    );
    assert_eq!(
        MethodSpec::from_id("squad", &[1.0]).unwrap_err().code(),
        "wrong-length"
    );
    assert_eq!(
        Times::from_id("arc", &[]).unwrap_err().code(),
        "unknown-family"
    );
    assert_eq!(
        Alignment::from_id("flip").unwrap_err().code(),
        "unknown-family"
    );
}

#[test]
fn the_flat_form_lays_out_what_the_run_computes() {
    let keys = walk(4, 5);
    let flat_keys: Vec<f64> = keys
        .iter()
        .flat_map(|q| crate::sphere::quat::to_wxyz(*q))
        .collect();
    let out = flat::arena(
        &flat_keys,
        "centripetal",
        &[],
        "predecessor",
        "slerp, kochanek-bartels,shape-spline",
        &[0.1, 0.2, 0.3, 0.0, 0.0, 0.0, 1.0],
        50,
        0,
    )
    .unwrap();
    assert_eq!(&out[..3], &[5.0, 3.0, 50.0]);
    let r = run(
        &keys,
        &Times::Centripetal,
        Alignment::Predecessor,
        &flat::methods_of(
            "slerp,kochanek-bartels,shape-spline",
            &[0.1, 0.2, 0.3, 0.0, 0.0, 0.0, 1.0],
        )
        .unwrap(),
        50,
        Some(0),
    )
    .unwrap();
    for (a, b) in out[3..8].iter().zip(r.track.times()) {
        assert!((a - b).abs() < 1e-14);
    }
    let mut at = 3 + 5 + 20 + 50;
    for m in &r.methods {
        assert_eq!(out[at + 1], f64::from(m.metrics.class.code()));
        assert!((out[at + 7] - m.metrics.turning).abs() < 1e-12);
        let j = m.metrics.joints.len();
        assert_eq!(out[at + 10], j as f64);
        at += flat::ROW_HEAD + flat::JOINT_VALUES * j;
        assert!((out[at] - m.samples.q[0].w).abs() < 1e-14);
        at += 6 * 50;
    }
    assert_eq!(at, out.len());
    assert_eq!(
        flat::arena(
            &flat_keys,
            "uniform",
            &[],
            "given",
            "slerp,squad",
            &[1.0],
            10,
            -1
        )
        .unwrap_err()
        .code(),
        "wrong-length"
    );
    assert_eq!(
        flat::arena(
            &flat_keys[..7],
            "uniform",
            &[],
            "given",
            "slerp",
            &[],
            10,
            -1
        )
        .unwrap_err()
        .code(),
        "wrong-length"
    );
    assert_eq!(
        flat::arena(&flat_keys, "uniform", &[], "given", "", &[], 10, -1)
            .unwrap_err()
            .code(),
        "count-out-of-range"
    );
    let _ = pure;
}
