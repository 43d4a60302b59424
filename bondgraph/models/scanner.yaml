# The whole scanner system as one multibond graph (the paper's figures 2, 3, 5, 7 and 8 and its
# sections III and IV), for the general engine: the aircraft as a free rigid body, the gimbal box
# turning in azimuth about z_S and the antenna in elevation about y_G (both with offset centres of
# gravity), the two servo chains with their position and velocity controls, the aircraft's
# attitude and translation PD controls. Equations and parameters: docs/model.md; the drawing and
# the analysis (ZCPs, break variables): docs/bondgraph-scanner.md.
#
# Formulation. Angular velocities in each body's frame (B, G, A), each body's inertia tensor an I
# field with the Euler junction structure (an MGY with [p x]/2, rigid_body_mb.yaml). The
# gimbal's and the antenna's rates are partly fixed by their joints: their fields have one port
# per component on scalar 1-junctions (W_Gx.., W_Ax..), the 3-D MTFs and MGYs reach them through
# splits, and only the joint-axis component goes through the 0-junction of the relative angular
# velocity (theta_21 for azimuth with bond 19, theta_22 for elevation with bond 119). Linear
# velocities of the three centres of gravity in N (the inertial frame), where weight, drag and
# the control force act; each body's CG velocity is the pivot's plus the MTF of its skew offset.
#
# Inputs (C callbacks, bg_model_set_callback before bg_model_analyze): per servo axis
# cb(az_theta_d), cb(az_rate_d), cb(az_g) and cb(el_...) (joint-frame demand in rad, rad/s, and
# the disturbance estimate in rad/s); the flight demand cb(x_d_x) .. cb(x_d_z), cb(v_d_x) ..,
# cb(a_d_x) .., the attitude demand cb(eta_d_phi), cb(eta_d_theta), cb(eta_d_psi) with
# cb(eta_d_dot_*) and cb(eta_d_ddot_*); the disturbance force cb(dist_x) .. cb(dist_z) (N).
# Discrete variables (bg_sim_set_discrete, then bg_sim_reset): az_mode, el_mode (0 position,
# 1 velocity), az_xb, az_t_sw, el_xb, el_t_sw (the bumpless offset and the switch time),
# aircraft_control (1 on, 0 off: a torque-free, force-free aircraft).
# The two servo axes are servo_axis.yaml, included twice (prefixes az_ and el_; the elevation
# axis with its own parameters): their parameters are az_K_t, el_K_p, ...
bondgraph: scanner
parameters:
  deg: "pi/180"
  g: 9.80665
  # aircraft (docs/model.md section 2)
  m_B: 9295
  Ixx: 12875
  Iyy: 75674
  Izz: 85552
  Jxz: 1331          # integral of x z dm: the tensor's xz entry is -Jxz
  c_d: 120           # N s/m, R_13
  # gimbal box
  m_G: 12
  cGx: -0.05
  cGy: 0
  cGz: 0.04
  JGxx: 0.25
  JGyy: 0.30
  JGzz: 0.35
  # antenna
  m_A: 9
  cAx: 0.06
  cAy: 0
  cAz: 0.01
  JAxx: 0.60
  JAyy: 0.32
  JAzz: 0.32
  # scanner position in B
  rSx: 5.8
  rSy: 0
  rSz: 0.4
  # aircraft controls (docs/model.md section 5, docs/scene-format.md)
  attitude_wn: 1.5
  attitude_zeta: 0.8
  translation_wn: 0.3
  translation_zeta: 0.9
  n_max: 9
  # initial state: position (m), velocity (m/s) in N, Cardan angles (rad), body rates (rad/s),
  # joint angles (rad); the joints start at rest relative to the aircraft
  x0: 0
  y0: 0
  z0: 0
  vx0: 0
  vy0: 0
  vz0: 0
  phi0: 0
  theta0: 0
  psi0: 0
  p0: 0
  q0: 0
  r0: 0
  alpha0: 0
  epsilon0: 0
  # aircraft initial momenta: J_B omega_0 (the tensor with -Jxz), m_B v_0
  hB1: "Ixx*p0 - Jxz*r0"
  hB2: "Iyy*q0"
  hB3: "-Jxz*p0 + Izz*r0"
  # gimbal and antenna at rest relative to the aircraft: omega_G = Rz(alpha0)^T omega_B0,
  # omega_A = Ry(epsilon0)^T omega_G (the components in derivative causality are checked
  # against these, the joint-axis ones start from them)
  wG1: "cos(alpha0)*p0 + sin(alpha0)*q0"
  wG2: "-sin(alpha0)*p0 + cos(alpha0)*q0"
  wG3: r0
  wA1: "cos(epsilon0)*wG1 - sin(epsilon0)*wG3"
  wA2: wG2
  wA3: "sin(epsilon0)*wG1 + cos(epsilon0)*wG3"
discrete: {aircraft_control: 1}   # each servo axis brings its own: az_mode, az_xb, az_t_sw, el_...
elements:
  # ==== aircraft (figure 2): rotation in B with the Euler junction structure
  W_B:  {type: "1"}                                        # omega_B = (p, q, r)
  I_B:  {type: I, i: [[Ixx, 0, "-Jxz"], [0, Iyy, 0], ["-Jxz", 0, Izz]], p0: [hB1, hB2, hB3]}
  GY_B: {type: MGY, r: "skew(p(I_B)/2)"}                   # omega x (J omega)
  eta:  {type: integrator, u: "mul(mat3(s(W)), f(W_B))", y0: [phi0, theta0, psi0]}
  # the frame changes, each computed once as a 9-entry signal (row-major) and reused
  W:    {type: function, y: "cardan_rates(s(eta)[1], s(eta)[2])"}   # eta' = W omega_B
  R_NB: {type: function, y: "Rzyx(s(eta)[3], s(eta)[2], s(eta)[1])"}
  R_NG: {type: function, y: "mul(mat3(s(R_NB)), Rz(s(alpha)))"}
  R_NA: {type: function, y: "mul(mat3(s(R_NG)), Ry(s(epsilon)))"}
  # attitude PD through GY_15..GY_17 (one per Cardan angle) and the transformation tau = W^T Q
  eta_dot: {type: function, y: "mul(mat3(s(W)), f(W_B))"}
  SF_15: {type: MSf, f: "d(aircraft_control)*(cb(eta_d_ddot_phi) + attitude_wn^2*(cb(eta_d_phi) - s(eta)[1]) + 2*attitude_zeta*attitude_wn*(cb(eta_d_dot_phi) - s(eta_dot)[1]))"}
  SF_16: {type: MSf, f: "d(aircraft_control)*(cb(eta_d_ddot_theta) + attitude_wn^2*(cb(eta_d_theta) - s(eta)[2]) + 2*attitude_zeta*attitude_wn*(cb(eta_d_dot_theta) - s(eta_dot)[2]))"}
  SF_16b: {type: MSf, f: "d(aircraft_control)*(cb(eta_d_ddot_psi) + attitude_wn^2*atan2(sin(cb(eta_d_psi) - s(eta)[3]), cos(cb(eta_d_psi) - s(eta)[3])) + 2*attitude_zeta*attitude_wn*(cb(eta_d_dot_psi) - s(eta_dot)[3]))"}
  # Q_phi = I_xx (...) and so on; the ratios are negative because the torque enters W_B
  # through btau, a bond pointing out of it (port 1 of MTF_22 takes the body rates)
  GY_15: {type: GY, r: "-Ixx"}
  GY_16: {type: GY, r: "-Iyy"}
  GY_17: {type: GY, r: "-Izz"}
  S_Q:  {type: split}                                      # (Q_phi, Q_theta, Q_psi)
  MTF_22: {type: MTF, m: "mat3(s(W))"}                      # eta' = W omega, tau = W^T Q
  # ---- translation in N: I_9 the aircraft mass on the 1-junction I_27 of its CG velocity
  I_27: {type: "1"}
  I_9:  {type: I, i: [[m_B, 0, 0], [0, m_B, 0], [0, 0, m_B]], p0: ["m_B*vx0", "m_B*vy0", "m_B*vz0"]}
  SE_7: {type: MSe, e: ["cb(dist_x)", "cb(dist_y)", "m_B*g + cb(dist_z)"]}   # weight and disturbance
  R_13: {type: R, r: [[c_d, 0, 0], [0, c_d, 0], [0, 0, c_d]]}               # drag
  pos:  {type: integrator, u: ["f(I_27)[1]", "f(I_27)[2]", "f(I_27)[3]"], y0: [x0, y0, z0]}
  # translational PD through SF_17 and GY_18 (ratio m_B): the commanded acceleration, holding
  # the weight, its magnitude limited to n_max g
  a_c:  {type: function, y: ["cb(a_d_x) + translation_wn^2*(cb(x_d_x) - s(pos)[1]) + 2*translation_zeta*translation_wn*(cb(v_d_x) - f(I_27)[1])", "cb(a_d_y) + translation_wn^2*(cb(x_d_y) - s(pos)[2]) + 2*translation_zeta*translation_wn*(cb(v_d_y) - f(I_27)[2])", "cb(a_d_z) + translation_wn^2*(cb(x_d_z) - s(pos)[3]) + 2*translation_zeta*translation_wn*(cb(v_d_z) - f(I_27)[3]) - g"]}
  a_n:  {type: function, y: "sqrt(s(a_c)[1]^2 + s(a_c)[2]^2 + s(a_c)[3]^2)"}
  SF_17: {type: MSf, f: ["d(aircraft_control)*s(a_c)[1]*min(1, n_max*g/max(s(a_n), 1e-9))", "d(aircraft_control)*s(a_c)[2]*min(1, n_max*g/max(s(a_n), 1e-9))", "d(aircraft_control)*s(a_c)[3]*min(1, n_max*g/max(s(a_n), 1e-9))"]}
  GY_18: {type: GY, r: [[m_B, 0, 0], [0, m_B, 0], [0, 0, m_B]]}
  # ---- the scanner pivot: v_S = v_B + R_NB (omega_B x r_S), forces of both bodies summed
  MTF_19: {type: MTF, m: "mul(mat3(s(R_NB)), T(skew([rSx, rSy, rSz])))"}
  Z_S:  {type: "0"}
  V_S:  {type: "1"}
  # ==== gimbal box (figure 2): omega_G = Rz(alpha)^T omega_B + alpha' z_G
  alpha: {type: integrator, u: "f(b19)", y0: alpha0}
  MTF_18: {type: MTF, m: "T(Rz(s(alpha)))", orthogonal: true}
  S_18: {type: split}                                      # (x, y) to the field, z to theta_21
  theta_21: {type: "0"}                                    # relative rate about z_S: bond 19
  W_Gx: {type: "1"}
  W_Gy: {type: "1"}
  W_Gz: {type: "1"}
  I_G:  {type: I, i: [[JGxx, 0, 0], [0, JGyy, 0], [0, 0, JGzz]], p0: ["JGxx*wG1", "JGyy*wG2", "JGzz*wG3"]}
  S_G1: {type: split}
  S_G2: {type: split}
  S_G3: {type: split}
  S_G4: {type: split}
  GY_G: {type: MGY, r: "skew(p(I_G)/2)"}
  # CG offset c_G: v_G = v_S + R_NG (omega_G x c_G), R_NG = R_NB Rz(alpha)
  MTF_23: {type: MTF, m: "mul(mat3(s(R_NG)), T(skew([cGx, cGy, cGz])))"}
  Z_G:  {type: "0"}
  V_G:  {type: "1"}
  M_G:  {type: I, i: [[m_G, 0, 0], [0, m_G, 0], [0, 0, m_G]]}
  SE_G: {type: Se, e: [0, 0, "m_G*g"]}
  # ==== antenna (figure 2): omega_A = Ry(epsilon)^T omega_G + epsilon' y_A
  epsilon: {type: integrator, u: "f(b119)", y0: epsilon0}
  MTF_20: {type: MTF, m: "T(Ry(s(epsilon)))", orthogonal: true}
  S_20: {type: split}
  theta_22: {type: "0"}                                    # relative rate about y_G: bond 119
  W_Ax: {type: "1"}
  W_Ay: {type: "1"}
  W_Az: {type: "1"}
  I_A:  {type: I, i: [[JAxx, 0, 0], [0, JAyy, 0], [0, 0, JAzz]], p0: ["JAxx*wA1", "JAyy*wA2", "JAzz*wA3"]}
  S_A1: {type: split}
  S_A2: {type: split}
  S_A3: {type: split}
  GY_A: {type: MGY, r: "skew(p(I_A)/2)"}
  MTF_25: {type: MTF, m: "mul(mat3(s(R_NA)), T(skew([cAx, cAy, cAz])))"}
  Z_A:  {type: "0"}
  V_A:  {type: "1"}
  M_A:  {type: I, i: [[m_A, 0, 0], [0, m_A, 0], [0, 0, m_A]]}
  SE_A: {type: Se, e: [0, 0, "m_A*g"]}
bonds:
  # aircraft rotation
  - {from: W_B, to: I_B, dim: 3}
  - {from: W_B, to: GY_B, dim: 3, name: gB1}
  - {from: GY_B, to: W_B, dim: 3, name: gB2}
  # attitude control: three flow sources, GY_15..17, a split, the Cardan MTF
  - {from: W_B, to: MTF_22, dim: 3, name: btau}
  - {from: MTF_22, to: S_Q, dim: 3, name: bQ}
  - [S_Q, GY_15]
  - [S_Q, GY_16]
  - [S_Q, GY_17]
  - [GY_15, SF_15]
  - [GY_16, SF_16]
  - [GY_17, SF_16b]
  # aircraft translation
  - {from: I_27, to: I_9, dim: 3}
  - {from: SE_7, to: I_27, dim: 3, name: bSE7}
  - {from: I_27, to: R_13, dim: 3, name: bR13}
  - {from: SF_17, to: GY_18, dim: 3, name: bSF17}
  - {from: GY_18, to: I_27, dim: 3, name: bGY18}
  # the pivot
  - {from: W_B, to: MTF_19, dim: 3, name: brS}
  - {from: MTF_19, to: Z_S, dim: 3, name: brS2}
  - {from: I_27, to: Z_S, dim: 3, name: bvB}
  - {from: Z_S, to: V_S, dim: 3, name: bvS}
  # gimbal rotation: omega_B through MTF_18, (x, y) straight to the field's junctions, z
  # through theta_21 where bond 19 brings the azimuth torque
  - {from: W_B, to: MTF_18, dim: 3, name: b18a}
  - {from: MTF_18, to: S_18, dim: 3, name: b18b}
  - {from: S_18, to: W_Gx, name: bGx}
  - {from: S_18, to: W_Gy, name: bGy}
  - {from: S_18, to: theta_21, name: bGz}
  - {from: theta_21, to: W_Gz, name: b21}
  - {from: W_Gx, to: I_G, name: iGx}
  - {from: W_Gy, to: I_G, name: iGy}
  - {from: W_Gz, to: I_G, name: iGz}
  # the gimbal's Euler junction structure
  - [W_Gx, S_G1]
  - [W_Gy, S_G1]
  - [W_Gz, S_G1]
  - {from: S_G1, to: GY_G, dim: 3, name: gG1}
  - {from: GY_G, to: S_G2, dim: 3, name: gG2}
  - [S_G2, W_Gx]
  - [S_G2, W_Gy]
  - [S_G2, W_Gz]
  # omega_G to the gimbal CG (MTF_23) and to the antenna (MTF_20)
  - [W_Gx, S_G3]
  - [W_Gy, S_G3]
  - [W_Gz, S_G3]
  - {from: S_G3, to: MTF_23, dim: 3, name: bcG}
  - {from: MTF_23, to: Z_G, dim: 3, name: bcG2}
  - {from: V_S, to: Z_G, dim: 3, name: bvSG}
  - {from: Z_G, to: V_G, dim: 3, name: bvG}
  - {from: V_G, to: M_G, dim: 3}
  - {from: SE_G, to: V_G, dim: 3, name: bgG}
  - [W_Gx, S_G4]
  - [W_Gy, S_G4]
  - [W_Gz, S_G4]
  - {from: S_G4, to: MTF_20, dim: 3, name: b20a}
  - {from: MTF_20, to: S_20, dim: 3, name: b20b}
  # antenna rotation: (x, z) straight to the field, y through theta_22 with bond 119
  - {from: S_20, to: W_Ax, name: bAx}
  - {from: S_20, to: theta_22, name: bAy}
  - {from: S_20, to: W_Az, name: bAz}
  - {from: theta_22, to: W_Ay, name: b22}
  - {from: W_Ax, to: I_A, name: iAx}
  - {from: W_Ay, to: I_A, name: iAy}
  - {from: W_Az, to: I_A, name: iAz}
  - [W_Ax, S_A1]
  - [W_Ay, S_A1]
  - [W_Az, S_A1]
  - {from: S_A1, to: GY_A, dim: 3, name: gA1}
  - {from: GY_A, to: S_A2, dim: 3, name: gA2}
  - [S_A2, W_Ax]
  - [S_A2, W_Ay]
  - [S_A2, W_Az]
  - [W_Ax, S_A3]
  - [W_Ay, S_A3]
  - [W_Az, S_A3]
  - {from: S_A3, to: MTF_25, dim: 3, name: bcA}
  - {from: MTF_25, to: Z_A, dim: 3, name: bcA2}
  - {from: V_S, to: Z_A, dim: 3, name: bvSA}
  - {from: Z_A, to: V_A, dim: 3, name: bvA}
  - {from: V_A, to: M_A, dim: 3}
  - {from: SE_A, to: V_A, dim: 3, name: bgA}
# ==== the two servo axes (paper IV, figure 8): servo_axis.yaml's elements under a prefix, its
# load (W_L, I_L) left out and its bond 19 joined to the joint's 0-junction, its resolver angle
# theta_L replaced by the joint angle
include:
  - file: servo_axis.yaml
    prefix: az_
    replace: {theta_L: alpha, W_L: theta_21, I_L: ~, b19: b19}
  - file: servo_axis.yaml
    prefix: el_
    parameters: {K_t: 0.10, R_dc: 1.4, L_a: 1.8e-3, J_m: 4.5e-5, k_s: 6.0, N_2: 50, K_p: 700,
                 K_v: 24, K_i: 300, u_i_max: 8}
    replace: {theta_L: epsilon, W_L: theta_22, I_L: ~, b19: b119}
outputs:
  - {x: "s(pos)[1]"}
  - {y: "s(pos)[2]"}
  - {z: "s(pos)[3]"}
  - {vx: "f(I_27)[1]"}
  - {vy: "f(I_27)[2]"}
  - {vz: "f(I_27)[3]"}
  - {psi: "s(eta)[3]"}
  - {theta: "s(eta)[2]"}
  - {phi: "s(eta)[1]"}
  - {p: "f(W_B)[1]"}
  - {q: "f(W_B)[2]"}
  - {r: "f(W_B)[3]"}
  - {alpha: "s(alpha)"}
  - {epsilon: "s(epsilon)"}
  - {alpha_dot: "f(b19)"}
  - {epsilon_dot: "f(b119)"}
  - {alpha_tach: "s(az_rate_m)"}
  - {epsilon_tach: "s(el_rate_m)"}
  - {alpha_d: "s(az_th_d)"}
  - {epsilon_d: "s(el_th_d)"}
  - {alpha_error: "s(az_dth)"}
  - {epsilon_error: "s(el_dth)"}
  - {alpha_rate_d: "cb(az_rate_d)"}
  - {epsilon_rate_d: "cb(el_rate_d)"}
  - {i_az: "f(az_J_e)"}
  - {i_el: "f(el_J_e)"}
  - {u_az: "s(az_u)"}
  - {u_el: "s(el_u)"}
  - {v_m_az: "e(az_SE_1)"}
  - {v_m_el: "e(el_SE_1)"}
  - {tau_az: "e(b19)"}
  - {tau_el: "e(b119)"}
  - {g_az: "cb(az_g)"}
  - {g_el: "cb(el_g)"}
  - {omega_m_az: "f(az_J_m)"}
  - {omega_m_el: "f(el_J_m)"}
  - {u_i_az: "s(az_u_i)"}
  - {u_i_el: "s(el_u_i)"}
  - {wGx: "f(W_Gx)"}
  - {wGy: "f(W_Gy)"}
  - {wGz: "f(W_Gz)"}
  - {wAx: "f(W_Ax)"}
  - {wAy: "f(W_Ay)"}
  - {wAz: "f(W_Az)"}
  - {vGx: "f(V_G)[1]"}
  - {vGy: "f(V_G)[2]"}
  - {vGz: "f(V_G)[3]"}
  - {vAx: "f(V_A)[1]"}
  - {vAy: "f(V_A)[2]"}
  - {vAz: "f(V_A)[3]"}
  - {P_in_az: "e(az_SE_1)*f(az_J_e)"}
  - {P_in_el: "e(el_SE_1)*f(el_J_e)"}
  - {az_u_mp: "s(az_u_mp)"}
  - {az_u_vm: "s(az_u_vm)"}
  - {az_u_i: "s(az_u_i)"}
  - {az_rate_lim: "s(az_lim)"}
  - {el_u_mp: "s(el_u_mp)"}
  - {el_u_vm: "s(el_u_vm)"}
  - {el_u_i: "s(el_u_i)"}
  - {el_rate_lim: "s(el_lim)"}
