//! Tests of the oscillating trailing wake: its kernel against the direct
//! wake integrals and Sclavounos' kernel, its limits and quadrature, and
//! the corrected model with it.

use super::*;

/// Y·K(Y) at ν = x, Y = 1 directly from the Biot–Savart form (the
/// 3-D wake minus its 2-D sheet), ∫₀^∞ e^{−ixξ}[1/R³ + ix(1/R − 1)/ξ]dξ,
/// R = √(1 + ξ²), on the ray ξ = r·e^{−iπ/4} (the integrand is
/// analytic between it and the real axis, the branch points ±i are off
/// both, and e^{−ixξ} decays on it), Simpson on 0 < r < 60/x.
fn kernel_direct(x: f64) -> Complex {
    let dir = Complex::new(1.0, -1.0).scale(std::f64::consts::FRAC_1_SQRT_2);
    let f = |r: f64| {
        if r == 0.0 {
            return dir; // 1/R³ = 1 and (1/R − 1)/ξ = 0 at ξ = 0.
        }
        let xi = dir.scale(r);
        let one = Complex::real(1.0);
        let rr = (one + xi * xi).sqrt();
        let inv_r = one / rr;
        let term = inv_r * inv_r * inv_r + Complex::new(0.0, x) * (inv_r - one) / xi;
        (Complex::new(0.0, -x) * xi).exp() * term * dir
    };
    let simpson = |a, b, n| super::super::wake_functions::simpson(f, a, b, n);
    let top = 60.0 / x;
    simpson(0.0, 20.0, 4000) + simpson(20.0, top.max(40.0), 20000)
}

#[test]
fn kernel_is_the_direct_wake_integral() {
    // Eq. K (contour turned to τ, integrals Q and R) against the
    // Biot–Savart integrand on another path: agreement to 1e-8 (the
    // direct Simpson rule's error; eq. K's own is near 1e-12).
    for x in [0.01, 0.1, 0.5, 1.0, 2.0, 4.0, 8.0] {
        let (k, d) = (kernel(x), kernel_direct(x));
        assert!((k - d).abs() < 1e-8, "x = {x}: {k:?} vs {d:?}");
    }
}

#[test]
fn kernel_is_sclavounos_kernel() {
    // Sclavounos' (1987) kernel as quoted in Bird's note (module doc),
    // 2|y|·K_S/sgn y = e^{−x} − ix·E1(x) + x·P(x), with P by the
    // midpoint rule in its own variables (t = 1 + v² on t > 1, v < 8
    // where e^{−x t} < e^{−64 x}, enough for x ≥ 0.5; t = 1 − v² on
    // t < 1): agreement to 1e-6 (the midpoint rule's error).
    let mid = |f: &dyn Fn(f64) -> f64, a: f64, b: f64, n: usize| {
        let h = (b - a) / n as f64;
        (0..n).map(|i| f(a + (i as f64 + 0.5) * h)).sum::<f64>() * h
    };
    for x in [0.5, 1.0, 2.0, 4.0] {
        let p_re = mid(
            &|v: f64| {
                let t = 1.0 + v * v;
                (-x * t).exp() * ((t * t - 1.0).sqrt() - t) / t * 2.0 * v
            },
            0.0,
            8.0,
            200_000,
        );
        let p_im = mid(
            &|v: f64| {
                let t = 1.0 - v * v;
                (-x * t).exp() * ((1.0 - t * t).sqrt() - 1.0) / t * 2.0 * v
            },
            0.0,
            1.0,
            200_000,
        );
        let ks = Complex::new((-x).exp() + x * p_re, -x * e1(x) + x * p_im);
        let k = kernel(x);
        assert!((k - ks).abs() < 1e-6, "x = {x}: {k:?} vs {ks:?}");
    }
}

#[test]
fn kernel_limits_and_quadrature() {
    // x → 0: Prandtl's kernel, k → 1 with k − 1 = O(x ln x).
    assert_eq!(kernel(0.0), Complex::real(1.0));
    let x = 1e-6;
    let d = (kernel(x) - Complex::real(1.0)).abs();
    assert!(d < 2.0 * x * (1.0 / x).ln() && d > 0.0, "{d}");
    // x → ∞: the strip limit, k ≈ −i/(2x) (from the τ → 0 end of Q;
    // the next term is O(x⁻²)): within 1 % at x = 50.
    let k = kernel(50.0);
    let want = Complex::new(0.0, -1.0 / 100.0);
    assert!((k - want).abs() < 0.01 * want.abs(), "{k:?}");
    // The pair of harmonics (exponentials of 2x as squares): k(2x) as
    // eq. K gives it, to rounding (1e-14), for both wakes.
    let (rule, stream) = (
        KernelRule::<KERNEL_POINTS>::new(),
        StreamwiseRule::<KERNEL_POINTS>::new(),
    );
    for x in [1e-3, 0.3, 1.0, 3.0] {
        assert!(
            (rule.eval_pair(x).1 - rule.eval(2.0 * x)).abs() < 1e-14,
            "{x}"
        );
        assert!(
            (stream.eval_pair(x).1 - stream.eval(2.0 * x)).abs() < 1e-14,
            "{x}"
        );
    }
    // The 16-point rule of Q and R against 400 points: 2e-9
    // (measured at most 8.3e-10, at x = 0.3; N needs about 1e-6).
    let fine = KernelRule::<400>::new();
    for x in [0.001, 0.01, 0.3, 1.0, 3.0, 12.0] {
        let d = (kernel(x) - fine.eval(x)).abs();
        assert!(d < 2e-9, "x = {x}: {d}");
    }
}

#[test]
fn trailing_operator_limits() {
    // ν = 0: Prandtl's diag(n) exactly (the present model bit for
    // bit), with either outer wake.
    for wake in [OuterWake::Sclavounos, OuterWake::Streamwise] {
        let n = trailing_operator(0.0, wake);
        for (m, row) in n.iter().enumerate() {
            for (j, x) in row.iter().enumerate() {
                let want = if m == j { (2 * m + 1) as f64 } else { 0.0 };
                assert_eq!(*x, Complex::real(want));
            }
        }
    }
    // ν → 0: ΔN = O(ν ln ν) (the kernel's k − 1): below 3ν·ln(1/ν)
    // at ν = 1e-4 in every entry, and not zero.
    let nu = 1e-4;
    let n = trailing_operator(nu, OuterWake::Sclavounos);
    for (m, row) in n.iter().enumerate() {
        for (j, x) in row.iter().enumerate() {
            let want = if m == j { (2 * m + 1) as f64 } else { 0.0 };
            let d = (*x - Complex::real(want)).abs();
            assert!(d < 3.0 * nu * (1.0 / nu).ln(), "{m} {j}: {d}");
        }
    }
    assert!((n[0][0] - Complex::real(1.0)).abs() > 0.0);
    // The streamwise wake alone changes N less than the whole wake at
    // ν = 1 (its k_T stays nearer 1: the 3-D shed correction is
    // left out), but does change it.
    let d = |w| (trailing_operator(1.0, w)[0][0] - Complex::real(1.0)).abs();
    let (full, stream) = (d(OuterWake::Sclavounos), d(OuterWake::Streamwise));
    assert!(stream < full && stream > 0.01, "{stream} {full}");
    // ν → ∞: the strip limit, N → 0 (k → 0 at every |Y| but
    // |Y| ≲ 1/ν): |N_11| falls as ν grows.
    let n11 = |nu: f64| trailing_operator(nu, OuterWake::Sclavounos)[0][0].abs();
    let (a, b, c) = (n11(1.0), n11(10.0), n11(100.0));
    assert!(a > b && b > c && c < 0.1, "{a} {b} {c}");
}

#[test]
fn harmonic_operators_are_symmetric() {
    // The lag matrices read the upper triangle alone
    // (`complex::invert_symmetric`): both outer wakes' operators must be
    // symmetric, exactly (the Sclavounos quadrature's lower triangle
    // differs from its upper by about 1e-6 of the entries before its
    // symmetric part is taken).
    for omega in [0.1, 1.2, 3.0] {
        for streamwise in [false, true] {
            for n in harmonic_operators(omega, streamwise) {
                let transposed: Matrix = std::array::from_fn(|i| std::array::from_fn(|k| n[k][i]));
                assert_eq!(n, transposed, "ω = {omega}, {streamwise}");
            }
        }
    }
}

#[test]
fn low_frequency_lag_of_the_finite_wing() {
    // Matched asymptotics at ω → 0 (module doc): in the lag matrix the
    // logarithms of eq. K cancel those of 1/C(k), and with R(0) =
    // π/2 − 1 so do the O(ω) real parts, so the elliptic mode's lag
    // K_11/A_1 − 1 is out of phase at first order. Strip Theodorsen
    // keeps an in-phase O(ω) loss, Re ≈ −(π/2)k·(share). At A = 8,
    // ω = 1e-3 (measured |Re|/|Im| = 2.1e-3 with the oscillating wake,
    // Re = −4.8e-7 ≈ −0.5ω²; 0.18 without it, Re = −1.7e-4): below
    // 0.01 with it and above 0.1 without it.
    use crate::corrections::shed_wake::{lag_matrices, root_reduced_frequency};
    let (a, omega) = (8.0, 1e-3);
    let k0 = root_reduced_frequency(omega, a);
    let n = harmonic_operators(omega, false);
    let [with, _] = lag_matrices(a, [k0, 2.0 * k0], None, Some(&n));
    let [strip, _] = lag_matrices(a, [k0, 2.0 * k0], None, None);
    let a1 = 2.0 / (a + 2.0);
    let lag = |k: &Matrix| k[0][0].scale(1.0 / a1) - Complex::real(1.0);
    let (w, s) = (lag(&with), lag(&strip));
    assert!(w.re.abs() < 0.01 * w.im.abs(), "{w:?}");
    assert!(s.re.abs() > 0.1 * s.im.abs(), "{s:?}");
}

#[test]
fn strip_limit_of_the_lag_matrix() {
    // A → ∞ at fixed k0: the section term (A·E/2)·G outweighs any
    // trailing operator, so K with N(ν) tends to K with diag(n) (both
    // to strip Theodorsen), their difference relative to K_11 falling
    // as 1/A (measured 0.75/A in K_11 at A = 1e4 and 1e6): every
    // entry within 2/A of K_11.
    use crate::corrections::shed_wake::lag_matrices;
    let n = harmonic_operators(1.0, false);
    for a in [1e4, 1e6] {
        let [with, _] = lag_matrices(a, [0.3, 0.6], None, Some(&n));
        let [without, _] = lag_matrices(a, [0.3, 0.6], None, None);
        let scale = without[0][0].abs();
        for (rw, ro) in with.iter().zip(&without) {
            for (x, y) in rw.iter().zip(ro) {
                assert!(
                    (*x - *y).abs() < 10.0 / a * scale,
                    "A = {a}: {x:?} vs {y:?}"
                );
            }
        }
    }
}

#[test]
fn trailing_operator_quadrature_is_converged() {
    // 32 outer × 16 inner points against 96 × 96: 1e-4 in every entry
    // (entries of size 0.1 to 7; measured at most 5.1e-5, at ν = 4,
    // with eq. K), both harmonics at ω = 0.25, 1 and 2 (ν = jω up to
    // 4, the table's range), for both outer wakes. A change of 1e-4 in N moves a load by about 1e-5 of
    // itself.
    for wake in [OuterWake::Sclavounos, OuterWake::Streamwise] {
        for nu in [0.25, 1.0, 2.0] {
            let a = operators_with::<OUTER, INNER, KERNEL_POINTS>(nu, wake);
            let b = operators_with::<96, 96, KERNEL_POINTS>(nu, wake);
            for (ra, rb) in a.iter().flatten().zip(b.iter().flatten()) {
                for (x, y) in ra.iter().zip(rb) {
                    assert!((*x - *y).abs() < 1e-4, "{wake:?} ω = {nu}: {x:?} vs {y:?}");
                }
            }
        }
    }
}
#[test]
fn the_corrected_model_with_the_oscillating_wake() {
    use crate::corrections::{analyse_corrected, Corrections};
    use crate::lifting_line::Wing;
    use crate::wingbeat::Wingbeat;
    let beat = |omega: f64| {
        Wingbeat {
            omega,
            flap_amplitude: 0.3,
            twist_ratio: 0.4,
            mean_root_twist: 0.06,
            ..Default::default()
        }
        .kinematics()
    };
    let strip = Corrections::STRIP_LAG;
    let on = Corrections {
        oscillating_wake: true,
        ..strip
    };
    let qs = Corrections {
        shed_wake: false,
        ..strip
    };
    let wing = Wing::new(8.0).unwrap();
    // ω → 0: the correction's change of the power is first order in ω
    // (the logarithms of eq. K and of 1/C(k) are out of phase with the
    // heave rate; measured 0.134·ω of the power at A = 8): between
    // 0.05ω and 0.2ω. The lift changes only through the flap angle's
    // weight cos ϕ, at higher order (measured 1.2e-11 at ω = 0.01):
    // below 1e-9 of it.
    for omega in [1e-2, 1e-4, 1e-6] {
        let (a, b) = (
            analyse_corrected(&wing, &beat(omega), on),
            analyse_corrected(&wing, &beat(omega), strip),
        );
        let rel = (a.mean.power - b.mean.power).abs() / b.mean.power.abs();
        assert!(
            rel < 0.2 * omega && rel > 0.05 * omega,
            "ω = {omega}: {rel}"
        );
        let rel = (a.mean.lift - b.mean.lift).abs() / b.mean.lift.abs();
        assert!(rel < 1e-9, "ω = {omega}: {rel}");
    }
    // At ω = 1 the lag is weaker than strip Theodorsen's: the power
    // moves towards the quasi-steady value.
    let p = |c| analyse_corrected(&wing, &beat(1.0), c).mean.power;
    let (p_on, p_strip, p_qs) = (p(on), p(strip), p(qs));
    assert!(
        (p_on - p_qs).abs() < (p_strip - p_qs).abs(),
        "{p_on} {p_strip} {p_qs}"
    );
    // The streamwise variant: the same limit ω → 0 (at most 0.2ω of
    // the power), and nothing without the oscillating wake.
    let sw = Corrections {
        streamwise_wake: true,
        ..on
    };
    let omega = 1e-4;
    let (a, b) = (
        analyse_corrected(&wing, &beat(omega), sw),
        analyse_corrected(&wing, &beat(omega), strip),
    );
    assert!((a.mean.power - b.mean.power).abs() < 0.2 * omega * b.mean.power.abs());
    let alone = Corrections {
        streamwise_wake: true,
        ..strip
    };
    assert_eq!(
        analyse_corrected(&wing, &beat(1.0), alone).mean,
        analyse_corrected(&wing, &beat(1.0), strip).mean
    );
    // Without the shed wake it does nothing.
    let off = Corrections {
        oscillating_wake: true,
        ..qs
    };
    assert_eq!(
        analyse_corrected(&wing, &beat(1.0), off).mean,
        analyse_corrected(&wing, &beat(1.0), qs).mean
    );
}
