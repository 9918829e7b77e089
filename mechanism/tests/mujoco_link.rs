//! MuJoCo is linked from the PyPI wheel's library and steps a model: two free bodies in zero
//! gravity, one pushed, coast at constant velocity (Newton's first law) with total momentum unchanged.

use mujoco_rs::prelude::*;

const TWO_FREE_BODIES: &str = r#"
<mujoco model="two free bodies">
  <option timestep="0.001" gravity="0 0 0"><flag contact="disable"/></option>
  <worldbody>
    <body name="bus" pos="0 0 0"><freejoint/><geom type="box" size="0.05 0.05 0.05" mass="3.0"/></body>
    <body name="stage_1" pos="0 0 0.2"><freejoint/><geom type="box" size="0.05 0.05 0.01" mass="0.2"/></body>
  </worldbody>
</mujoco>
"#;

#[test]
fn free_bodies_coast_and_conserve_momentum() {
    let model = MjModel::from_xml_string(TWO_FREE_BODIES).expect("model loads");
    let mut data = MjData::new(&model);
    // Free joint: qvel = [vx vy vz wx wy wz] per body. Push the stage up, the bus down.
    let (m_bus, m_stage) = (3.0, 0.2);
    let v_stage = 0.3;
    let v_bus = -m_stage * v_stage / m_bus;
    data.qvel_mut()[2] = v_bus;
    data.qvel_mut()[6 + 2] = v_stage;
    let steps = 1000;
    for _ in 0..steps {
        data.step();
    }
    let t = data.time();
    assert!((t - steps as f64 * 0.001).abs() < 1e-12, "simulated time {t}");
    // qpos of a free joint: [x y z qw qx qy qz].
    let z_stage = data.qpos()[7 + 2];
    let z_bus = data.qpos()[2];
    assert!((z_stage - (0.2 + v_stage * t)).abs() < 1e-9, "stage z {z_stage}");
    assert!((z_bus - v_bus * t).abs() < 1e-9, "bus z {z_bus}");
    let p = m_bus * data.qvel()[2] + m_stage * data.qvel()[6 + 2];
    assert!(p.abs() < 1e-12, "total momentum {p} kg m/s");
}
