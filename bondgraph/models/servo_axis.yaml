# One servo axis of the scanner as a bond graph (the paper's figure 8, with the position and
# velocity controls of figures 4-7 as signal blocks), on a rigid load inertia J_L with its
# stator fixed: the pure bond-graph counterpart of servo/rig. Defaults are the azimuth axis
# (docs/model.md section 4, docs/servo.md); the elevation axis is the same file with its
# parameters passed by name (bg_model_load_with / --set). The laws are those of servo/src:
# error amplifier PI with back-calculation, power stage clamped at +-V_bus, the position
# loop's virtual rate limit clamp(K_p dth, +-K_v slew_max) and conditional integration, the
# velocity loop with the ramped rate limit, the +-u_max clamp, and the bumpless offset x_b
# that decays on T_bump after a mode switch.
#
# Demands come in through C callbacks: cb(theta_d) (rad), cb(rate_d) (rad/s), cb(g)
# (disturbance estimate, rad/s). The mode switch is the file's own (section events, as
# servo/src/srv_axis.c does it): into velocity mode when the rate demand exceeds the permitted
# rate by hyst, back when it falls hyst below, checked at t = 0 too; at a switch the command
# keeps its value (the bumpless offset xb = u_before - law_after decays on T_bump) and the
# position integral restarts from 0. Discrete variables: mode (0 position, 1 velocity), xb (V),
# t_sw (s). tests/bg/bg_servo.c runs it against servo/rig.
bondgraph: servo_axis
parameters:
  deg: "pi/180"
  K_t: 0.12        # N m/A, GY_2
  R_dc: 1.2        # ohm, winding
  L_a: 2.0e-3      # H
  R_cs: 0.05       # ohm, current sense
  G_cs: 20         # differential amplifier gain
  K_ea: 5          # error amplifier
  T_ea: 5.0e-4     # s
  A_p: 10          # power stage
  V_bus: 48        # V
  aw_ea: "1/(A_p*K_ea)"
  J_m: 6.0e-5      # kg m^2, rotor
  R_vm: 2.0e-5     # N m s/rad, R_6
  k_s: 7.0         # N m/rad, C_1 (motor side)
  c_s: 1.0e-4      # N m s/rad
  N_2: 60          # TF_4
  J_L: 0.7324      # kg m^2, rigid load (gimbal box + antenna about Z_S at epsilon = 0)
  K_p: 110         # V/rad
  K_v: 8           # V s/rad
  K_i: 30          # V/(rad s)
  u_i_max: 3       # V
  T_aw: 0.05       # s
  u_max: 10        # V
  travel: "60*deg"
  rate_max: "120*deg"
  rate_ramp: "10*deg"
  slew_max: rate_max
  e_int: "0.5*deg"
  K_gp: "-K_v"
  K_vv: K_v
  K_fv: "N_2*R_vm*G_cs*R_cs/K_t"
  K_gv: "-(K_vv + K_fv)"
  T_bump: 0.02     # s
  hyst: "3*deg"    # rad/s, hysteresis of the mode switch
discrete: {mode: 0, xb: 0, t_sw: 0}
elements:
  # ---- measurements and demands
  theta_L: {type: integrator, u: "f(W_L)", y0: 0}     # resolver: joint angle, rad
  rate_m:  {type: function, y: "f(J_m)/N_2"}          # tachometer referred to the load
  th_d:    {type: function, y: "min(max(cb(theta_d), -travel), travel)"}
  dth:     {type: function, y: "s(th_d) - s(theta_L)"}
  # ---- position control (figure 6): P with the virtual rate limit, rate term, integral,
  # disturbance feedforward
  u_p:     {type: function, y: "min(max(K_p*s(dth), -K_v*slew_max), K_v*slew_max)"}
  u_mp:    {type: function, y: "s(u_p) + K_v*(cb(rate_d) - s(rate_m)) + s(u_i) + K_gp*cb(g)"}
  # ---- velocity control (figure 4): rate demand limited by the ramped theta_limit
  lim:     {type: function, y: "if(cb(rate_d) == 0, rate_max, rate_max*min(1, max(0, (travel - if(cb(rate_d) > 0, s(theta_L), -s(theta_L)))/rate_ramp)))"}
  w_d:     {type: function, y: "min(max(cb(rate_d), -s(lim)), s(lim))"}
  u_vm:    {type: function, y: "K_vv*(s(w_d) - s(rate_m)) + K_fv*s(w_d) + K_gv*cb(g)"}
  # ---- the command SE_3: the active law plus the bumpless offset, clamped
  x_b:     {type: function, y: "d(xb)*exp(-(t - d(t_sw))/T_bump)"}
  u_raw:   {type: function, y: "if(d(mode) == 0, s(u_mp), s(u_vm)) + s(x_b)"}
  u:       {type: function, y: "min(max(s(u_raw), -u_max), u_max)"}
  # ---- the position integral: conditional gain w(dth), back-calculation that only unwinds,
  # held at +-u_i_max (docs/servo.md, srv_position_integrator_rate)
  ae:      {type: function, y: "abs(s(dth))"}
  slew_a:  {type: function, y: "s(ae)*abs(K_p)/(K_v*slew_max)"}
  w_i:     {type: function, y: "if(s(ae) > e_int, (2 - e_int/s(ae))*e_int/s(ae), 1)*if(s(slew_a) >= 1, 0, if(s(slew_a) > 0.5, 1 - (2*s(slew_a) - 1)^2*(3 - 2*(2*s(slew_a) - 1)), 1))"}
  aw:      {type: function, y: "(s(u) - s(u_raw))/T_aw"}
  fade:    {type: function, y: "min(max(if(s(aw) < 0, s(u_i), -s(u_i))/0.1, 0), 1)"}
  r_i:     {type: function, y: "K_i*s(dth)*s(w_i) + s(fade)*s(aw)"}
  u_i:     {type: integrator, u: "if(d(mode) == 0, if(s(u_i) >= u_i_max, min(s(r_i), 0), if(s(u_i) <= -u_i_max, max(s(r_i), 0), s(r_i))), 0)", y0: 0}
  # ---- current amplifier (figures 9-11): current sensor, PI error amplifier, power stage
  v_cs:    {type: function, y: "G_cs*R_cs*f(J_e)"}
  e_ea:    {type: function, y: "s(u) - s(v_cs)"}
  x_ea:    {type: integrator, u: "s(e_ea) + aw_ea*(e(SE_1) - A_p*s(v_e))", y0: 0}
  v_e:     {type: function, y: "K_ea*(s(e_ea) + s(x_ea)/T_ea)"}
  # the power stage (the paper's TF_1, ratio A_p) drawn from the bus: its clamped output is a
  # modulated effort source on the winding (a signal limit, as in servo/src)
  SE_1:    {type: MSe, e: "min(max(A_p*s(v_e), -V_bus), V_bus)"}
  # ---- power: winding, motor GY_2, rotor J_m with R_6, gearbox C_1 (and its damping), TF_4
  J_e:     {type: "1"}                     # winding current i
  R_dc:    {type: R, r: R_dc}
  R_cs:    {type: R, r: R_cs}
  L_a:     {type: I, i: L_a, p0: 0}
  GY_2:    {type: GY, r: K_t}
  J_w:     {type: "1"}                     # motor rate omega_m
  J_m:     {type: I, i: J_m, p0: 0}
  R_6:     {type: R, r: R_vm}
  Z_s:     {type: "0"}                     # gearbox torque tau_s
  J_d:     {type: "1"}                     # twist rate delta'
  C_1:     {type: C, c: "1/k_s", q0: 0}
  R_s:     {type: R, r: c_s}
  TF_4:    {type: TF, m: "1/N_2"}          # port 1: N_2 omega_L at the gearbox, port 2: omega_L
  W_L:     {type: "1"}                     # load rate omega_L
  I_L:     {type: I, i: J_L, p0: 0}        # the rigid load
events:
  - when: "if(d(mode) == 0, abs(cb(rate_d)) - s(lim) - hyst, -1)"
    direction: up
    initially: true
    set: {mode: 1, xb: "s(u) - s(u_vm)", t_sw: t}
  - when: "if(d(mode) == 1, abs(cb(rate_d)) - s(lim) + hyst, 1)"
    direction: down
    initially: true
    set: {mode: 0, xb: "s(u) - (s(u_mp) - s(u_i))", t_sw: t}
    reset: {u_i: 0}
bonds:
  - [SE_1, J_e]
  - [J_e, R_dc]
  - [J_e, R_cs]
  - [J_e, L_a]
  - [J_e, GY_2]
  - [GY_2, J_w]
  - [J_w, J_m]
  - [J_w, R_6]
  - [J_w, Z_s]
  - [Z_s, J_d]
  - [J_d, C_1]
  - [J_d, R_s]
  - [Z_s, TF_4]
  - {from: TF_4, to: W_L, name: b19}       # the load torque tau_L (bond 19 of the paper)
  - [W_L, I_L]
outputs:
  - {theta_L: "s(theta_L)"}
  - {rate_m: "s(rate_m)"}
  - {u: "s(u)"}
  - {i: "f(J_e)"}
  - {v_m: "e(SE_1)"}
  - {tau_L: "e(b19)"}
  - {omega_m: "f(J_m)"}
  - {delta: "q(C_1)"}
  - {u_i: "s(u_i)"}
  - {u_mp: "s(u_mp)"}
  - {u_vm: "s(u_vm)"}
  - {rate_lim: "s(lim)"}
