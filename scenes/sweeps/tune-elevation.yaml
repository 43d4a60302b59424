# Tuning the elevation position loop (docs/sweeps.md, "Tuning"). Today's hand-tuned gains
# (docs/servo.md) meet the step, margin and scan specs but their closed loop peaks at 6.9 dB
# near the gearbox mode; this file asks for every spec of docs/model.md section 5 (steps,
# scan, feedforward ratio, margins, current) plus a resonance peak <= 3 dB, and keeps the 6 g
# manoeuvre's pointing error within 0.5 deg.
tune: tune-elevation
scene: ../servo-step.yaml
parameters:
  - {key: servo.elevation.K_p, name: K_p, min: 200, max: 1500}
  - {key: servo.elevation.K_v, name: K_v, min: 8, max: 40}
  - {key: servo.elevation.K_i, name: K_i, min: 0, max: 800}
follow:  # the velocity loop and the feedforward follow K_v (docs/servo.md)
  - {key: servo.elevation.K_vv, from: K_v}
  - {key: servo.elevation.K_gp, from: K_v, factor: -1}
  - {key: servo.elevation.K_gv, from: K_v, factor: -1, offset: -0.01}
judges:
  - {name: el5, type: step, axis: elevation, deg: 5, until: 2.0}
  - {name: el20, type: step, axis: elevation, deg: 20, until: 1.5}
  - {name: scan, type: scan, axis: elevation, deg: 60, hz: 0.25, until: 8}
  - {name: rate, type: rate, axis: elevation, deg: 20, until: 2}   # 20 deg/s aircraft-rate step
  - {name: pos, type: bode, axis: elevation, loop: position}
  - name: hold
    type: scene
    scene: ../maneuver-hold.yaml
    until: 10   # roll-in at 2 s, the 6 g turn, the load step at 8 s
    figures:
      - {name: err_max_deg, column: pointing_error, reduce: max, scale: 57.29577951308232}
cost:  # integral errors, the slow tail included (el5 runs 2 s), and the 6 g pointing error
  - {figure: el5.iae_deg_s, weight: 1}
  - {figure: el20.iae_deg_s, weight: 0.25}
  - {figure: hold.err_max_deg, weight: 1}
constraints:
  - {figure: el5.overshoot_pct, max: 10}
  - {figure: el5.settling_s, max: 0.25}
  - {figure: el20.overshoot_pct, max: 10}
  - {figure: pos.phase_margin_deg, min: 45}
  - {figure: pos.gain_margin_db, min: 6}
  - {figure: pos.gain_margin_low_db, min: 6}
  - {figure: pos.resonance_db, max: 3}
  - {figure: scan.error_max_deg, max: 0.5}
  - {figure: rate.ff_ratio, max: 0.3333333333}
  - {figure: el5.peak_current_A, max: 10.5}   # the 10 V command is 10 A; 5 % for the loop's own transient
  - {figure: el20.peak_current_A, max: 10.5}
  - {figure: hold.err_max_deg, max: 0.5}
method: {global: GN_ISRES, global_evaluations: 80, local: LN_COBYLA, local_evaluations: 80, seed: 1}
