//! TEMPORARY: the evaluators before the shared form, to measure old/new differences and speed.
#![allow(dead_code, missing_docs, clippy::all)]
pub use super::{bernstein, Basis, MAX_FUNCTIONS};
pub mod gen_bernstein;
pub mod lambda_mu;
pub mod liu_tan;
pub mod wu;
pub mod wu_xia;
pub mod xu_wang;

#[cfg(test)]
mod compare {
    use crate::basis as new;
    use crate::basis::Basis;
    use proptest::prelude::*;
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    use std::cell::RefCell;

    fn diff(a: &dyn Basis, b: &dyn Basis, t: f64, order: usize) -> (f64, f64) {
        let (x, y) = (a.eval_array(t, order), b.eval_array(t, order));
        let scale = x.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        let d = x
            .iter()
            .zip(&y)
            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
        (d / scale, d)
    }

    #[test]
    fn old_and_new_agree() {
        let worst = RefCell::new(std::collections::BTreeMap::<String, (f64, f64)>::new());
        let rec = |name: &str, order: usize, r: (f64, f64)| {
            let mut w = worst.borrow_mut();
            let e = w
                .entry(format!("{name} order {order}"))
                .or_insert((0.0, 0.0));
            e.0 = e.0.max(r.0);
            e.1 = e.1.max(r.1);
        };
        let mut runner = TestRunner::default();
        let strat = (
            -20.0..20.0f64,
            -20.0..20.0f64,
            0.0..=1.0f64,
            1usize..=10,
            prop::collection::vec(-12.0..12.0f64, 10),
        );
        for _ in 0..20000 {
            let (l, m, t, n, ps) = strat.new_tree(&mut runner).unwrap().current();
            for order in 0..=2 {
                rec(
                    "lambda_mu",
                    order,
                    diff(
                        &super::lambda_mu::LambdaMu::new(l, m),
                        &new::LambdaMu::new(l, m),
                        t,
                        order,
                    ),
                );
                rec(
                    "gen_bernstein",
                    order,
                    diff(
                        &super::gen_bernstein::GenBernstein::new(n, &ps),
                        &new::GenBernstein::new(n, &ps),
                        t,
                        order,
                    ),
                );
                rec(
                    "wu_b",
                    order,
                    diff(&super::wu::WuB::new(l), &new::WuB::new(l), t, order),
                );
                rec(
                    "wu_u",
                    order,
                    diff(&super::wu::WuU::new(l), &new::WuU::new(l), t, order),
                );
                rec(
                    "wu_xia",
                    order,
                    diff(
                        &super::wu_xia::WuXia::from_params(n, &ps),
                        &new::WuXia::from_params(n, &ps),
                        t,
                        order,
                    ),
                );
                rec(
                    "liu_tan_cubic",
                    order,
                    diff(
                        &super::liu_tan::LiuTanCubic::new(l),
                        &new::LiuTanCubic::new(l),
                        t,
                        order,
                    ),
                );
                rec(
                    "liu_tan_quartic",
                    order,
                    diff(
                        &super::liu_tan::LiuTanQuartic::new(l),
                        &new::LiuTanQuartic::new(l),
                        t,
                        order,
                    ),
                );
                rec(
                    "xu_wang_cubic",
                    order,
                    diff(
                        &super::xu_wang::XuWangCubic::new(l),
                        &new::XuWangCubic::new(l),
                        t,
                        order,
                    ),
                );
                rec(
                    "xu_wang_quartic",
                    order,
                    diff(
                        &super::xu_wang::XuWangQuartic::new(l),
                        &new::XuWangQuartic::new(l),
                        t,
                        order,
                    ),
                );
            }
        }
        for (k, (r, a)) in worst.borrow().iter() {
            println!("DIFF {k}: relative {r:.3e} absolute {a:.3e}");
        }
    }

    fn time(name: &str, b: &dyn Fn(f64, usize, &mut [f64])) {
        let mut out = [0.0; 11];
        let mut acc = 0.0;
        for order in 0..=2 {
            let start = std::time::Instant::now();
            let n = 2_000_000;
            for k in 0..n {
                let t = k as f64 / n as f64;
                b(std::hint::black_box(t), order, &mut out);
                acc += out[1];
            }
            let ns = start.elapsed().as_nanos() as f64 / n as f64;
            println!("TIME {name} order {order}: {ns:.2} ns/eval");
        }
        std::hint::black_box(acc);
    }

    #[test]
    #[ignore]
    fn speed() {
        let (ol, nl) = (
            super::lambda_mu::LambdaMu::new(0.5, -1.0),
            new::LambdaMu::new(0.5, -1.0),
        );
        time("old lambda_mu", &|t, o, out| ol.eval(t, o, out));
        time("new lambda_mu", &|t, o, out| nl.eval(t, o, out));
        let (ol, nl) = (
            new::FamilyBasis::LambdaMu(nl),
            new::FamilyBasis::LambdaMu(nl),
        );
        let _ = ol;
        time("new lambda_mu via FamilyBasis", &|t, o, out| {
            nl.eval(t, o, out)
        });
        let (ox, nx) = (
            super::xu_wang::XuWangCubic::new(0.5),
            new::XuWangCubic::new(0.5),
        );
        time("old xu_wang_cubic", &|t, o, out| ox.eval(t, o, out));
        time("new xu_wang_cubic", &|t, o, out| nx.eval(t, o, out));
        let ps = [0.5, -1.0, 0.2, 0.1, 0.3, -0.2];
        let (og, ng) = (
            super::gen_bernstein::GenBernstein::new(6, &ps),
            new::GenBernstein::new(6, &ps),
        );
        time("old gen_bernstein n=6", &|t, o, out| og.eval(t, o, out));
        time("new gen_bernstein n=6", &|t, o, out| ng.eval(t, o, out));
    }
}
