//! The last roots of a solve along a grid of speeds, and the parabola
//! through them that starts the next solve.

/// The last three (speed [m/s], root) of one solve along a grid: a root
/// angle, or the corrected climbs' points (`corrected_climb`).
#[derive(Debug, Clone, Copy)]
pub(in crate::flight) struct Track<T = f64> {
    /// The last (speed [m/s], root).
    pub(super) last: Option<(f64, T)>,
    before: Option<(f64, T)>,
    oldest: Option<(f64, T)>,
}

impl<T> Default for Track<T> {
    fn default() -> Self {
        Track {
            last: None,
            before: None,
            oldest: None,
        }
    }
}

/// A root that a [`Track`] extrapolates along a grid.
pub(in crate::flight) trait Extrapolate: Copy {
    /// The value at speed v on the line through `self` at v1 and `before`
    /// at v0 (v1 ≠ v0).
    fn line(self, before: Self, v: f64, v1: f64, v0: f64) -> Self;
}

impl Extrapolate for f64 {
    fn line(self, before: f64, v: f64, v1: f64, v0: f64) -> f64 {
        self + (self - before) * (v - v1) / (v1 - v0)
    }
}

impl<const N: usize> Extrapolate for [f64; N] {
    fn line(self, before: [f64; N], v: f64, v1: f64, v0: f64) -> [f64; N] {
        std::array::from_fn(|k| self[k].line(before[k], v, v1, v0))
    }
}

impl<T: Extrapolate> Track<T> {
    pub(in crate::flight) fn push(&mut self, v: f64, x: T) {
        self.oldest = self.before;
        self.before = self.last;
        self.last = Some((v, x));
    }

    /// The root at v, extrapolated on the parabola through the last three
    /// (Neville: the line through the last two, corrected by its
    /// difference from the line through the two before; on a fine grid
    /// the first Newton step is then of the third order in the spacing),
    /// or the line through the last two.
    pub(in crate::flight) fn predict(&self, v: f64) -> Option<T> {
        match (self.last, self.before, self.oldest) {
            (Some((v2, x2)), Some((v1, x1)), Some((v0, x0)))
                if v2 != v1 && v1 != v0 && v2 != v0 =>
            {
                let (p12, p01) = (x2.line(x1, v, v2, v1), x1.line(x0, v, v1, v0));
                Some(p12.line(p01, v, v2, v0))
            }
            (Some((v1, x1)), Some((v0, x0)), _) if v1 != v0 => Some(x1.line(x0, v, v1, v0)),
            (Some((_, x1)), _, _) => Some(x1),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn track_extrapolates_on_the_parabola_through_the_last_three() {
        // A quadratic in v is reproduced exactly (to rounding) from its last
        // three points on an uneven grid, a line from two; one point is
        // repeated; the oldest of four points drops out.
        let q = |v: f64| 0.3 - 1.7 * v + 0.45 * v * v;
        let mut t = Track::default();
        assert_eq!(t.predict(1.0), None);
        t.push(5.0, q(5.0));
        assert_eq!(t.predict(6.0), Some(q(5.0)));
        t.push(5.5, q(5.5));
        let line = q(5.5) + (q(5.5) - q(5.0)) * (6.3 - 5.5) / 0.5;
        assert!((t.predict(6.3).unwrap() - line).abs() < 1e-12);
        t.push(5.6, q(5.6));
        t.push(6.1, q(6.1));
        for v in [6.2, 7.0, 4.0] {
            let p = t.predict(v).unwrap();
            assert!(
                (p - q(v)).abs() < 1e-11 * q(v).abs().max(1.0),
                "{v}: {p} vs {}",
                q(v)
            );
        }
        // Vectors extrapolate by component.
        let mut u: Track<[f64; 2]> = Track::default();
        for v in [1.0, 1.2, 1.5] {
            u.push(v, [q(v), 2.0 * v]);
        }
        let [a, b] = u.predict(1.9).unwrap();
        assert!((a - q(1.9)).abs() < 1e-12 && (b - 3.8).abs() < 1e-12);
    }
}
