//! The classical Bernstein polynomials B_{k,N}(t) = C(N,k) tᵏ (1−t)ᴺ⁻ᵏ and their derivatives,
//! evaluated in factored form (never expanded into the power basis: see MATH.md,
//! "Conventions").

/// Binomial coefficient C(n, k) as f64 (exact for the degrees used here), 0 outside 0..=n.
pub fn binomial(n: usize, k: i64) -> f64 {
    if k < 0 || k as usize > n {
        return 0.0;
    }
    let k = (k as usize).min(n - k as usize);
    let mut c = 1.0;
    for j in 0..k {
        c = c * (n - j) as f64 / (j + 1) as f64;
    }
    c.round()
}

/// B_{k,N}(t) = C(N,k) tᵏ (1−t)ᴺ⁻ᵏ, and 0 for k outside 0..=N.
pub fn bernstein(n: usize, k: i64, t: f64) -> f64 {
    if k < 0 || k as usize > n {
        return 0.0;
    }
    let k = k as usize;
    binomial(n, k as i64) * t.powi(k as i32) * (1.0 - t).powi((n - k) as i32)
}

/// The `order`-th derivative (0, 1 or 2) of B_{k,N} at t, by
/// B′_{k,N} = N (B_{k−1,N−1} − B_{k,N−1}) applied `order` times.
pub fn bernstein_derivative(n: usize, k: i64, t: f64, order: usize) -> f64 {
    let nf = n as f64;
    match order {
        0 => bernstein(n, k, t),
        1 if n >= 1 => nf * (bernstein(n - 1, k - 1, t) - bernstein(n - 1, k, t)),
        2 if n >= 2 => {
            nf * (nf - 1.0)
                * (bernstein(n - 2, k - 2, t) - 2.0 * bernstein(n - 2, k - 1, t)
                    + bernstein(n - 2, k, t))
        }
        _ => 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binomials() {
        assert_eq!(binomial(10, 5), 252.0);
        assert_eq!(binomial(4, 0), 1.0);
        assert_eq!(binomial(4, 5), 0.0);
        assert_eq!(binomial(4, -1), 0.0);
    }

    #[test]
    fn partition_of_unity_and_derivative_sum() {
        for n in 1..=11 {
            for i in 0..=20 {
                let t = i as f64 / 20.0;
                let s: f64 = (0..=n as i64).map(|k| bernstein(n, k, t)).sum();
                assert!((s - 1.0).abs() < 1e-13);
                for order in 1..=2 {
                    let d: f64 = (0..=n as i64)
                        .map(|k| bernstein_derivative(n, k, t, order))
                        .sum();
                    assert!(d.abs() < 1e-9, "n={n} order={order} sum={d}");
                }
            }
        }
    }
}
