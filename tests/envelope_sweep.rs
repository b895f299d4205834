//! The envelope against brute force, on random realistic birds: every
//! characteristic speed that `Flight::envelope` solves for is checked
//! against cold level trims and cold climbs (`Flight::trim`,
//! `Flight::climb`, each solved afresh) on a fine log grid of speeds over
//! the envelope's whole scan, 0.3 to 200 m/s. The grid is independent of
//! the envelope's own scan (96 speeds, 7.1 % apart) and of its
//! warm-started searches. The presets are checked the same way, with
//! nothing excused ([`the_presets_envelopes_miss_nothing`]).
//!
//! Checked, for each flight:
//! - no speed of the grid flies level (a trim within the power available
//!   and c_l,max) outside the speed limits;
//! - each speed limit flies level just inside and not just outside
//!   (1e-6 relative either side);
//! - each grid climb is where a limit comes to bind as the climb angle
//!   grows ([`binds_from_below`]);
//! - the grid's warm trims and climbs (what `flightPerformance` returns)
//!   are the cold ones ([`warm_differs`]; in the corrected model only
//!   where both find one, and those found by one alone are counted);
//! - no grid climb is above the best climb, no grid level power below the
//!   least-power speed's and no grid power per speed below the
//!   longest-range speed's (1e-9 relative: the envelope solves its speeds
//!   to 1e-8 or better, which fixes these values to about 1e-16, so a grid
//!   point 1e-9 better is a real miss), where the least-power and
//!   longest-range speeds each have a cold trim: one without is a miss of
//!   its own in the paper's model, and reported as not checked in the
//!   corrected one (see [`misses`]).
//!
//! Not counted as misses (`docs/envelope_sweep.md`):
//! - a grid point in a window of trims, level flight or climbs that is
//!   certainly narrower than the scan's step ([`in_sliver`]): the scan
//!   can fall either side of it. The sweeps report how many;
//! - in the corrected model, trims and climbs at flap amplitudes above
//!   `CORRECTED_PHI`: far past the warnings' 0.3 rad its trims come as
//!   islands and second branches that the scan does not follow.
//!
//! Sizes: `PAPER_BIRDS` and `CORRECTED_BIRDS`, both modes each (about 2 s).
//! `FLAPLINE_SWEEP=n` runs n birds in each model, `FLAPLINE_SWEEP_GRID=n`
//! sets the grid's speeds, `FLAPLINE_SWEEP_PHI` the corrected model's
//! amplitude limit [rad] and `FLAPLINE_SWEEP_SEED=k` draws other birds
//! (k = 0 the default), as the README's larger sweeps did.

mod common;

use common::Lcg;
use flapline::corrections::{Corrections, Model};
use flapline::flight::{
    predicted_frequency, scan_grid, BestClimb, BirdSpec, Climb, Envelope, Flight, Limit,
    LimitedSpeed, Mode, NoTrim, Stroke, Trim, GAMMA_MAX,
};
use flapline::physiology::BirdType;

/// Random birds flown in the paper's model, by default.
const PAPER_BIRDS: usize = 500;
/// Random birds flown in the corrected model, by default.
const CORRECTED_BIRDS: usize = 50;
/// Grid speeds over 0.3–200 m/s, log spaced (2.2 % apart at 300).
const GRID: usize = 300;
/// The corrected model's checks skip grid trims and climbs whose flap
/// amplitude exceeds this [rad]: 2.5 times the warnings' 0.3 rad. Its
/// islands of trims begin at about 1 rad (the lowest seen: Φ = 1.02 rad,
/// a 112 g bird that cannot fly level, at c_l = 15.7, in a sweep of 3 000
/// birds with the limit at 1 rad).
const CORRECTED_PHI: f64 = 0.75;
/// The step either side of a climb angle at which the trims are checked
/// [rad]: the climbs are solved to 1e-11 rad and the trims' amplitudes to
/// about 1e-13, and the excess over a limit changes by O(1) a radian,
/// so 1e-9 rad either side is decided (as in `corrected_climb`'s tests).
const CLIMB_STEP: f64 = 1e-9;
/// Relative margin of the value checks ([module docs](self)).
const VALUE_TOL: f64 = 1e-9;
/// Relative agreement of warm and cold trims' powers and climbs' rates: the
/// climbs are solved to 1e-11 in the flight-path angle, a rate of v·sin γ
/// to about 2e-9 m/s at 200 m/s.
const WARM_TOL: f64 = 1e-8;
/// Relative step either side of a speed limit.
const LIMIT_STEP: f64 = 1e-6;

fn env_count(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .map(|s| s.parse().expect("a count"))
        .unwrap_or(default)
}

/// A random realistic flyer: mass 10 g to 5 kg, span and area by
/// allometry (span 1.17·m^0.39 m, area 0.16·m^0.72 m², each times
/// 0.8–1.25), Pennycuick's (1996) frequency times 0.8–1.25, any twist
/// ratio up to 0.95, half with a mean twist gradient or a sweep, a mean
/// flap angle of −0.2 to 0.3 rad, and air density 0.7–1.225 kg/m³.
fn random_flight(g: &mut Lcg, mode: Mode) -> Option<Flight> {
    let kind = [
        BirdType::Passerine,
        BirdType::Seabird,
        BirdType::Bat,
        BirdType::Other,
    ][(g.unit() * 4.0) as usize];
    let m = 10f64.powf(g.range(-2.0, 0.7));
    let span = 1.17 * m.powf(0.39) * g.range(0.8, 1.25);
    let area = 0.16 * m.powf(0.72) * g.range(0.8, 1.25);
    let rho = g.range(0.7, 1.225);
    let frequency_hz = predicted_frequency(m, span, area, rho) * g.range(0.8, 1.25);
    let mut either = |lo: f64, hi: f64| {
        if g.unit() < 0.5 {
            0.0
        } else {
            g.range(lo, hi)
        }
    };
    let stroke = Stroke {
        frequency_hz,
        mean_twist_gradient: either(-0.3, 0.3),
        sweep_amplitude: either(-0.3, 0.3),
        mean_flap_angle: either(-0.2, 0.3),
        twist_ratio: g.range(0.0, 0.95),
        sweep_phase: g.range(0.0, std::f64::consts::TAU),
    };
    let spec = BirdSpec {
        bird_type: Some(kind),
        ..BirdSpec::new(m, span, area)
    };
    let bird = spec.resolve(frequency_hz).ok()?;
    Flight::new(bird, stroke, rho, mode).ok()
}

/// Whether the trim `t` of `f` holds its limits: the power available and
/// c_l,max.
fn within_limits(f: &Flight, t: &Trim) -> bool {
    t.power_required <= f.bird().power_available_w
        && t.max_section_lift <= f.bird().max_lift_coefficient
}

/// Whether `f` flies level at v [m/s]: a trim within its limits.
fn flies_level(f: &Flight, v: f64) -> bool {
    f.trim(v, 0.0).is_ok_and(|t| within_limits(f, &t))
}

/// Whether the climb `c` at v [m/s] is where a limit comes to bind as the
/// climb angle grows: the trim CLIMB_STEP below it holds the limits (or
/// needs no flapping, or the sweep alone gives the thrust) and the trim
/// CLIMB_STEP above it does not (or fails). Not checked at the largest
/// angle searched (no trim above is asked for); below, at the steepest
/// dive searched (where even that needs more than the limits, the climb
/// is there); above, at the largest flap amplitude (past it a trim can
/// find a later branch of the thrust: `corrected_climb`'s tests).
fn binds_from_below(f: &Flight, v: f64, c: &Climb) -> bool {
    let feasible = |g: f64| match f.trim(v, g) {
        Ok(t) => within_limits(f, &t),
        Err(e) => matches!(e, NoTrim::SteeperThanGlide | NoTrim::SweepThrust),
    };
    let dive_limit = c.angle <= CLIMB_STEP - GAMMA_MAX;
    let below = || dive_limit || feasible(c.angle - CLIMB_STEP);
    match c.limited_by {
        Limit::Angle => true,
        Limit::Amplitude => below(),
        _ => below() && !feasible(c.angle + CLIMB_STEP),
    }
}

/// A grid point's cold level trim and climb, each solved afresh.
type Cold = (Result<Trim, NoTrim>, Option<Climb>);

/// The cold level trims and climbs of `f` at `speeds` [m/s].
fn cold_grid(f: &Flight, speeds: &[f64]) -> Vec<Cold> {
    speeds
        .iter()
        .map(|&v| (f.trim(v, 0.0), f.climb(v)))
        .collect()
}

/// The ratio of neighbouring speeds of the envelope's own scan
/// (`flight::scan_grid`).
fn scan_step() -> f64 {
    let scan = scan_grid();
    scan[1] / scan[0]
}

/// Whether grid point `k`, where `has[k]` holds, lies in a window of such
/// points certainly narrower than the envelope's scan step: the grid
/// speeds just outside the window are less than a step apart. The scan
/// cannot see such a window (it may fall between two of its speeds), so a
/// miss inside one is the scan's stated resolution, not a fault (README).
fn in_sliver(speeds: &[f64], has: &[bool], k: usize) -> bool {
    let first = (0..=k).rev().take_while(|&i| has[i]).last().unwrap_or(k);
    let last = (k..has.len()).take_while(|&i| has[i]).last().unwrap_or(k);
    first > 0 && last + 1 < has.len() && speeds[last + 1] / speeds[first - 1] < scan_step()
}

/// Whether a grid trim's power p [W] at v [m/s] is below the envelope's
/// (`speed`, with `best` its cold trim's speed and power) by `cost` (the
/// power, or the power per speed): always where the envelope has no such
/// speed, never where its speed has no cold trim (a miss of its own).
fn is_below(
    speed: Option<f64>,
    best: Option<(f64, f64)>,
    cost: fn(f64, f64) -> f64,
    v: f64,
    p: f64,
) -> bool {
    match (speed, best) {
        (_, Some((u, e))) => cost(v, p) < cost(u, e) * (1.0 - VALUE_TOL),
        (None, None) => true,
        (Some(_), None) => false,
    }
}

/// The misses of `env` on `f` against the grid `speeds` and its cold
/// trims and climbs `cold` (empty if none), skipping trims above `max_phi`
/// [rad] and windows narrower than the scan's step ([`in_sliver`]); the
/// number of grid points skipped as slivers; and what could not be
/// checked.
fn misses(
    f: &Flight,
    env: &Envelope,
    speeds: &[f64],
    cold: &[Cold],
    max_phi: f64,
) -> (Vec<String>, usize, Vec<String>) {
    let mut out = Vec::new();
    let limits = env.min_speed.zip(env.max_speed);
    let at = |v: Option<f64>| v.and_then(|v| f.trim(v, 0.0).ok().map(|t| (v, t.power_required)));
    let (least, longest) = (at(env.min_power_speed), at(env.max_range_speed));
    // A least-power or longest-range speed with no cold trim (its own
    // trims, warm along the envelope's search, can reach an island the
    // cold ones do not) leaves the grid's powers nothing to be compared
    // with. It is one miss; in the corrected model, where the sweeps found
    // such speeds only on trims at Φ of 1.7 rad and more, it is reported
    // as not checked (its Φ is unknown without a trim).
    let mut unchecked = Vec::new();
    for (name, speed, value) in [
        ("least-power", env.min_power_speed, least),
        ("longest-range", env.max_range_speed, longest),
    ] {
        if let (Some(v), None) = (speed, value) {
            let m = format!("the {name} speed {v} m/s has no cold trim");
            if max_phi.is_finite() {
                unchecked.push(m);
            } else {
                out.push(m);
            }
        }
    }
    let lower = |v, p| is_below(env.min_power_speed, least, |_, p| p, v, p);
    let cheaper = |v, p| is_below(env.max_range_speed, longest, |v, p| p / v, v, p);
    let small = |t: &Trim| t.flap_amplitude.abs() <= max_phi;
    let trims: Vec<Option<&Trim>> = cold
        .iter()
        .map(|(t, _)| t.as_ref().ok().filter(|t| small(t)))
        .collect();
    // A climb's amplitude is known only from its trim: solved only where
    // the amplitude is limited.
    let climbs: Vec<Option<Climb>> = speeds
        .iter()
        .zip(cold)
        .map(|(&v, (_, c))| {
            c.filter(|c| max_phi.is_infinite() || f.trim(v, c.angle).is_ok_and(|t| small(&t)))
        })
        .collect();
    let level: Vec<bool> = trims
        .iter()
        .map(|t| t.is_some_and(|t| within_limits(f, t)))
        .collect();
    let trimmed: Vec<bool> = trims.iter().map(Option::is_some).collect();
    let climbing: Vec<bool> = climbs.iter().map(Option::is_some).collect();
    let mut slivers = 0;
    let mut sliver = |has: &[bool], k: usize| {
        let s = in_sliver(speeds, has, k);
        slivers += usize::from(s);
        s
    };
    for (k, &v) in speeds.iter().enumerate() {
        if let Some(t) = trims[k] {
            let p = t.power_required;
            let inside = limits.is_some_and(|(lo, hi)| {
                v >= lo.value * (1.0 - VALUE_TOL) && v <= hi.value * (1.0 + VALUE_TOL)
            });
            if level[k] && !inside && !sliver(&level, k) {
                out.push(format!("flies level at {v} m/s, limits {limits:?}"));
            }
            if lower(v, p) && !sliver(&trimmed, k) {
                out.push(format!("level power {p} W at {v} m/s, least {least:?}"));
            }
            if cheaper(v, p) && !sliver(&trimmed, k) {
                out.push(format!(
                    "power per speed at {v} m/s, longest range {longest:?}"
                ));
            }
        }
        if let Some(c) = &climbs[k] {
            if !binds_from_below(f, v, c) {
                out.push(format!(
                    "climb {c:?} at {v} m/s is not where a limit comes to bind"
                ));
            }
            let above = env
                .best_climb
                .is_none_or(|best| c.rate > best.rate + VALUE_TOL * (1.0 + best.rate.abs()));
            if above && !sliver(&climbing, k) {
                out.push(format!(
                    "climbs {} m/s at {v} m/s, best {:?}",
                    c.rate, env.best_climb
                ));
            }
        }
    }
    for (limit, outward) in [(env.min_speed, -1.0), (env.max_speed, 1.0)] {
        let Some(l) = limit else { continue };
        let inside = l.value * (1.0 - outward * LIMIT_STEP);
        let outside = l.value * (1.0 + outward * LIMIT_STEP);
        // At the grid's ends (the scan's) the limit is the end itself.
        let at_end = l.value <= speeds[0] * (1.0 + LIMIT_STEP)
            || l.value >= speeds[speeds.len() - 1] * (1.0 - LIMIT_STEP);
        let phi_ok = f
            .trim(inside, 0.0)
            .is_ok_and(|t| t.flap_amplitude.abs() <= max_phi);
        if phi_ok && (!flies_level(f, inside) || (!at_end && flies_level(f, outside))) {
            out.push(format!("speed limit {l:?}"));
        }
    }
    (out, slivers, unchecked)
}

/// Where the grid's warm trims and climbs (`Flight::level_trims_and_climbs`,
/// each started from the last speed's: what `flightPerformance` returns)
/// differ from cold ones: a power or climb rate more than `WARM_TOL` apart,
/// or a trim or climb found by one and not the other. In the corrected
/// model (`one_sided`) the last are counted, not reported: there a warm
/// climb can hold a thrust fold's narrow window that a cold one misses,
/// and a warm trim can reach an island (README, "Flap amplitude"); and
/// trims above `max_phi` [rad] are not compared.
fn warm_differs(
    f: &Flight,
    speeds: &[f64],
    cold: &[Cold],
    one_sided: bool,
    max_phi: f64,
) -> (Vec<String>, usize) {
    let close = |a: f64, b: f64| (a - b).abs() <= WARM_TOL * (1.0 + b.abs());
    let small = |t: &Trim| t.flap_amplitude.abs() <= max_phi;
    let (mut out, mut counted) = (Vec::new(), 0);
    let warm = f.level_trims_and_climbs(speeds);
    for ((&v, (warm_trim, warm_climb)), (cold_trim, cold_climb)) in
        speeds.iter().zip(warm).zip(cold)
    {
        let cold_climb = *cold_climb;
        let trims = match (&warm_trim, &cold_trim) {
            (Ok(a), Ok(b)) if !small(a) || !small(b) => Some(true),
            (Ok(a), Ok(b)) => Some(close(a.power_required, b.power_required)),
            (Err(_), Err(_)) => Some(true),
            _ => None,
        };
        let climbs = match (warm_climb, cold_climb) {
            (Some(a), Some(b)) => {
                Some(close(a.rate, b.rate) || !f.trim(v, b.angle).is_ok_and(|t| small(&t)))
            }
            (None, None) => Some(true),
            _ => None,
        };
        let one_sided_here = trims.is_none() || climbs.is_none();
        if trims == Some(false) || climbs == Some(false) || (one_sided_here && !one_sided) {
            out.push(format!(
                "at {v} m/s warm {:?} {warm_climb:?}, cold {:?} {cold_climb:?}",
                warm_trim.map(|t| t.power_required),
                cold_trim.map(|t| t.power_required)
            ));
        } else if one_sided_here {
            counted += 1;
        }
    }
    (out, counted)
}

/// What a sweep found: the flights checked, the misses, the grid points
/// excused as slivers ([`in_sliver`]), those found warm or cold only, and
/// what could not be checked ([`misses`]).
struct Sweep {
    flights: usize,
    misses: Vec<String>,
    slivers: usize,
    one_sided: usize,
    unchecked: Vec<String>,
}

/// Sweeps `birds` random birds in `model`, both modes, on the grid;
/// trims above `max_phi` [rad] are not checked.
fn sweep(seed: u64, birds: usize, model: Model, max_phi: f64) -> Sweep {
    let n = env_count("FLAPLINE_SWEEP_GRID", GRID);
    let speeds = grid(n);
    let shift = env_count("FLAPLINE_SWEEP_SEED", 0) as u64;
    let mut g = Lcg(seed + 1000 * shift);
    let mut out = Sweep {
        flights: 0,
        misses: Vec::new(),
        slivers: 0,
        one_sided: 0,
        unchecked: Vec::new(),
    };
    for i in 0..birds {
        let state = g.0;
        for mode in [Mode::Tethered, Mode::Free] {
            // The same bird in both modes.
            g.0 = state;
            let Some(f) = random_flight(&mut g, mode).and_then(|f| f.with_model(model).ok()) else {
                continue;
            };
            out.flights += 1;
            let cold = cold_grid(&f, &speeds);
            let (mut found, slivers, unchecked) =
                misses(&f, &f.envelope(), &speeds, &cold, max_phi);
            let one_sided = model != Model::Paper;
            let (differ, counted) = warm_differs(&f, &speeds, &cold, one_sided, max_phi);
            found.extend(differ);
            out.one_sided += counted;
            out.slivers += slivers;
            let name = |m| format!("bird {i} ({mode:?}, {:?}): {m}", f.stroke());
            out.misses.extend(found.into_iter().map(name));
            out.unchecked.extend(unchecked.into_iter().map(name));
        }
    }
    println!(
        "{} flights, {} misses, {} grid points in slivers, {} found warm or cold only, \
         {} not checked",
        out.flights,
        out.misses.len(),
        out.slivers,
        out.one_sided,
        out.unchecked.len()
    );
    for m in &out.unchecked {
        println!("not checked: {m}");
    }
    out
}

/// `n` speeds over the envelope's scan (0.3–200 m/s), log spaced.
fn grid(n: usize) -> Vec<f64> {
    let scan = scan_grid();
    let (lo, hi) = (scan[0], scan[scan.len() - 1]);
    (0..n)
        .map(|k| lo * (hi / lo).powf(k as f64 / (n - 1) as f64))
        .collect()
}

/// Sweeps and asserts that nothing was missed.
fn assert_misses_nothing(seed: u64, birds: usize, model: Model, max_phi: f64) {
    let s = sweep(seed, birds, model, max_phi);
    assert!(s.flights >= birds, "{} flights of {birds} birds", s.flights);
    assert!(
        s.misses.is_empty(),
        "{} misses:\n{}",
        s.misses.len(),
        s.misses.join("\n")
    );
}

#[test]
fn the_papers_envelope_misses_nothing_on_a_fine_grid() {
    let birds = env_count("FLAPLINE_SWEEP", PAPER_BIRDS);
    assert_misses_nothing(71, birds, Model::Paper, f64::INFINITY);
}

#[test]
fn the_corrected_envelope_misses_nothing_below_three_quarters_of_a_radian() {
    let birds = env_count("FLAPLINE_SWEEP", CORRECTED_BIRDS);
    let model = Model::Corrected(Corrections::ALL);
    let phi =
        std::env::var("FLAPLINE_SWEEP_PHI").map_or(CORRECTED_PHI, |s| s.parse().expect("an angle"));
    assert_misses_nothing(72, birds, model, phi);
}

#[test]
fn the_presets_envelopes_miss_nothing() {
    // The same checks on the birds people fly: every preset with the API's
    // defaults (its measured or predicted frequency), both modes and
    // models, over twist ratios from -0.5 to 0.95, at its own mass at sea
    // level, 20 % heavier in air of 1.1 kg/m³ and 25 % lighter in air of
    // 0.7. Nothing is excused: no limit on Φ in either model (so a
    // least-power or longest-range speed with no cold trim is a miss),
    // and no sliver.
    let speeds = grid(GRID);
    let conditions = [
        (1.0, flapline::flight::RHO_SEA_LEVEL),
        (1.2, 1.1),
        (0.75, 0.7),
    ];
    for p in flapline::presets::PRESETS {
        for mode in [Mode::Tethered, Mode::Free] {
            for (kappa, (mass, rho)) in [-0.5, 0.0, 0.5, 0.8, 0.95]
                .into_iter()
                .flat_map(|k| conditions.map(|c| (k, c)))
            {
                let paper = common::preset_at(p.id, mass, kappa, rho, mode);
                let corrected = paper
                    .with_model(Model::Corrected(Corrections::ALL))
                    .unwrap();
                for (f, model) in [(paper, "paper"), (corrected, "corrected")] {
                    let cold = cold_grid(&f, &speeds);
                    let (found, slivers, unchecked) =
                        misses(&f, &f.envelope(), &speeds, &cold, f64::INFINITY);
                    assert!(
                        found.is_empty() && unchecked.is_empty() && slivers == 0,
                        "{} ×{mass} at {rho} kg/m³ {mode:?} {model}, κ = {kappa}: {found:?} \
                         {unchecked:?}, {slivers} in slivers",
                        p.id
                    );
                }
            }
        }
    }
}

#[test]
fn the_check_finds_each_characteristic_speed_moved() {
    // The checks above can fail: on the first random bird that flies level
    // over a range, moving any one of the envelope's answers by a few per
    // cent is found on the grid (the best climb by 0.05 m/s, 3 % here: its
    // peak is a kink, so the grid's best point, up to 1 % off in speed, can
    // be 0.01–0.02 m/s below it).
    let speeds = grid(GRID);
    let mut g = Lcg(71);
    let (f, env) = std::iter::from_fn(|| Some(random_flight(&mut g, Mode::Tethered)))
        .flatten()
        .map(|f| {
            let env = f.envelope();
            (f, env)
        })
        .find(|(_, e)| {
            e.min_speed
                .zip(e.max_speed)
                .is_some_and(|(lo, hi)| hi.value > 1.5 * lo.value)
        })
        .expect("a bird that flies");
    let cold = cold_grid(&f, &speeds);
    assert!(misses(&f, &env, &speeds, &cold, f64::INFINITY).0.is_empty());
    let scaled = |l: Option<LimitedSpeed>, k: f64| {
        l.map(|l| LimitedSpeed {
            value: k * l.value,
            ..l
        })
    };
    let moved = [
        Envelope {
            min_speed: scaled(env.min_speed, 1.05),
            ..env
        },
        Envelope {
            max_speed: scaled(env.max_speed, 0.95),
            ..env
        },
        Envelope {
            min_power_speed: env.min_power_speed.map(|v| 1.1 * v),
            ..env
        },
        Envelope {
            max_range_speed: env.max_range_speed.map(|v| 0.9 * v),
            ..env
        },
        Envelope {
            best_climb: env.best_climb.map(|b| BestClimb {
                rate: b.rate - 0.05,
                ..b
            }),
            ..env
        },
    ];
    for e in moved {
        assert!(
            !misses(&f, &e, &speeds, &cold, f64::INFINITY).0.is_empty(),
            "{e:?}"
        );
    }
}

#[test]
fn warm_climbs_do_not_stop_on_the_glides_vertical_tangent() {
    // A 17 g bird at twist ratio 0.002 (from this sweep, seed 1071): near
    // 4.93 m/s its climb is stall-limited 7e-5 rad above the glide, where
    // the stall limit has a vertical tangent (Φω grows as the root of the
    // thrust needed). The warm climb on the 1 000-speed grid was started
    // from a prediction below the glide, clamped to it, and Newton's step
    // there (on a slope of 6e10) was below the tolerance: it returned the
    // glide, −0.71239 m/s with c_l = 1.571, for −0.71204 m/s at c_l,max.
    let spec = BirdSpec {
        bird_type: Some(BirdType::Other),
        ..BirdSpec::new(
            0.01682667242006413,
            0.22782056094411207,
            0.00825167391931872,
        )
    };
    let stroke = Stroke {
        frequency_hz: 14.245040536941696,
        twist_ratio: 0.002253375102241206,
        mean_twist_gradient: -0.013066444488571027,
        mean_flap_angle: 0.021758640583356248,
        sweep_amplitude: -0.08117695985966492,
        sweep_phase: 2.1604816853328357,
    };
    let bird = spec.resolve(stroke.frequency_hz).unwrap();
    let f = Flight::new(bird, stroke, 1.0473449554796548, Mode::Tethered).unwrap();
    let speeds = grid(1000);
    let k = speeds.iter().position(|&v| v > 4.92).unwrap();
    let warm = f.climbs(&speeds[..=k]);
    let (v, cold) = (speeds[k], f.climb(speeds[k]).unwrap());
    let warm = warm[k].unwrap();
    assert!(
        (warm.rate - cold.rate).abs() < 1e-12,
        "{v}: {warm:?} {cold:?}"
    );
    let t = f.trim(v, cold.angle).unwrap();
    assert!(
        (t.max_section_lift / f.bird().max_lift_coefficient - 1.0).abs() < 1e-9,
        "{t:?}"
    );
}
