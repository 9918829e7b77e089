//! Inclination change approximation (thesis eq A.31) against a 3-D two-body propagation with
//! out-of-plane thrust `N = a_N cos(theta)` (thesis eq A.25).

use staging::trajectory::dynamics::{MU_EARTH, R_GEO};
use staging::trajectory::inclination::{OutOfPlaneThrust, compare_inclination, inclination_a31};

use staging::constants::HOUR;

/// From GEO with the baseline in-plane acceleration 1.6e-4 m/s^2 and a normal amplitude of a
/// quarter of it, over 2000 h (about half the escape spiral, orbit still near-circular), the
/// propagated inclination follows A.31 to a few percent; the cos(2 theta) term A.29 neglects
/// shows as a bounded wobble.
#[test]
fn inclination_follows_a31_on_the_near_circular_spiral() {
    let thrust = OutOfPlaneThrust { mu: MU_EARTH, a_p: 1.6e-4, a_n: 0.4e-4 };
    let samples = compare_inclination(&thrust, R_GEO, 2000.0 * HOUR, 201).unwrap();
    let last = samples.last().unwrap();
    println!(
        "after {:.0} h: propagated {:.4} deg, A.31 {:.4} deg, r {:.0} km",
        last.t / HOUR,
        last.propagated.to_degrees(),
        last.a31.to_degrees(),
        last.r / 1e3
    );
    let worst =
        samples.iter().skip(20).map(|s| (s.propagated / s.a31 - 1.0).abs()).fold(0.0, f64::max);
    println!("worst relative difference after the first 200 h: {worst:.3e}");
    assert!((last.propagated / last.a31 - 1.0).abs() < 0.03);
    assert!(worst < 0.05);
    // The radius follows eq A.12 meanwhile (near-circular assumption of A.27).
    let v0 = (MU_EARTH / R_GEO).sqrt();
    let r_a12 = R_GEO / (1.0 - 1.6e-4 * last.t / v0).powi(2);
    assert!((last.r / r_a12 - 1.0).abs() < 0.01);
}

#[test]
fn a31_closed_form_properties() {
    let v0 = 3074.66;
    assert_eq!(inclination_a31(v0, 1e-4, 1e-5, 0.0), 0.0);
    // Small-time limit: i ~ a_N t / (2 v0).
    let t = 1000.0;
    let i = inclination_a31(v0, 1e-4, 1e-5, t);
    assert!((i / (1e-5 * t / (2.0 * v0)) - 1.0).abs() < 1e-4);
    let bad = OutOfPlaneThrust { mu: MU_EARTH, a_p: 1.6e-4, a_n: 1e-5 };
    assert!(compare_inclination(&bad, R_GEO, 1e12, 10).is_err());
}
