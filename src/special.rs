//! Digamma, polygamma and divided differences of digamma for real x > 0.
//!
//! Method (Abramowitz & Stegun 1964, ch. 6, "A&S" below): the recurrence
//! shifts the argument up to `ASYMPTOTIC_FROM` (16) or beyond, where the
//! asymptotic series with Bernoulli numbers B_2 … B_16 (A&S table 23.2)
//! takes over, good to 2e-17 relative for the orders used here, so the
//! results are good to a few ulps (ψ itself to ~1e-15 absolute: its value
//! is a difference of the recurrence terms and the asymptotic value).
//!
//! The divided differences are what the lifting-line series need: with the
//! series A&S 6.3.16, ψ(1 + z) = −γ + Σ_{k≥1} z/(k(k + z)),
//!
//! - Σ_{k≥0} 1/((k + x)(k + y)) = ψ[x, y] = (ψ(x) − ψ(y))/(x − y),
//! - Σ_{k≥0} 1/((k + x)(k + y)²) = −ψ[x, y, y],
//! - Σ_{k≥0} 1/((k + x)²(k + y)²) = ψ[x, x, y, y],
//!
//! (divided differences with repeated nodes, which become derivatives when
//! x = y: ψ'(y), −ψ''(y)/2, ψ'''(y)/6). Formed from ψ values they would lose
//! every digit as x → y; here they are summed term by term to the
//! asymptotic range and the divided differences of the asymptotic series are
//! taken analytically, the logarithm through log1p or its Taylor series, so
//! the accuracy is the same for every x, y > 0, equal or not.
//!
//! Every argument is dimensionless [-]; f64 only, no state.

/// The recurrence shifts every argument to at least this value before the
/// asymptotic series. There the first omitted term of A&S 6.4.11, relative
/// to the leading one, is B_18·(n + 17)!/(18!·(n − 1)!·z^18) < 2e-17 for
/// n ≤ 4 (and for the divided differences of the same orders) [-].
const ASYMPTOTIC_FROM: f64 = 16.0;
/// Highest polygamma order provided.
pub const POLYGAMMA_MAX_ORDER: u32 = 4;

/// Bernoulli numbers B_2, B_4, …, B_16 (A&S table 23.2) [-].
const BERNOULLI: [f64; 8] = [
    1.0 / 6.0,
    -1.0 / 30.0,
    1.0 / 42.0,
    -1.0 / 30.0,
    5.0 / 66.0,
    -691.0 / 2730.0,
    7.0 / 6.0,
    -3617.0 / 510.0,
];

/// Digamma ψ(x) = Γ'(x)/Γ(x) for x > 0 [-]: the recurrence A&S 6.3.5,
/// ψ(x + 1) = ψ(x) + 1/x, then the asymptotic series A&S 6.3.18,
/// ψ(z) ~ ln z − 1/(2z) − Σ_{k≥1} B_2k/(2k·z^2k).
pub fn digamma(x: f64) -> f64 {
    debug_assert!(x > 0.0, "digamma: x = {x}");
    let mut z = x;
    let mut shift = 0.0;
    while z < ASYMPTOTIC_FROM {
        shift += 1.0 / z;
        z += 1.0;
    }
    let w = 1.0 / (z * z);
    let mut tail = 0.0;
    for (k, b) in BERNOULLI.iter().enumerate().rev() {
        tail = tail * w + b / (2 * k + 2) as f64;
    }
    z.ln() - 0.5 / z - tail * w - shift
}

/// Polygamma ψ⁽ⁿ⁾(x), the n-th derivative of ψ, for 1 ≤ n ≤ 4 and x > 0
/// [-]: the recurrence A&S 6.4.6, ψ⁽ⁿ⁾(x + 1) = ψ⁽ⁿ⁾(x) + (−1)ⁿ n!/x^(n+1),
/// then the asymptotic series A&S 6.4.11,
/// ψ⁽ⁿ⁾(z) ~ (−1)^(n+1) [(n − 1)!/zⁿ + n!/(2z^(n+1))
/// + Σ_{k≥1} B_2k (2k + n − 1)!/((2k)! z^(2k+n))].
pub fn polygamma(n: u32, x: f64) -> f64 {
    assert!(
        (1..=POLYGAMMA_MAX_ORDER).contains(&n),
        "polygamma: order {n} outside 1..={POLYGAMMA_MAX_ORDER}"
    );
    debug_assert!(x > 0.0, "polygamma: x = {x}");
    let ni = n as i32;
    let n_fact: f64 = (1..=n).map(f64::from).product();
    let mut z = x;
    // Σ 1/(x + k)^(n+1) over the shifts, times n! below.
    let mut shift = 0.0;
    while z < ASYMPTOTIC_FROM {
        shift += z.powi(-(ni + 1));
        z += 1.0;
    }
    let w = 1.0 / (z * z);
    // Σ_k B_2k (2k + n − 1)!/((2k)! (n − 1)!) w^k, by Horner in w; the
    // ratio (2k + n − 1)!/(2k)! is a product of n − 1 factors.
    let mut tail = 0.0;
    for (j, b) in BERNOULLI.iter().enumerate().rev() {
        let two_k = 2 * j as u32 + 2;
        let rising: f64 = (two_k + 1..two_k + n).map(f64::from).product();
        tail = (tail + b * rising / n_fact * n as f64) * w;
    }
    // (n − 1)!/zⁿ [1 + n/(2z) + tail], with n!/(n − 1)! = n.
    let lead = n_fact / n as f64 * z.powi(-ni) * (1.0 + 0.5 * n as f64 / z + tail);
    let sign = if n % 2 == 1 { 1.0 } else { -1.0 };
    sign * (lead + n_fact * shift)
}

/// Trigamma ψ'(x) for x > 0 [-].
pub fn trigamma(x: f64) -> f64 {
    polygamma(1, x)
}

/// The three sums of the two-point divided differences of ψ at x and y,
/// Σ_{k≥0} 1/((k + x)^a (k + y)^b) for (a, b) = (1, 1), (1, 2), (2, 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairSums {
    /// Σ 1/((k + x)(k + y)) = ψ[x, y] [-].
    pub xy: f64,
    /// Σ 1/((k + x)(k + y)²) = −ψ[x, y, y] [-].
    pub xyy: f64,
    /// Σ 1/((k + x)²(k + y)²) = ψ[x, x, y, y] [-].
    pub xxyy: f64,
}

/// [`PairSums`] for x, y > 0, any distance apart (x = y included).
///
/// The terms are summed until both arguments reach `ASYMPTOTIC_FROM` (16)
/// (A&S 6.3.5 in divided-difference form); the rest, ψ[x, y], −ψ[x, y, y]
/// and ψ[x, x, y, y] at the shifted arguments, comes from the asymptotic
/// series A&S 6.3.18 differenced term by term: with u = 1/x, v = 1/y,
/// e = (x − y)/y,
///
/// - ln[x, y] = v·log1p(e)/e, ln[x, y, y] = v²·(log1p(e) − e)/e²,
///   ln[x, x, y, y] = v³·(1/(1 + e) + 1 − 2 log1p(e)/e)/e²;
/// - for z^−m: z^−m[x, y] = −uv·h, z^−m[x, y, y] = uv²·h', and
///   z^−m[x, x, y, y] = −u²v²·h'' with h = Σ_{i+j=m−1} uⁱvʲ,
///   h' = Σ (j + 1)uⁱvʲ, h'' = Σ (i + 1)(j + 1)uⁱvʲ: all terms of one sign.
pub fn pair_sums(x: f64, y: f64) -> PairSums {
    debug_assert!(x > 0.0 && y > 0.0, "pair_sums: x = {x}, y = {y}");
    let (mut x, mut y) = (x, y);
    let mut head = PairSums {
        xy: 0.0,
        xyy: 0.0,
        xxyy: 0.0,
    };
    while x.min(y) < ASYMPTOTIC_FROM {
        let (u, v) = (1.0 / x, 1.0 / y);
        let uv = u * v;
        head.xy += uv;
        head.xyy += uv * v;
        head.xxyy += uv * uv;
        x += 1.0;
        y += 1.0;
    }
    let (u, v) = (1.0 / x, 1.0 / y);
    let e = (x - y) * v;
    let (l1, l2, l4) = log_divided(e);
    // ψ[x,y], ψ[x,y,y], ψ[x,x,y,y] of ln z − 1/(2z): (1/z)[x,y] = −uv,
    // (1/z)[x,y,y] = uv², (1/z)[x,x,y,y] = −u²v².
    let uv = u * v;
    let mut d11 = l1 * v + 0.5 * uv;
    let mut d12 = l2 * v * v - 0.5 * uv * v;
    let mut d22 = l4 * v * v * v + 0.5 * uv * uv;
    // h_m, h'_m, h''_m for m = 1, 2, …, 16 by the recurrences
    // h_{m+1} = u·h_m + v^m, h'_{m+1} = v·h'_m + h_{m+1},
    // h''_{m+1} = u·(h''_m + h'_m) + (m + 1)·v^m.
    let (mut h, mut h1, mut h2) = (1.0, 1.0, 1.0);
    let mut v_m = v;
    for m in 1..=2 * BERNOULLI.len() {
        if m % 2 == 0 {
            let c = BERNOULLI[m / 2 - 1] / m as f64;
            // − c·(z^−m)[…] for each divided difference.
            d11 += c * uv * h;
            d12 -= c * uv * v * h1;
            d22 += c * uv * uv * h2;
        }
        let h_next = u * h + v_m;
        let h1_next = v * h1 + h_next;
        let h2_next = u * (h2 + h1) + (m + 1) as f64 * v_m;
        h = h_next;
        h1 = h1_next;
        h2 = h2_next;
        v_m *= v;
    }
    PairSums {
        xy: head.xy + d11,
        xyy: head.xyy - d12,
        xxyy: head.xxyy + d22,
    }
}

/// Σ_{k≥0} (−1)^k/((k + x)(k + y)) for x, y > 0 [-]: the divided difference
/// −β[x, y] of Nielsen's β(x) = Σ (−1)^k/(k + x) = ½[ψ((x + 1)/2) − ψ(x/2)]
/// (Gradshteyn & Ryzhik §8.37). Pairing the terms k = 2j and 2j + 1 gives
/// ¼[ψ[x/2, y/2] − ψ[(x + 1)/2, (y + 1)/2]], each from [`pair_sums`].
pub fn alternating_pair_sum(x: f64, y: f64) -> f64 {
    let even = pair_sums(0.5 * x, 0.5 * y).xy;
    let odd = pair_sums(0.5 * (x + 1.0), 0.5 * (y + 1.0)).xy;
    0.25 * (even - odd)
}

/// Below this |e| the divided differences of ln use their Taylor series:
/// there the direct forms would lose up to −log10(|e|) digits, while the
/// series (terms ~|e|^j) has converged to 1e-18 after [`LOG_SERIES_TERMS`].
const LOG_SERIES_FROM: f64 = 0.1;
/// Terms of the Taylor series of the divided differences of ln.
const LOG_SERIES_TERMS: usize = 18;

/// (L1, L2, L4)(e) with ln[x, y] = L1/y, ln[x, y, y] = L2/y² and
/// ln[x, x, y, y] = L4/y³ for x = y(1 + e), e > −1 [-]. The Taylor series
/// come from ln(1 + e) = Σ_{j≥1} (−1)^(j+1) e^j/j (A&S 4.1.24):
/// L2 = −Σ_{j≥0} (−e)^j/(j + 2), L4 = Σ_{j≥0} (−e)^j (j + 1)/(j + 3).
fn log_divided(e: f64) -> (f64, f64, f64) {
    let l1 = if e == 0.0 { 1.0 } else { e.ln_1p() / e };
    if e.abs() < LOG_SERIES_FROM {
        let (mut l2, mut l4) = (0.0, 0.0);
        for j in (0..LOG_SERIES_TERMS).rev() {
            let jf = j as f64;
            l2 = l2 * -e - 1.0 / (jf + 2.0);
            l4 = l4 * -e + (jf + 1.0) / (jf + 3.0);
        }
        (l1, l2, l4)
    } else {
        let e2 = e * e;
        (
            l1,
            (e.ln_1p() - e) / e2,
            (1.0 / (1.0 + e) + 1.0 - 2.0 * l1) / e2,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{LN_2, PI};

    /// Euler's constant γ [-].
    const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;
    /// ζ(5) [-].
    const ZETA5: f64 = 1.036_927_755_143_37;
    /// Apéry's constant ζ(3) [-].
    const ZETA3: f64 = 1.202_056_903_159_594_3;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    /// A&S 6.3.2–6.3.3 and 6.4.2, 6.4.4: ψ⁽ⁿ⁾(1) = (−1)^(n+1) n! ζ(n + 1),
    /// ψ⁽ⁿ⁾(½) = (2^(n+1) − 1)·ψ⁽ⁿ⁾(1).
    #[test]
    fn known_values() {
        let pi2 = PI * PI;
        let pi4 = pi2 * pi2;
        let cases = [
            (digamma(1.0), -EULER_GAMMA),
            (digamma(0.5), -EULER_GAMMA - 2.0 * LN_2),
            (trigamma(1.0), pi2 / 6.0),
            (trigamma(0.5), pi2 / 2.0),
            (polygamma(2, 1.0), -2.0 * ZETA3),
            (polygamma(2, 0.5), -14.0 * ZETA3),
            (polygamma(3, 1.0), pi4 / 15.0),
            (polygamma(3, 0.5), pi4),
            (polygamma(4, 1.0), -24.0 * ZETA5),
            // ψ'(3/2) = π²/2 − 4, the constant of the lifting-line series.
            (trigamma(1.5), pi2 / 2.0 - 4.0),
        ];
        // ψ is a difference of terms of order one, so good to ~1e-15
        // absolute; the polygamma functions to a few ulps.
        for (i, (got, want)) in cases.into_iter().enumerate() {
            let tol = if i < 2 { 1e-15 } else { 8e-16 * want.abs() };
            assert!((got - want).abs() < tol, "case {i}: {got} vs {want}");
        }
        // ψ has its zero at x0 = 1.4616321449683623 (A&S 6.3.19).
        assert!(digamma(1.461_632_144_968_362_3).abs() < 1e-15);
    }

    /// Recurrence A&S 6.4.6 across the switch to the asymptotic series, the
    /// reflection A&S 6.3.7 and the multiplication formulas A&S 6.3.8, 6.4.8.
    #[test]
    fn recurrence_reflection_duplication() {
        let xs = [
            0.01, 0.3, 0.5, 0.99, 1.7, 3.2, 8.9, 9.5, 9.999_999, 10.0, 14.5, 15.9, 16.0, 33.0,
            250.0, 1.0e4,
        ];
        for &x in &xs {
            // ψ(x + 1) − ψ(x) = 1/x, relative to the terms' size.
            let scale = digamma(x).abs().max(1.0 / x).max(1.0);
            assert!(
                (digamma(x + 1.0) - digamma(x) - 1.0 / x).abs() < 1e-15 * scale,
                "ψ recurrence at {x}"
            );
            let mut n_fact = 1.0;
            for n in 1..=POLYGAMMA_MAX_ORDER {
                n_fact *= n as f64;
                let step = if n % 2 == 0 { 1.0 } else { -1.0 } * n_fact / x.powi(n as i32 + 1);
                let (a, b) = (polygamma(n, x + 1.0), polygamma(n, x));
                assert!(
                    (a - b - step).abs() < 1.2e-15 * b.abs(),
                    "ψ^({n}) recurrence at {x}: {a} − {b} vs {step}"
                );
                // ψ⁽ⁿ⁾(2x) = 2^−(n+1) [ψ⁽ⁿ⁾(x) + ψ⁽ⁿ⁾(x + ½)].
                let dup = (polygamma(n, x) + polygamma(n, x + 0.5)) / 2f64.powi(n as i32 + 1);
                assert!(rel(polygamma(n, 2.0 * x), dup) < 6e-16, "ψ^({n})(2·{x})");
            }
            // ψ(2x) = ½ψ(x) + ½ψ(x + ½) + ln 2.
            let dup = 0.5 * (digamma(x) + digamma(x + 0.5)) + LN_2;
            assert!(
                (digamma(2.0 * x) - dup).abs() < 1e-15 * dup.abs().max(1.0),
                "ψ(2·{x})"
            );
        }
        // ψ(1 − x) − ψ(x) = π cot πx, each ψ good to ~1e-15 absolute.
        for x in [0.05, 0.2, 0.37, 0.5, 0.61, 0.9] {
            let d = digamma(1.0 - x) - digamma(x);
            let want = PI / (PI * x).tan();
            assert!(
                (d - want).abs() < 2e-15 * want.abs().max(digamma(x).abs()).max(1.0),
                "reflection {x}"
            );
        }
    }

    /// Brute force Σ_{k<K} term(k) plus the Euler–Maclaurin tail of
    /// C/(k + m)^s, s ≥ 2, fitted at k = K: with m the mean of the nodes the
    /// terms are C/(k + m)^s·(1 + O(k^−2)), so the tail is good to
    /// O(K^−(s+1)), about 1e-18 at K = 2^20.
    fn brute(term: impl Fn(f64) -> f64, s: i32, m: f64) -> f64 {
        let k_max = 1u32 << 20;
        let mut sum = 0.0;
        for k in (0..k_max).rev() {
            sum += term(k as f64);
        }
        let t = k_max as f64 + m;
        let c = term(k_max as f64) * t.powi(s);
        let sf = s as f64;
        sum + c * (t.powi(1 - s) / (sf - 1.0) + 0.5 * t.powi(-s) + sf / 12.0 * t.powi(-s - 1))
    }

    #[test]
    fn pair_sums_match_polygamma_at_coincident_nodes() {
        for y in [
            0.05, 0.3125, 0.75, 1.5, 2.0, 7.3, 9.99, 10.0, 12.0, 60.0, 1.0e3,
        ] {
            let p = pair_sums(y, y);
            assert!(rel(p.xy, trigamma(y)) < 5e-16, "ψ'({y})");
            assert!(rel(p.xyy, -polygamma(2, y) / 2.0) < 5e-16, "ψ''({y})");
            assert!(rel(p.xxyy, polygamma(3, y) / 6.0) < 5e-16, "ψ'''({y})");
        }
    }

    #[test]
    fn pair_sums_match_taylor_series_at_close_nodes() {
        // Hermite–Genocchi with x = y + δ: ψ[x, y] = ∫₀¹ ψ′(y + tδ) dt,
        // ψ[x, y, y] = ∫₀¹ ψ″(y + tδ)(1 − t) dt and
        // ψ[x, x, y, y] = ∫₀¹ ψ‴(y + tδ) t(1 − t) dt, expanded in δ up to
        // ψ⁽⁴⁾; the first omitted terms, δ⁴ψ⁽⁵⁾/120, δ³ψ⁽⁵⁾/120 and
        // δ²ψ⁽⁵⁾/40, are below 1e-17 relative for the δ used with each.
        for y in [0.75, 1.5, 3.1, 9.7, 25.0] {
            let (d1, d2, d3, d4) = (
                trigamma(y),
                polygamma(2, y),
                polygamma(3, y),
                polygamma(4, y),
            );
            for delta in [1e-12, -1e-9, 3e-10, 1e-6, -3e-6] {
                let p = pair_sums(y + delta, y);
                let xy = d1 + delta * (d2 / 2.0 + delta * (d3 / 6.0 + delta * d4 / 24.0));
                let xyy = -(d2 / 2.0 + delta * (d3 / 6.0 + delta * d4 / 24.0));
                let xxyy = d3 / 6.0 + delta * d4 / 12.0;
                assert!(rel(p.xy, xy) < 6e-16, "xy y={y} δ={delta}");
                assert!(rel(p.xyy, xyy) < 6e-16, "xyy y={y} δ={delta}");
                if delta.abs() < 1e-8 {
                    assert!(rel(p.xxyy, xxyy) < 6e-16, "xxyy y={y} δ={delta}");
                }
            }
        }
    }

    #[test]
    fn pair_sums_match_brute_force_and_digamma() {
        let pts = [
            (0.625, 1.5),
            (1.5, 0.625),
            (0.3, 9.0),
            (25.5, 1.5),
            (1.5, 1.6),
            (11.0, 10.2),
        ];
        for (x, y) in pts {
            let p = pair_sums(x, y);
            let xy = brute(|k| 1.0 / ((k + x) * (k + y)), 2, (x + y) / 2.0);
            let xyy = brute(
                |k| 1.0 / ((k + x) * (k + y) * (k + y)),
                3,
                (x + 2.0 * y) / 3.0,
            );
            let xxyy = brute(|k| 1.0 / ((k + x) * (k + y)).powi(2), 4, (x + y) / 2.0);
            assert!(rel(p.xy, xy) < 1e-14, "xy {x},{y}: {} vs {xy}", p.xy);
            assert!(rel(p.xyy, xyy) < 1e-14, "xyy {x},{y}");
            assert!(rel(p.xxyy, xxyy) < 1e-14, "xxyy {x},{y}");
            // Far apart, the plain difference quotient is accurate.
            if (x - y).abs() > 1.0 {
                let dq = (digamma(x) - digamma(y)) / (x - y);
                assert!(rel(p.xy, dq) < 2e-15, "ψ[{x},{y}]");
                let dq2 = -(dq - trigamma(y)) / (x - y);
                assert!(rel(p.xyy, dq2) < 2e-14, "ψ[{x},{y},{y}]");
            }
        }
    }

    #[test]
    fn alternating_pair_sum_matches_paired_brute_force() {
        for (x, y) in [
            (0.625, 1.5),
            (1.5, 1.5),
            (1.5 + 1e-9, 1.5),
            (25.5, 1.5),
            (3.0, 0.2),
        ] {
            // Pairs k = 2j, 2j + 1: terms ≈ ¼(j + (m + ½)/2)^−3 with m the
            // mean of x and y (midpoint rule on the derivative).
            let pair = |j: f64| {
                let (k0, k1) = (2.0 * j, 2.0 * j + 1.0);
                1.0 / ((k0 + x) * (k0 + y)) - 1.0 / ((k1 + x) * (k1 + y))
            };
            let b = brute(pair, 3, ((x + y) / 2.0 + 0.5) / 2.0);
            let a = alternating_pair_sum(x, y);
            assert!(rel(a, b) < 1e-14, "({x}, {y}): {a} vs {b}");
        }
    }
}
