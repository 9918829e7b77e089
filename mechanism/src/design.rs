//! The stack as plain SI values: bus, stages, and the interface hardware (springs, fuse-wire
//! anchors, routing switch) of thesis chapter 2.
//!
//! Frame convention: the stack axis is +z; every body's frame sits at the geometric centre of its
//! box, x and y span the 10 cm x 10 cm base. `stage_1` is the outermost stage (fired and ejected
//! first); interface `i` joins `stage_i` to the body beneath it (`stage_{i+1}`, or the bus for
//! `i = N`).

use crate::error::{MechanismError, check_positive, check_range};

/// A rigid box: the bus or one stage.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct BoxBody {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Full edge lengths along x, y, z, m.
    pub size_m: [f64; 3],
    /// Principal moments of inertia about the centre of mass along the body axes, kg m^2.
    pub inertia_kg_m2: [f64; 3],
    /// Centre-of-mass offset from the box centre, m (CG studies).
    pub cg_offset_m: [f64; 3],
}

impl BoxBody {
    /// A homogeneous box: `I_x = m (b^2 + c^2) / 12` and cyclic, CG at the centre.
    pub fn uniform(mass_kg: f64, size_m: [f64; 3]) -> Self {
        let [a, b, c] = size_m;
        Self {
            mass_kg,
            size_m,
            inertia_kg_m2: [
                mass_kg * (b * b + c * c) / 12.0,
                mass_kg * (a * a + c * c) / 12.0,
                mass_kg * (a * a + b * b) / 12.0,
            ],
            cg_offset_m: [0.0; 3],
        }
    }

    fn validate(&self, name: &str) -> Result<(), MechanismError> {
        check_positive(&format!("{name}.mass_kg"), self.mass_kg)?;
        for (i, axis) in ["x", "y", "z"].iter().enumerate() {
            check_positive(&format!("{name}.size_m.{axis}"), self.size_m[i])?;
            check_positive(&format!("{name}.inertia_kg_m2.{axis}"), self.inertia_kg_m2[i])?;
            let half = self.size_m[i] / 2.0;
            check_range(&format!("{name}.cg_offset_m.{axis}"), self.cg_offset_m[i], -half, half)?;
        }
        let [ix, iy, iz] = self.inertia_kg_m2;
        // Triangle inequality of principal moments (a physical mass distribution).
        for (i, (p, q, r)) in [(ix, iy, iz), (iy, iz, ix), (iz, ix, iy)].into_iter().enumerate() {
            if p > q + r {
                return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                    format!("{name}.inertia_kg_m2[{i}]"),
                    p,
                    format!("<= sum of the other two principal moments ({})", q + r),
                )));
            }
        }
        Ok(())
    }
}

/// One compression spring of an interface: pushes only while shorter than its free length.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SpringSpec {
    /// Position (x, y) on the interface plane, m.
    pub position_m: [f64; 2],
    /// Rate, N/m.
    pub stiffness_n_per_m: f64,
    /// Uncompressed length, m.
    pub free_length_m: f64,
    /// Compression while the stage is held, m (preload force = k * this).
    pub preload_compression_m: f64,
}

impl SpringSpec {
    /// Preload force, N (Hooke's law at the held length).
    pub fn preload_n(&self) -> f64 {
        self.stiffness_n_per_m * self.preload_compression_m
    }

    /// Stored energy at the held length, J: `k d^2 / 2`.
    pub fn preload_energy_j(&self) -> f64 {
        0.5 * self.stiffness_n_per_m * self.preload_compression_m.powi(2)
    }
}

/// The hardware of one stage-to-stage interface (all interfaces are alike).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct InterfaceSpec {
    /// Compression springs.
    pub springs: Vec<SpringSpec>,
    /// Fuse-wire anchor positions (x, y) on the interface plane, m: one per mechanism.
    pub wire_positions_m: Vec<[f64; 2]>,
    /// Gap between the faces while held (stand-offs set by the wires), m.
    pub standoff_m: f64,
    /// Routing-switch plunger travel: control passes on when the gap grows by more than this, m.
    pub plunger_travel_m: f64,
    /// Routing-switch position (x, y) on the interface plane, m.
    pub switch_position_m: [f64; 2],
}

/// The whole stack.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StackDesign {
    /// The spacecraft bus (everything that is not a stage).
    pub bus: BoxBody,
    /// The stages, outermost (`stage_1`) first.
    pub stages: Vec<BoxBody>,
    /// The interface hardware, the same at every interface.
    pub interface: InterfaceSpec,
}

/// Letter suffix of the `j`-th spring or wire of an interface (`a`, `b`, ...).
pub fn suffix(j: usize) -> String {
    let letters = b"abcdefghijklmnop";
    match letters.get(j) {
        Some(c) => (*c as char).to_string(),
        None => format!("{j}"),
    }
}

impl StackDesign {
    /// The default 3U stack (scenarios/3u-minimum.toml, paper Table 1): 8 stages of 0.1 kg dry +
    /// 0.1175 kg fuel (`F L / c` = 0.64 mN x 500 h / (1000 s x g0)) on a 100 x 100 x 19.98 mm box,
    /// bus = 4 kg minus the stack in the remaining 300 mm - 8 x 19.98 mm of the 3U envelope,
    /// 2 fuse-wire mechanisms 40 mm off-axis on x, 4 springs at (+-35, +-35) mm of 500 N/m, 10 mm
    /// free, 6 mm preload (3 N each; spring values are documented defaults, not from the sources),
    /// 1 mm stand-off, 2 mm plunger travel.
    pub fn default_3u() -> Self {
        let n = 8;
        let fuel = 0.64e-3 * 500.0 * 3600.0 / (1000.0 * 9.80665);
        let stage_mass = 0.1 + fuel;
        let h = 19.98e-3;
        // The 3 U envelope as the scenario converts it (`volume_u * 0.1` m per U, which rounds to
        // 0.30000000000000004): the default scenario then yields this design bit for bit, so
        // `stagesim mjcf --check` on the default scenario matches the golden models
        // (cli/tests/mjcf.rs).
        let envelope_m = 3.0 * 0.1;
        let bus_h = envelope_m - n as f64 * h;
        let bus_mass = 4.0 - n as f64 * stage_mass;
        Self {
            bus: BoxBody::uniform(bus_mass, [0.1, 0.1, bus_h]),
            stages: vec![BoxBody::uniform(stage_mass, [0.1, 0.1, h]); n],
            interface: InterfaceSpec::default_with(2, 4, 500.0, 10e-3, 6e-3, 2e-3),
        }
    }

    /// Number of stages.
    pub fn stage_count(&self) -> usize {
        self.stages.len()
    }

    /// Check every parameter; errors name the field, its value and the accepted range.
    pub fn validate(&self) -> Result<(), MechanismError> {
        self.bus.validate("bus")?;
        if self.stages.is_empty() {
            return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                "stages.count",
                0.0,
                ">= 1",
            )));
        }
        for (i, s) in self.stages.iter().enumerate() {
            s.validate(&format!("stage_{}", i + 1))?;
        }
        let it = &self.interface;
        check_positive("interface.standoff_m", it.standoff_m)?;
        check_positive("interface.plunger_travel_m", it.plunger_travel_m)?;
        if it.wire_positions_m.is_empty() {
            return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                "interface.wire_positions_m (count)",
                0.0,
                ">= 1 fuse-wire mechanism",
            )));
        }
        if it.springs.is_empty() {
            // The ejection model and the MJCF hang each stage's push on its springs' tendons.
            return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                "interface.springs (count)",
                0.0,
                ">= 1 ejection spring: without springs nothing pushes a released stage \
                           away",
            )));
        }
        let half = self.min_half_base_m();
        let in_base = |name: String, p: [f64; 2]| -> Result<(), MechanismError> {
            check_range(&format!("{name}.x"), p[0], -half, half)?;
            check_range(&format!("{name}.y"), p[1], -half, half)
        };
        for (j, p) in it.wire_positions_m.iter().enumerate() {
            in_base(format!("interface.wire_{}", suffix(j)), *p)?;
        }
        in_base("interface.switch_position_m".into(), it.switch_position_m)?;
        let min_h = self
            .stages
            .iter()
            .map(|s| s.size_m[2])
            .chain([self.bus.size_m[2]])
            .fold(f64::INFINITY, f64::min);
        for (j, s) in it.springs.iter().enumerate() {
            let name = format!("interface.spring_{}", suffix(j));
            in_base(name.clone(), s.position_m)?;
            check_positive(&format!("{name}.stiffness_n_per_m"), s.stiffness_n_per_m)?;
            check_positive(&format!("{name}.free_length_m"), s.free_length_m)?;
            check_range(
                &format!("{name}.preload_compression_m"),
                s.preload_compression_m,
                0.0,
                s.free_length_m - it.standoff_m,
            )?;
            // The held spring sits in a pocket of the lower body of this depth.
            let seat = s.free_length_m - s.preload_compression_m - it.standoff_m;
            check_range(&format!("{name}.pocket_depth_m"), seat, 0.0, min_h)?;
        }
        Ok(())
    }

    fn min_half_base_m(&self) -> f64 {
        self.stages
            .iter()
            .chain([&self.bus])
            .map(|b| b.size_m[0].min(b.size_m[1]) / 2.0)
            .fold(f64::INFINITY, f64::min)
    }

    /// Total spring force at the held length, N.
    pub fn preload_force_n(&self) -> f64 {
        self.interface.springs.iter().map(SpringSpec::preload_n).sum()
    }

    /// Total spring energy at the held length, J.
    pub fn preload_energy_j(&self) -> f64 {
        self.interface.springs.iter().map(SpringSpec::preload_energy_j).sum()
    }

    /// Mass of what stays behind when `stage_k` (1-based) is ejected: bus + stages k+1..N, kg.
    pub fn remaining_mass_kg(&self, k: usize) -> f64 {
        self.bus.mass_kg + self.stages.iter().skip(k).map(|s| s.mass_kg).sum::<f64>()
    }

    /// z of the bottom face of `stage_i` (1-based) in the bus frame, m.
    pub fn stage_bottom_z_m(&self, i: usize) -> f64 {
        let mut z = self.bus.size_m[2] / 2.0;
        for s in self.stages.iter().skip(i).rev() {
            z += self.interface.standoff_m + s.size_m[2];
        }
        z + self.interface.standoff_m
    }

    /// z of the centre of `stage_i` (1-based) in the bus frame, m.
    pub fn stage_center_z_m(&self, i: usize) -> f64 {
        self.stage_bottom_z_m(i) + self.stages[i - 1].size_m[2] / 2.0
    }
}

impl InterfaceSpec {
    /// Interface with `mechanisms` wires, any count, evenly on a 40 mm radius circle starting on
    /// +x (1: at (40, 0) mm; 2: at (+-40, 0) mm; 3: 120 deg apart; 4: also (0, +-40) mm), `springs`
    /// springs (4: at (+-35, +-35) mm; otherwise evenly on a 35 mm radius circle), 1 mm stand-off,
    /// the switch at (0, 30) mm.
    pub fn default_with(
        mechanisms: usize,
        springs: usize,
        stiffness_n_per_m: f64,
        free_length_m: f64,
        preload_compression_m: f64,
        plunger_travel_m: f64,
    ) -> Self {
        let w = 0.04;
        let wire_positions_m = (0..mechanisms)
            .map(|j| {
                let ang = std::f64::consts::TAU * j as f64 / mechanisms as f64;
                let p = [w * ang.cos(), w * ang.sin()];
                p.map(|c| if c.abs() < 1e-15 { 0.0 } else { c })
            })
            .collect();
        let s = 0.035;
        let positions: Vec<[f64; 2]> = if springs == 4 {
            vec![[s, s], [-s, s], [-s, -s], [s, -s]]
        } else {
            (0..springs)
                .map(|j| {
                    let ang = std::f64::consts::TAU * (j as f64 + 0.5) / springs.max(1) as f64;
                    [
                        s * std::f64::consts::SQRT_2 * ang.cos(),
                        s * std::f64::consts::SQRT_2 * ang.sin(),
                    ]
                })
                .collect()
        };
        Self {
            springs: positions
                .into_iter()
                .map(|position_m| SpringSpec {
                    position_m,
                    stiffness_n_per_m,
                    free_length_m,
                    preload_compression_m,
                })
                .collect(),
            wire_positions_m,
            standoff_m: 1e-3,
            plunger_travel_m,
            switch_position_m: [0.0, 0.03],
        }
    }
}
