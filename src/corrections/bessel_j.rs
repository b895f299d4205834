//! The Bessel functions J_0(x)…J_4(x) of the finite-amplitude weight
//! cos ϕ(t) (`finite_amplitude`, by the Jacobi–Anger expansion).

/// Orders 0…4: the weight's harmonics to 4 (`finite_amplitude::
/// WEIGHT_HARMONICS`).
const ORDERS: usize = super::finite_amplitude::WEIGHT_HARMONICS + 1;

/// J_0(x)…J_4(x): below |x| = 0.25 (`RECURRENCE_FROM`) by their power
/// series (`series`, orders 0…4), above it J_3 and J_4 by theirs and
/// J_2, J_1, J_0 by the recurrence J_{n−1} = (2n/x)·J_n − J_{n+1}
/// (A&S 9.1.27), which is stable downwards (J_n is the minimal solution
/// for n > |x|, and for n ≤ |x| the factors 2n/x are at most 2): the
/// series of the low orders is the long one there, and it loses digits to
/// cancellation as x grows (9e-16 in J_0 at x = 4.8, where the recurrence
/// is within 1e-16 of the exact value; `tests`).
pub fn upto_4(x: f64) -> [f64; ORDERS] {
    if x.abs() < RECURRENCE_FROM {
        return series(x, 0);
    }
    let high = series(x, 3);
    let mut j = [0.0, 0.0, 0.0, high[3], high[4]];
    for n in (1..=3).rev() {
        j[n - 1] = 2.0 * n as f64 / x * j[n] - j[n + 1];
    }
    j
}

/// Where [`upto_4`] takes the recurrence [-]: below it the whole
/// series is short (its terms fall by x²/4 and more a step).
const RECURRENCE_FROM: f64 = 0.25;

/// J_n(x) for n from `first` to 4 (the entries below `first` are 0) by
/// their power series Σ (−1)^m (x/2)^(2m+n)/(m!(m+n)!) (A&S 9.1.10),
/// summed in one loop: each term of J_n is (−x²/4)/(m(m + n)) times the
/// last, the terms of every J_n fall relatively at least as fast as those
/// of the lowest order's, and the sums stop when its term is below 1e-18
/// of its sum and of 1 (|J_n| ≤ 1); for |x| ≤ 2π that is by m = 30.
fn series(x: f64, first: usize) -> [f64; ORDERS] {
    let h = 0.5 * x;
    let mut term = [0.0; ORDERS];
    term[first] = (1..=first).fold(1.0, |t, n| t * h / n as f64);
    for n in first + 1..ORDERS {
        term[n] = term[n - 1] * h / n as f64;
    }
    let mut sum = term;
    let q = -h * h;
    for m in 1..40u32 {
        for n in first..ORDERS {
            term[n] *= q / (m as f64 * (m + n as u32) as f64);
            sum[n] += term[n];
        }
        if term[first].abs() < 1e-18 * sum[first].abs().min(1.0) {
            break;
        }
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bessel_series_published_values() {
        // A&S table 9.1 at x = 1 and 2, and the first zero of J0,
        // 2.4048255577 (A&S table 9.5); the table gives 10 digits.
        let published = [
            (
                1.0,
                [
                    0.7651976866,
                    0.4400505857,
                    0.1149034849,
                    0.0195633540,
                    0.0024766390,
                ],
            ),
            (
                2.0,
                [
                    0.2238907791,
                    0.5767248078,
                    0.3528340286,
                    0.1289432495,
                    0.0339957198,
                ],
            ),
        ];
        for (x, values) in published {
            let j = upto_4(x);
            for n in 0..5 {
                assert!((j[n] - values[n]).abs() < 1e-10, "J{n}({x}) = {}", j[n]);
            }
        }
        assert!(upto_4(2.4048255577)[0].abs() < 1e-10);
        assert_eq!(upto_4(0.0), [1.0, 0.0, 0.0, 0.0, 0.0]);
    }

    #[test]
    // The reference values as mpmath printed them, to 20 digits.
    #[allow(clippy::excessive_precision)]
    fn bessel_orders_match_high_precision_values() {
        // J_0…J_4 from mpmath 1.3 (`besselj`, 30 digits), on both sides of
        // RECURRENCE_FROM and beyond the flap amplitude's limit π: to 4e-16
        // absolute (a few roundings of values below 1).
        let reference: [(f64, [f64; 5]); 10] = [
            (
                0.1,
                [
                    0.997_501_562_066_040_03,
                    0.049_937_526_036_241_997_6,
                    0.001_248_958_658_799_918_85,
                    2.082_031_575_475_626_14e-5,
                    2.602_864_854_568_403_23e-7,
                ],
            ),
            (
                0.2499,
                [
                    0.984_448_329_451_909_389,
                    0.123_977_143_656_095_207,
                    0.007_765_705_410_797_352_98,
                    3.238_633_194_526_594_06e-4,
                    1.012_458_806_601_810_59e-5,
                ],
            ),
            (
                0.25,
                [
                    0.984_435_929_295_852_705,
                    0.124_025_977_322_726_923,
                    0.007_771_889_285_962_676_93,
                    3.242_512_526_759_081_31e-4,
                    1.014_077_825_911_821_42e-5,
                ],
            ),
            (
                0.7,
                [
                    0.881_200_888_607_405_281,
                    0.328_995_741_540_058_948,
                    0.058_786_944_364_191_713_0,
                    0.006_929_654_826_750_840_81,
                    6.100_970_079_583_510_51e-4,
                ],
            ),
            (
                1.3,
                [
                    0.620_085_989_561_509_132,
                    0.522_023_247_414_660_396,
                    0.183_026_698_768_737_632,
                    0.041_135_825_719_916_931_9,
                    0.006_830_958_400_109_746_29,
                ],
            ),
            (
                2.404_825_557_695_773,
                [
                    -1.201_195_007_367_685_75e-16,
                    0.519_147_497_289_466_738,
                    0.431_754_807_019_680_4,
                    0.198_999_905_357_690_852,
                    0.064_746_666_164_177_981_1,
                ],
            ),
            (
                3.0,
                [
                    -0.260_051_954_901_933_438,
                    0.339_058_958_525_936_459,
                    0.486_091_260_585_891_077,
                    0.309_062_722_255_251_644,
                    0.132_034_183_924_612_210,
                ],
            ),
            (
                std::f64::consts::PI,
                [
                    -0.304_242_177_644_093_796,
                    0.284_615_343_179_752_852,
                    0.485_433_932_631_509_116,
                    0.333_458_336_202_989_496,
                    0.151_424_577_631_349_677,
                ],
            ),
            (
                4.778_362_426_110_075,
                [
                    -0.246_841_872_043_560_515,
                    -0.294_567_860_216_632_269,
                    0.123_549_482_748_413_917,
                    0.397_991_980_641_915_233,
                    0.376_193_247_272_057_372,
                ],
            ),
            (
                2.0 * std::f64::consts::PI,
                [
                    0.220_276_908_539_934_361,
                    -0.212_382_530_076_369_173,
                    -0.287_880_367_515_968_937,
                    0.029_112_196_039_257_356_4,
                    0.315_680_466_939_417_571,
                ],
            ),
        ];
        for (x, values) in reference {
            let j = upto_4(x);
            for n in 0..5 {
                assert!(
                    (j[n] - values[n]).abs() < 4e-16,
                    "J{n}({x}) = {} vs {}",
                    j[n],
                    values[n]
                );
            }
        }
    }

    #[test]
    fn bessel_recurrence_is_the_series() {
        // Above RECURRENCE_FROM the low orders come from the recurrence:
        // against the whole series on the flap amplitudes 0 to π (both
        // sides of the switch) and either sign, to 1e-15 absolute (the
        // series' own rounding there: its largest terms reach about 2.5).
        for i in 0..=2000 {
            let x = std::f64::consts::PI * i as f64 / 2000.0;
            let series = series(x, 0);
            for (sign, fast) in [(1.0, upto_4(x)), (-1.0, upto_4(-x))] {
                for n in 0..5 {
                    // J_n(−x) = (−1)^n J_n(x).
                    let odd = if n % 2 == 1 { sign } else { 1.0 };
                    assert!(
                        (fast[n] - odd * series[n]).abs() < 1e-15,
                        "J{n}({}): {} vs {}",
                        sign * x,
                        fast[n],
                        odd * series[n]
                    );
                }
            }
        }
    }
}
