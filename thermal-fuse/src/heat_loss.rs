//! Heat lost from the wire surface: thermal radiation to the surroundings (vacuum and air) and
//! natural convection from a horizontal cylinder in still air.

use crate::table::Table;

/// Stefan-Boltzmann constant, W/(m^2 K^4) (CODATA 2018, exact in SI).
pub const STEFAN_BOLTZMANN: f64 = 5.670_374_419e-8;

use units::G0;

/// Radiated heat flux from a grey surface at `t_k` to black surroundings at `t_amb_k`, W/m^2:
/// `q = eps sigma (T^4 - T_amb^4)`.
pub fn radiation_flux(emissivity: f64, t_k: f64, t_amb_k: f64) -> f64 {
    emissivity * STEFAN_BOLTZMANN * (t_k.powi(4) - t_amb_k.powi(4))
}

/// Air at 1 atm: kinematic viscosity, m^2/s (Incropera Table A.4).
const AIR_NU: Table = Table {
    points: &[
        (250.0, 11.44e-6),
        (300.0, 15.89e-6),
        (350.0, 20.92e-6),
        (400.0, 26.41e-6),
        (500.0, 38.79e-6),
        (600.0, 52.69e-6),
        (700.0, 68.10e-6),
        (800.0, 84.93e-6),
        (900.0, 102.9e-6),
        (1000.0, 121.9e-6),
    ],
};

/// Air at 1 atm: thermal conductivity, W/(m K) (Incropera Table A.4).
const AIR_K: Table = Table {
    points: &[
        (250.0, 22.3e-3),
        (300.0, 26.3e-3),
        (350.0, 30.0e-3),
        (400.0, 33.8e-3),
        (500.0, 40.7e-3),
        (600.0, 46.9e-3),
        (700.0, 52.4e-3),
        (800.0, 57.3e-3),
        (900.0, 62.0e-3),
        (1000.0, 66.7e-3),
    ],
};

/// Air at 1 atm: thermal diffusivity, m^2/s (Incropera Table A.4).
const AIR_ALPHA: Table = Table {
    points: &[
        (250.0, 15.9e-6),
        (300.0, 22.5e-6),
        (350.0, 29.9e-6),
        (400.0, 38.3e-6),
        (500.0, 56.7e-6),
        (600.0, 76.9e-6),
        (700.0, 99.0e-6),
        (800.0, 122e-6),
        (900.0, 146e-6),
        (1000.0, 175e-6),
    ],
};

/// Air at 1 atm: Prandtl number (Incropera Table A.4).
const AIR_PR: Table = Table {
    points: &[
        (250.0, 0.720),
        (300.0, 0.707),
        (350.0, 0.700),
        (400.0, 0.690),
        (500.0, 0.684),
        (600.0, 0.685),
        (700.0, 0.695),
        (800.0, 0.709),
        (900.0, 0.711),
        (1000.0, 0.716),
    ],
};

/// Natural-convection heat transfer coefficient of a horizontal cylinder of diameter
/// `diameter_m` at `t_k` in still air at `t_amb_k`, W/(m^2 K).
///
/// Churchill-Chu correlation (Incropera eq. 9.34), valid for Ra <= 1e12 (down to the tiny Ra of
/// fuse wires, where it tends to the conduction-dominated Nu ~ 0.36), with air properties at
/// the film temperature (held at the 1000 K values above the table).
pub fn natural_convection_coefficient(diameter_m: f64, t_k: f64, t_amb_k: f64) -> f64 {
    let t_film = 0.5 * (t_k + t_amb_k);
    let dt = (t_k - t_amb_k).abs();
    let nu = AIR_NU.eval(t_film);
    let alpha = AIR_ALPHA.eval(t_film);
    let pr = AIR_PR.eval(t_film);
    let k = AIR_K.eval(t_film);
    let ra = G0 * dt * diameter_m.powi(3) / (t_film * nu * alpha);
    let denom = (1.0 + (0.559 / pr).powf(9.0 / 16.0)).powf(8.0 / 27.0);
    let nu_d = (0.60 + 0.387 * ra.powf(1.0 / 6.0) / denom).powi(2);
    nu_d * k / diameter_m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radiation_vanishes_at_ambient_and_scales_as_t4() {
        assert_eq!(radiation_flux(0.3, 300.0, 300.0), 0.0);
        let q = radiation_flux(1.0, 1000.0, 0.0);
        assert!((q - 56_703.744_19).abs() < 1e-6);
    }

    #[test]
    fn thin_wire_convection_is_conduction_dominated() {
        // 0.203 mm wire at 600 K in 300 K air, film 450 K (table midpoints: nu 32.6e-6,
        // alpha 47.5e-6, Pr 0.687, k 37.25e-3): Ra = 0.0353, Nu = 0.614, h = 112.6 W/(m^2 K)
        // by hand from Incropera eq. 9.34.
        let h = natural_convection_coefficient(0.203e-3, 600.0, 300.0);
        assert!((h - 112.6).abs() < 0.5, "{h}");
        // Larger diameter -> smaller h (Nu grows slower than D at small Ra).
        assert!(natural_convection_coefficient(2e-3, 600.0, 300.0) < h);
    }
}
