//! Tests of the batch evaluators against the one-t-at-a-time path (`S3Curve`).
use super::*;
use crate::sphere::quat::{from_wxyz, mul};
use crate::sphere::spline::MAX_DATA_POINTS;
use crate::sphere::SphereCurve;
use glam::DQuat;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A random walk of `n` unit quaternions with steps of `step` rad, flat wxyz.
    fn walk(&mut self, n: usize, step: f64) -> Vec<f64> {
        let mut q = DQuat::from_xyzw(self.next(), self.next(), self.next(), 1.0).normalize();
        let mut out = Vec::new();
        for _ in 0..n {
            out.extend_from_slice(&crate::sphere::quat::to_wxyz(q));
            let axis = glam::DVec3::new(self.next() - 0.5, self.next() - 0.5, self.next() - 0.5)
                .normalize();
            let half = 0.5 * step;
            let r = from_wxyz([half.cos(), 0.0, 0.0, 0.0])
                + DQuat::from_vec4((axis * half.sin()).extend(0.0));
            q = mul(q, r).normalize();
        }
        out
    }
    fn sorted(&mut self, n: usize, end: f64) -> Vec<f64> {
        let mut v: Vec<f64> = (0..n).map(|_| end * self.next()).collect();
        v.sort_by(f64::total_cmp);
        v
    }
}

fn reference(c: &S3Curve, ts: &[f64], order: u32) -> Vec<f64> {
    ts.iter()
        .flat_map(|&t| {
            let q = match order {
                0 => c.point(t).unwrap(),
                1 => c.derivative(t).unwrap(),
                _ => c.second_derivative(t).unwrap(),
            };
            crate::sphere::quat::to_wxyz(q)
        })
        .collect()
}

fn worst(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn batch(c: &S3Curve, ts: &[f64], order: u32) -> Vec<f64> {
    let mut out = vec![0.0; 4 * ts.len()];
    c.values_at(ts, order, &mut out).unwrap();
    out
}

fn check(c: &S3Curve, ts: &[f64], what: &str) {
    let q = batch(c, ts, 0);
    let e = worst(&q, &reference(c, ts, 0));
    assert!(e < 1e-13, "{what}: points {e:e}");
    for p in q.chunks_exact(4) {
        let n = p.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((n - 1.0).abs() < 1e-14, "{what}: norm {n}");
    }
    let d = batch(c, ts, 1);
    let scale = 1.0 + d.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    assert!(
        worst(&d, &reference(c, ts, 1)) < 1e-13 * scale,
        "{what}: derivatives"
    );
}

#[test]
fn algorithm_1_of_every_degree_matches_the_general_path() {
    let mut r = Rng(0x2545_f491_4f6c_dd1d);
    for n in 1..=10 {
        for _ in 0..8 {
            let pts = r.walk(n + 1, 0.5);
            let params: Vec<f64> = (0..n).map(|_| -2.0 + 2.5 * r.next()).collect();
            let c = S3Curve::from_flat("bezier", &pts, &params, 1.0).unwrap();
            // Sorted, unsorted, the ends, odd counts and extrapolation beyond [0, 1].
            let mut ts = r.sorted(37 + n, 1.0);
            ts.extend([0.0, 1.0, 0.5, -0.25, 1.5, 0.999_999_999]);
            ts.extend((0..9).map(|_| r.next()));
            check(&c, &ts, &format!("degree {n}"));
        }
    }
}

#[test]
fn the_spline_matches_the_general_path_sorted_or_not() {
    let mut r = Rng(0x9e37_79b9_7f4a_7c15);
    for (keys, s) in [(2, 1.0), (5, 1.0 / 3.0), (64, 1.0), (64, 2.0)] {
        let pts = r.walk(keys, 0.5);
        let params: Vec<f64> = (0..3 * (keys - 1)).map(|_| -2.0 + 2.5 * r.next()).collect();
        let c = S3Curve::from_flat("spline", &pts, &params, s).unwrap();
        let end = c.domain().1;
        let mut ts = r.sorted(1000, end);
        check(&c, &ts, &format!("{keys} keys, sorted"));
        // The knots themselves, beyond the domain (clamped), and an unsorted order.
        let S3Curve::Spline(sp) = &c else {
            unreachable!()
        };
        ts = sp.knots().to_vec();
        ts.extend([-1.0, end + 1.0, end, 0.0]);
        ts.extend((0..200).map(|_| end * r.next()));
        check(&c, &ts, &format!("{keys} keys, unsorted"));
    }
    // Repeated data points: zero-span segments are skipped as by `locate`.
    let mut pts = r.walk(4, 0.5);
    let p1: Vec<f64> = pts[4..8].to_vec();
    pts.splice(8..8, p1);
    let c = S3Curve::from_flat("spline", &pts, &[0.0; 12], 1.0).unwrap();
    let end = c.domain().1;
    let ts: Vec<f64> = (0..=100).map(|i| end * i as f64 / 100.0).collect();
    check(&c, &ts, "repeated point");
}

#[test]
fn the_cumulative_curve_matches_the_general_path_with_its_second_derivative() {
    let mut r = Rng(0x1234_5678_9abc_def0);
    let pts = r.walk(4, 0.5);
    let c = S3Curve::from_flat("cumulative", &pts, &[0.5, -1.5], 1.0).unwrap();
    let ts = r.sorted(300, 1.0);
    check(&c, &ts, "cumulative");
    let dd = batch(&c, &ts, 2);
    assert!(worst(&dd, &reference(&c, &ts, 2)) < 1e-13);
}

#[test]
fn derivatives_match_central_differences() {
    let mut r = Rng(0xdead_beef_cafe_f00d);
    for kind in ["bezier", "spline", "cumulative"] {
        let (pts, params) = match kind {
            "bezier" => (r.walk(7, 0.5), vec![0.3, -1.0, 0.5, 0.0, -0.5, 0.2]),
            "spline" => (r.walk(6, 0.5), vec![0.25; 15]),
            _ => (r.walk(4, 0.5), vec![0.5, -1.0]),
        };
        let c = S3Curve::from_flat(kind, &pts, &params, 1.0).unwrap();
        let end = c.domain().1;
        let h = 1e-6 * end;
        // Interior t away from the spline's knots (one-sided there).
        let ts: Vec<f64> = (1..20).map(|i| end * (i as f64 + 0.37) / 21.0).collect();
        let plus: Vec<f64> = ts.iter().map(|t| t + h).collect();
        let minus: Vec<f64> = ts.iter().map(|t| t - h).collect();
        let (d, p, m) = (batch(&c, &ts, 1), batch(&c, &plus, 0), batch(&c, &minus, 0));
        for i in 0..d.len() {
            let fd = (p[i] - m[i]) / (2.0 * h);
            assert!(
                (fd - d[i]).abs() < 1e-6 * (1.0 + d[i].abs()),
                "{kind} {i}: {fd} vs {}",
                d[i]
            );
        }
    }
}

#[test]
fn the_copying_call_and_the_zero_copy_batch_agree_and_report_bad_input() {
    let mut r = Rng(0x0bad_cafe_1234_5678);
    let pts = r.walk(64, 0.5);
    let params = vec![0.1; 3 * 63];
    let c = S3Curve::from_flat("spline", &pts, &params, 1.0).unwrap();
    let ts = r.sorted(500, c.domain().1);
    let mut b: Batch<S3Curve> = Batch::new(vec![0.0; 4 * MAX_DATA_POINTS], 3 * MAX_DATA_POINTS);
    assert!(b.evaluate_s3(0, 0).is_err(), "no curve yet");
    b.points[..pts.len()].copy_from_slice(&pts);
    b.params[..params.len()].copy_from_slice(&params);
    b.set_s3("spline", 64, 189, 1.0).unwrap();
    b.reserve_ts(ts.len());
    b.ts[..ts.len()].copy_from_slice(&ts);
    for order in [0, 1] {
        assert_eq!(b.evaluate_s3(order, ts.len()).unwrap(), 4 * ts.len());
        assert!(worst(&b.out[..4 * ts.len()], &reference(&c, &ts, order)) < 1e-13);
    }
    let ptr = b.out.as_ptr();
    b.evaluate_s3(0, 100).unwrap();
    assert_eq!(b.out.as_ptr(), ptr, "a smaller request reuses the buffer");
    // Typed errors.
    let code = |b: &mut Batch<S3Curve>, order, n| b.evaluate_s3(order, n).unwrap_err().code();
    assert_eq!(code(&mut b, 2, 10), "count-out-of-range");
    assert_eq!(code(&mut b, 0, ts.len() + 1), "wrong-length");
    b.ts[3] = f64::NAN;
    assert_eq!(code(&mut b, 0, 10), "not-finite");
    b.ts[3] = 1e9;
    assert_eq!(code(&mut b, 0, 10), "param-out-of-range");
    assert_eq!(
        b.set_s3("bezier", 12, 11, 1.0).unwrap_err().code(),
        "point-count"
    );
    assert!(b.set_s3("nope", 4, 3, 1.0).is_err());
    b.params[0] = 99.0;
    assert_eq!(
        b.set_s3("spline", 64, 189, 1.0).unwrap_err().code(),
        "param-out-of-range"
    );
    assert!(b.evaluate_s3(0, 1).is_err(), "a refused curve is not kept");
    b.params[0] = 0.0;
    assert_eq!(
        b.set_s3("spline", 64, 188, 1.0).unwrap_err().code(),
        "wrong-length"
    );
    assert!(b
        .set_s3("spline", 64, 3 * MAX_DATA_POINTS + 1, 1.0)
        .is_err());
    b.points[4..8].copy_from_slice(&[0.0; 4]);
    assert_eq!(
        b.set_s3("spline", 64, 189, 1.0).unwrap_err().code(),
        "zero-norm"
    );
    let bez = S3Curve::from_flat("bezier", &pts[..16], &[0.0; 3], 1.0).unwrap();
    let mut out = [0.0; 4];
    assert!(bez.values_at(&[0.5], 2, &mut out).is_err());
}
