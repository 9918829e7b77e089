//! Mass properties of the stack and the kick an ejection gives the rest (issue 23): the bus and
//! the stages as the uniform boxes of the mechanism model (`stack.baseSide` square footprint,
//! `bus.height`, `stage.height`), stacked along the body's z axis from the bus's outer face
//! (z = 0) outwards, the outermost stage firing first.

use super::Parameters;

/// Mass, centre of mass on the stack axis and the moments of inertia about the body axes
/// through the centre of mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass on z from the bus's outer face, m.
    pub center_of_mass_z: f64,
    /// `[Ixx, Iyy, Izz]` about the centre of mass, kg m^2.
    pub inertia: [f64; 3],
}

impl MassProperties {
    /// The bus with the `attached` innermost stages, the outermost of them (the active one)
    /// holding `active_fuel` kg and the others their full load. The bus is what the stack
    /// leaves of `spacecraft.initialMass`.
    pub fn of(p: &Parameters, attached: u32, active_fuel: f64) -> MassProperties {
        let a = p.base_side;
        let (hb, hs) = (p.bus_height, p.stage_height);
        let bus =
            p.initial_mass - f64::from(p.stage_count) * (p.stage_dry_mass + p.stage_fuel_mass);
        // (mass, centre z, height) of every box.
        let boxes = std::iter::once((bus, hb / 2.0, hb)).chain((0..attached).map(|k| {
            let fuel = if k + 1 == attached { active_fuel } else { p.stage_fuel_mass };
            (p.stage_dry_mass + fuel, hb + (f64::from(k) + 0.5) * hs, hs)
        }));
        let (mut m, mut mz) = (0.0, 0.0);
        for (mi, zi, _) in boxes.clone() {
            m += mi;
            mz += mi * zi;
        }
        let zc = mz / m;
        let mut lateral = 0.0;
        let mut axial = 0.0;
        for (mi, zi, hi) in boxes {
            // A uniform box a x a x h: (a^2 + h^2) m / 12 about a lateral axis through its
            // centre, a^2 m / 6 about z; moved to the stack's centre of mass (parallel axes).
            lateral += mi * (a * a + hi * hi) / 12.0 + mi * (zi - zc).powi(2);
            axial += mi * a * a / 6.0;
        }
        MassProperties { mass: m, center_of_mass_z: zc, inertia: [lateral, lateral, axial] }
    }
}

/// The velocity change (m/s) and the angular rate (rad/s) one ejection gives the rest of the
/// spacecraft (`rest` kg, lateral inertia `lateral` kg m^2 after the release) when a stage of
/// `stage` kg leaves. The springs give the relative motion the kinetic energy
/// `E = mu v_rel^2 / 2` (`ejection.separationEnergy`, from the mechanism analysis), with the
/// reduced mass `mu = m_s M / (m_s + M)`; momentum conservation then gives the rest
/// `dv = mu v_rel / M = sqrt(2 E mu) / M`. The angular impulse `H` (`ejection.angularImpulse`)
/// gives it `H / I`. Later ejections push lighter stacks, so the same springs kick them harder.
pub fn ejection_kick(p: &Parameters, stage: f64, rest: f64, lateral: f64) -> (f64, f64) {
    if rest <= 0.0 || stage <= 0.0 {
        return (0.0, 0.0);
    }
    let mu = stage * rest / (stage + rest);
    let dv = (2.0 * p.separation_energy * mu).sqrt() / rest;
    let rate = if lateral > 0.0 { p.angular_impulse / lateral } else { 0.0 };
    (dv, rate)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_single_box_has_its_closed_form() {
        // One stage of zero mass left: the bus alone, a uniform box.
        let p =
            Parameters { stage_dry_mass: 1e-300, stage_fuel_mass: 0.0, ..Parameters::baseline() };
        let m = MassProperties::of(&p, 0, 0.0);
        let (a, h, mass) = (p.base_side, p.bus_height, m.mass);
        assert!((mass - p.initial_mass).abs() < 1e-12);
        assert!((m.center_of_mass_z - h / 2.0).abs() < 1e-15);
        assert!((m.inertia[0] - mass * (a * a + h * h) / 12.0).abs() < 1e-15);
        assert!((m.inertia[2] - mass * a * a / 6.0).abs() < 1e-15);
    }

    #[test]
    fn the_full_stack_sums_to_the_initial_mass_and_its_centre_lies_between_the_boxes() {
        let p = Parameters::baseline();
        let full = MassProperties::of(&p, p.stage_count, p.stage_fuel_mass);
        assert!((full.mass - p.initial_mass).abs() < 1e-12);
        let top = p.bus_height + f64::from(p.stage_count) * p.stage_height;
        assert!(full.center_of_mass_z > p.bus_height / 2.0 && full.center_of_mass_z < top / 2.0);
        // Two stacked boxes of equal mass and height: the centre is at their joint, and the
        // lateral inertia is 2 m (a^2 + h^2) / 12 + 2 m (h / 2)^2.
        let h = 0.05;
        let q = Parameters {
            stage_count: 1,
            stage_dry_mass: 1.0,
            stage_fuel_mass: 0.0,
            initial_mass: 2.0,
            bus_height: h,
            stage_height: h,
            ..Parameters::baseline()
        };
        let two = MassProperties::of(&q, 1, 0.0);
        let a = q.base_side;
        assert!((two.center_of_mass_z - h).abs() < 1e-15);
        let want = 2.0 * (a * a + h * h) / 12.0 + 2.0 * (h / 2.0).powi(2);
        assert!((two.inertia[0] - want).abs() < 1e-15);
    }

    #[test]
    fn the_kick_conserves_momentum_and_energy() {
        let p =
            Parameters { separation_energy: 0.02, angular_impulse: 1e-4, ..Parameters::baseline() };
        let (ms, mr) = (0.2175, 3.5);
        let (dv, rate) = ejection_kick(&p, ms, mr, 0.03);
        // The stage gets -M dv / m_s relative to the common frame; the kinetic energy of both
        // is the separation energy.
        let vs = mr * dv / ms;
        let e = 0.5 * ms * vs * vs + 0.5 * mr * dv * dv;
        assert!((e - p.separation_energy).abs() < 1e-15);
        assert!((rate - 1e-4 / 0.03).abs() < 1e-15);
    }
}
