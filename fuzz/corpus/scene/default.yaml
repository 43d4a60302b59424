# Resolved scene: every value the run used (SI units, radians).
# Loaded from: (built in code)
scene: "default"
description: ""
engine: simbody
until: 1    # s
aircraft:
  mass: 9295    # kg
  cg: [0, 0, 0]    # m
  Ixx: 12875    # kg m^2
  Iyy: 75674    # kg m^2
  Izz: 85552    # kg m^2
  Ixy: 0    # kg m^2
  Ixz: -1331    # kg m^2
  Iyz: 0    # kg m^2
  fixed: false
  drag: 120    # N s/m
  initial:
    position: [0, 0, -5000]    # m
    velocity: [250, 0, 0]    # m/s
    psi: 0    # rad
    theta: 0    # rad
    phi: 0    # rad
    pqr: [0, 0, 0]    # rad/s
  control:
    attitude_wn: 1.5    # rad/s
    attitude_zeta: 0.8    # 1
    translation_wn: 0.3    # rad/s
    translation_zeta: 0.9    # 1
    n_max: 9    # g
  flight:
    type: straight
    direction: right
    turn_start: 0    # s
    turn_end: 0    # s
    load_factor: 1    # g
    roll_rate_max: 3.141592653589793    # rad/s
gimbal:
  mass: 12    # kg
  cg: [-0.05, 0, 0.04]    # m
  Ixx: 0.25    # kg m^2
  Iyy: 0.3    # kg m^2
  Izz: 0.35    # kg m^2
  Ixy: 0    # kg m^2
  Ixz: 0    # kg m^2
  Iyz: 0    # kg m^2
antenna:
  mass: 9    # kg
  cg: [0.06, 0, 0.01]    # m
  Ixx: 0.6    # kg m^2
  Iyy: 0.32    # kg m^2
  Izz: 0.32    # kg m^2
  Ixy: 0    # kg m^2
  Ixz: 0    # kg m^2
  Iyz: 0    # kg m^2
scanner:
  r_S: [5.8, 0, 0.4]    # m
  alpha: 0    # rad
  epsilon: 0    # rad
  alpha_dot: 0    # rad/s
  epsilon_dot: 0    # rad/s
servo:
  azimuth:
    K_ea: 5    # V/V
    T_ea: 0.0005    # s
    aw_ea: 0.02    # 1
    A_p: 10    # V/V
    V_bus: 48    # V
    R_dc: 1.2    # ohm
    L_a: 0.002    # H
    R_cs: 0.05    # ohm
    G_cs: 20    # V/V
    K_t: 0.12    # N m/A
    J_m: 6e-05    # kg m^2
    R_vm: 2e-05    # N m s/rad
    k_s: 7    # N m/rad
    c_s: 0.0001    # N m s/rad
    N_2: 60    # 1
    travel: 1.0471975511965976    # rad
    rate_max: 2.0943951023931953    # rad/s
    rate_ramp: 0.17453292519943295    # rad
    u_max: 10    # V
    K_p: 110    # V/rad
    K_v: 8    # V s/rad
    K_i: 30    # V/(rad s)
    u_i_max: 3    # V
    T_aw: 0.05    # s
    slew_max: 2.0943951023931953    # rad/s
    e_int: 0.008726646259971648    # rad
    K_gp: -8    # V s/rad, derived: -K_v
    K_vv: 8    # V s/rad, derived: K_v
    K_fv: 0.010000000000000002    # V s/rad, derived: N_2 R_vm G_cs R_cs / K_t
    K_gv: -8.01    # V s/rad, derived: -(K_vv + K_fv)
    hyst: 0.05235987755982989    # rad/s
    T_bump: 0.02    # s
  elevation:
    K_ea: 5    # V/V
    T_ea: 0.0005    # s
    aw_ea: 0.02    # 1
    A_p: 10    # V/V
    V_bus: 48    # V
    R_dc: 1.4    # ohm
    L_a: 0.0018    # H
    R_cs: 0.05    # ohm
    G_cs: 20    # V/V
    K_t: 0.1    # N m/A
    J_m: 4.5e-05    # kg m^2
    R_vm: 2e-05    # N m s/rad
    k_s: 6    # N m/rad
    c_s: 0.0001    # N m s/rad
    N_2: 50    # 1
    travel: 1.0471975511965976    # rad
    rate_max: 2.0943951023931953    # rad/s
    rate_ramp: 0.17453292519943295    # rad
    u_max: 10    # V
    K_p: 700    # V/rad
    K_v: 24    # V s/rad
    K_i: 300    # V/(rad s)
    u_i_max: 8    # V
    T_aw: 0.05    # s
    slew_max: 2.0943951023931953    # rad/s
    e_int: 0.008726646259971648    # rad
    K_gp: -24    # V s/rad, derived: -K_v
    K_vv: 24    # V s/rad, derived: K_v
    K_fv: 0.01    # V s/rad, derived: N_2 R_vm G_cs R_cs / K_t
    K_gv: -24.01    # V s/rad, derived: -(K_vv + K_fv)
    hyst: 0.05235987755982989    # rad/s
    T_bump: 0.02    # s
demand:
  mode: axes
  feedforward: true
  direction: [1, 0, 0]    # 1
  azimuth:
    type: fixed
    angle: 0    # rad
    steps: []
    center: 0    # rad
    amplitude: 0    # rad
    frequency: 0    # Hz
    phase: 0    # rad
    ramp: 0    # s, derived: 1 / frequency
  elevation:
    type: fixed
    angle: 0    # rad
    steps: []
    center: 0    # rad
    amplitude: 0    # rad
    frequency: 0    # Hz
    phase: 0    # rad
    ramp: 0    # s, derived: 1 / frequency
environment:
  g: 9.80665    # m/s^2
  disturbance: [0, 0, 0]    # N
target:
  class: ground
  position: [0, 0, 0]    # m
  velocity: [0, 0, 0]    # m/s
  segments: []
radar:
  beam_half_angle: 0.03490658503988659    # rad
  range_max: 60000    # m
  dead_elevation: 1.0471975511965976    # rad
  dwell: 0    # s
  loss_time: 0.5    # s
  shoot_range: 1500    # m
mission:
  start: search
  track_time: 4    # s
  shot_time: 1    # s
guidance:
  speed_cruise: 250    # m/s
  speed_pursuit: 320    # m/s
  speed_break: 300    # m/s
  speed_min: 80    # m/s
  accel_max: 8    # m/s^2
  speed_tau: 1    # s
  bank_max: 1.3089969389957472    # rad
  roll_rate_max: 0.5235987755982988    # rad/s
  roll_tau: 0.25    # s
  gamma_max: 0.3490658503988659    # rad
  gamma_rate_max: 0.06981317007977318    # rad/s
  gamma_tau: 0.5    # s
  heading_gain: 0.15    # 1/s
  altitude_gain: 0.1    # 1/s
  altitude_min: 300    # m
  orbit_radius: 6000    # m
  orbit_right: true
  break_offset: 0.8726646259971648    # rad
  n_max: 9    # g, derived: aircraft.control.n_max
pointing:
  azimuth:
    center: 0    # rad
    amplitude: 0.9599310885968813    # rad
    frequency: 0.25    # Hz
    phase: 0    # rad
  elevation:
    center: 0    # rad
    amplitude: 0.10471975511965978    # rad
    frequency: 0.07    # Hz
    phase: 0    # rad
  accel_max: 20    # rad/s^2
  blend_min: 0.4    # s
  stabilised: true
solver:
  linear_solver: dense
  rtol: 1e-06    # 1
  atol: 1e-08    # state units
  max_step: 0    # s
output:
  dir: "out/default"
  rate: 200    # Hz
  timeseries: true
  events: true
  summary: true
  plots: true
  frames: false
derived: [servo.azimuth.K_vv, servo.azimuth.K_fv, servo.azimuth.K_gp, servo.azimuth.K_gv, servo.elevation.K_vv, servo.elevation.K_fv, servo.elevation.K_gp, servo.elevation.K_gv, demand.azimuth.ramp, demand.elevation.ramp, guidance.n_max]
