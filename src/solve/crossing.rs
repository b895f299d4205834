//! The minimum of the larger of two smooth branches, where they cross:
//! the best climb where the stall limit gives way to the power limit.

/// One evaluated point of a function of two branches: its abscissa, its
/// value, and whether the right-hand branch is the one that binds there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Branched {
    /// The abscissa x.
    pub x: f64,
    /// The function's value g(x).
    pub value: f64,
    /// Whether g is the right-hand branch g_R at x (else g_L).
    pub right: bool,
}

/// The three points (x, g) of one branch nearest the crossing.
#[derive(Debug, Clone, Copy)]
struct Side {
    /// The nearest.
    near: (f64, f64),
    /// The next two, nearer first, where known.
    rest: [Option<(f64, f64)>; 2],
}

impl Side {
    /// The branch's side from `points` (all of one branch; the right-hand
    /// branch's if `right`), None if there are none.
    fn of(mut points: Vec<(f64, f64)>, right: bool) -> Option<Side> {
        points.sort_by(|p, q| p.0.total_cmp(&q.0));
        if !right {
            points.reverse();
        }
        Some(Side {
            near: *points.first()?,
            rest: [points.get(1).copied(), points.get(2).copied()],
        })
    }

    /// A new point, nearer the crossing than the others.
    fn push(&mut self, p: (f64, f64)) {
        self.rest = [Some(self.near), self.rest[0]];
        self.near = p;
    }

    /// The slope of the line through the branch's two nearest points.
    fn slope(&self) -> Option<f64> {
        let (x1, y1) = self.near;
        self.rest[0].map(|(x0, y0)| (y1 - y0) / (x1 - x0))
    }

    /// The polynomial through the branch's points (degree two with
    /// three, so that the branch's curvature does not hold the estimates
    /// on one side) as [c, b, a] of c + b·t + a·t² in t = x − s: Newton's
    /// divided differences, multiplied out about s.
    fn polynomial(&self, s: f64) -> [f64; 3] {
        let (x0, y0) = self.near;
        let Some((x1, y1)) = self.rest[0] else {
            return [y0, 0.0, 0.0];
        };
        let d01 = (y1 - y0) / (x1 - x0);
        let d012 = self.rest[1].map_or(0.0, |(x2, y2)| {
            let d12 = (y2 - y1) / (x2 - x1);
            (d12 - d01) / (x2 - x0)
        });
        // y0 + d01·(x − x0) + d012·(x − x0)(x − x1), x − xi = t + ui.
        let (u0, u1) = (s - x0, s - x1);
        [y0 + d01 * u0 + d012 * u0 * u1, d01 + d012 * (u0 + u1), d012]
    }
}

/// The root in (a, b) of the branches' difference d = left − right by
/// their polynomials, where d(a) > 0 > d(b) (bisection to rounding on the
/// polynomials alone, no evaluation of g); None where they do not bracket
/// it or a branch has only one point.
fn models_cross(left: &Side, right: &Side, a: f64, b: f64) -> Option<f64> {
    if left.rest[0].is_none() || right.rest[0].is_none() {
        return None;
    }
    let (l, r) = (left.polynomial(a), right.polynomial(a));
    let [c, b1, a2] = [l[0] - r[0], l[1] - r[1], l[2] - r[2]];
    let d = |t: f64| c + t * (b1 + t * a2);
    let (mut lo, mut hi) = (0.0, b - a);
    if !(d(lo) > 0.0 && d(hi) < 0.0) {
        return None;
    }
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if d(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(a + 0.5 * (lo + hi))
}

/// Steps of [`minimise_at_crossing`] at most.
const STEPS: usize = 100;
/// The step away from the crossing, relative, at which
/// [`minimise_at_crossing`] checks that each branch falls into it [-]:
/// far beside a climb's noise (1e-11 of its angle) and near enough that
/// the branch still binds there.
const CHECK_STEP: f64 = 1e-6;

/// Whether the branch through `near` (the right one if `right`) falls
/// toward the crossing: f a step [`CHECK_STEP`] outward is no lower, or
/// fails (nothing to say). Not where it is lower, on either branch: the
/// branch's two nearest points can lie either side of its smooth minimum
/// (a climb's peak 0.3 m/s before the kink), so that its line through
/// them falls while g rises into the crossing.
fn falls_into(
    f: &mut impl FnMut(f64) -> Option<(f64, bool)>,
    near: (f64, f64),
    right: bool,
) -> bool {
    let (x, g) = near;
    let out = if right { 1.0 } else { -1.0 };
    !matches!(f(x * (1.0 + out * CHECK_STEP)), Some((h, _)) if h < g)
}

/// The minimum of g(x) = max(g_L(x), g_R(x)) at the crossing of its two
/// smooth branches: g_L binds to the left of the crossing and falls there,
/// g_R binds to the right and rises. Such a minimum is a kink, to which a
/// minimiser for smooth functions (Brent's) closes in only by golden
/// sections. Here each step evaluates g where the polynomials through each
/// branch's three points nearest the crossing (two while it has two)
/// cross: a secant-like step on g_L − g_R, each branch known on its own
/// side only. The step is moved toward the branch whose nearest point is
/// the farther from the estimate, by the estimate's last change (that
/// branch's extrapolation limits the estimate), and kept at least half
/// the tolerance inside the bracket (so that an estimate at the crossing
/// closes the bracket at the next step). It is the bracket's midpoint
/// where a branch has one point, where the polynomials do not cross in
/// it, or after two steps on the same side in a row.
///
/// `f(x)` gives g(x) and whether g_R binds (None where it fails); `known`
/// holds points already evaluated, at least one of each branch. Returns
/// the evaluated point of least g once the nearest points of the two
/// branches are within `tol` relative of each other and each branch falls
/// into the crossing there (`falls_into`, one more step each). None where
/// the points do not describe such a crossing (a point of g_L right of one
/// of g_R, or a branch sloping the wrong way: the minimum is then on a
/// smooth part of one branch), where f fails or gives a value not finite,
/// or where the steps do not converge.
pub fn minimise_at_crossing(
    mut f: impl FnMut(f64) -> Option<(f64, bool)>,
    known: &[Branched],
    tol: f64,
) -> Option<Branched> {
    let branch = |right: bool| -> Vec<(f64, f64)> {
        known
            .iter()
            .filter(|p| p.right == right)
            .map(|p| (p.x, p.value))
            .collect()
    };
    let (mut left, mut right) = (
        Side::of(branch(false), false)?,
        Side::of(branch(true), true)?,
    );
    let mut best = *known.iter().min_by(|p, q| p.value.total_cmp(&q.value))?;
    // Consecutive steps on the same side, and the last step's side.
    let (mut same, mut last) = (0, None);
    // The last crossing of the branches' polynomials.
    let mut last_estimate = None;
    for _ in 0..STEPS {
        let ((a, _), (b, _)) = (left.near, right.near);
        if a >= b || left.slope().is_some_and(|s| s > 0.0) || right.slope().is_some_and(|s| s < 0.0)
        {
            return None;
        }
        let tol1 = 0.5 * tol * a.abs().max(b.abs());
        if b - a <= 2.0 * tol1 {
            let falls =
                falls_into(&mut f, left.near, false) && falls_into(&mut f, right.near, true);
            return falls.then_some(best);
        }
        let mid = 0.5 * (a + b);
        let x = match models_cross(&left, &right, a, b) {
            Some(x) if same < 2 => {
                // Toward the branch whose nearest point is the farther, by
                // the estimate's last change: that branch's extrapolation
                // limits the estimate, and a point of it near the crossing
                // mends it.
                let shift = last_estimate.map_or(0.0, |e: f64| (x - e).abs());
                last_estimate = Some(x);
                let x = if x - a > b - x {
                    x - shift.min(0.5 * (x - a))
                } else {
                    x + shift.min(0.5 * (b - x))
                };
                x.clamp(a + tol1, b - tol1)
            }
            _ => mid,
        };
        let (g, r) = f(x)?;
        if !g.is_finite() {
            return None;
        }
        if r {
            right.push((x, g));
        } else {
            left.push((x, g));
        }
        same = if last == Some(r) { same + 1 } else { 0 };
        last = Some(r);
        if g < best.value {
            best = Branched {
                x,
                value: g,
                right: r,
            };
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two branches with curvature, crossing at x* (a root of g_L − g_R
    /// found by bisection to rounding, the reference).
    fn branches(x: f64) -> (f64, f64) {
        let gl = 0.4 - 0.05 * (x - 13.2) + 0.02 * (x - 13.2).powi(2);
        let gr = 0.35 + 0.13 * (x - 13.0) + 0.03 * (x - 13.0).powi(2) - 0.004 * (x - 13.0).powi(3);
        (gl, gr)
    }

    fn crossing() -> f64 {
        let (mut a, mut b) = (12.0, 14.5);
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            let (l, r) = branches(m);
            if l > r {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    }

    fn g(x: f64) -> Branched {
        let (l, r) = branches(x);
        Branched {
            x,
            value: l.max(r),
            right: r > l,
        }
    }

    #[test]
    fn the_crossing_is_found_in_few_evaluations() {
        // From three grid points 7 % apart (the envelope's scan), the
        // crossing to 1e-11 relative in at most 12 evaluations and the two
        // checks that each branch falls into it (`falls_into`), where
        // Brent's minimiser takes about 40 (golden sections on a kink).
        let xs = crossing();
        for known in [
            vec![g(12.4), g(13.27), g(14.2)],
            vec![g(12.4), g(14.2)],
            vec![g(13.0), g(13.9), g(14.8)],
        ] {
            let mut n = 0;
            let p = minimise_at_crossing(
                |x| {
                    n += 1;
                    let p = g(x);
                    Some((p.value, p.right))
                },
                &known,
                1e-11,
            )
            .unwrap();
            assert!((p.x - xs).abs() < 1e-11 * xs, "{} vs {xs}", p.x);
            assert!(n <= 12 + 2, "{n} evaluations");
            let n = n - 2;
            let mut m = 0;
            let brent = crate::solve::minimise(
                |x| {
                    m += 1;
                    g(x).value
                },
                known[0].x,
                known[known.len() - 1].x,
                1e-11,
            );
            assert!((brent - xs).abs() < 1e-10 * xs && m > 3 * n, "Brent: {m}");
        }
    }

    #[test]
    fn no_crossing_minimum_is_refused() {
        // Both branches rising where they cross (g = max(g_L, g_R) is
        // least at g_L's own minimum, left of the crossing): refused once
        // g_L's two points show it rising, not reported as the minimum.
        let rising = |x: f64| {
            let (l, r) = (0.1 * (x - 12.0).powi(2), 0.5 * (x - 13.0));
            Some((l.max(r), r > l))
        };
        let at = |x: f64| {
            let (value, right) = rising(x).unwrap();
            Branched { x, value, right }
        };
        let known = [at(12.5), at(13.0), at(14.0)];
        assert!(!known[1].right && known[2].right);
        let mut calls = 0;
        let counted = |x: f64| {
            calls += 1;
            rising(x)
        };
        assert_eq!(minimise_at_crossing(counted, &known, 1e-11), None);
        assert_eq!(calls, 0);
        // g_L's minimum (0.3 at 13.0) between its two points, whose line
        // falls (0.66 at 12.4, 0.351 just left of the crossing at x_c =
        // 14 − √0.6 = 13.2254), g_R rising from the crossing: the search
        // steps on g_R alone and closes on x_c, and is refused there by
        // the check that g_L falls into it (as the scan's speed 1.4e-9
        // below a bird's kink, `peak_before_kink_bird`).
        let hidden = |x: f64| {
            let (l, r) = (0.3 + (x - 13.0).powi(2), 0.3 + 2.0 * (x - 13.2));
            Some((l.max(r), r > l))
        };
        let at = |x: f64| {
            let (value, right) = hidden(x).unwrap();
            Branched { x, value, right }
        };
        let x_c = 14.0 - 0.6f64.sqrt();
        let known = [at(12.4), at(x_c * (1.0 - 1e-12)), at(14.2)];
        assert!(!known[1].right && known[2].right);
        assert_eq!(minimise_at_crossing(hidden, &known, 1e-11), None);
        // Points of the two branches out of order, or of one branch only.
        let p = |x: f64, right: bool| Branched {
            x,
            value: 0.0,
            right,
        };
        let never = |_: f64| -> Option<(f64, bool)> { unreachable!() };
        assert_eq!(
            minimise_at_crossing(never, &[p(2.0, false), p(1.0, true)], 1e-11),
            None
        );
        assert_eq!(
            minimise_at_crossing(never, &[p(1.0, false), p(2.0, false)], 1e-11),
            None
        );
        // A failing evaluation fails the search.
        assert_eq!(
            minimise_at_crossing(|_| None, &[p(1.0, false), p(2.0, true)], 1e-11),
            None
        );
    }
}
