# A pendulum: point mass m on a massless rod of length l, angle th from the downward vertical.
# Cartesian velocities vx = l cos(th) w, vy = l sin(th) w (y up) through two MTFs modulated by
# the angle, which is a signal integrator of w. One mass is in derivative causality (ZCP class 1).
bondgraph: pendulum
parameters: {m: 2.0, l: 0.8, g: 9.80665, th0: 0.3}
elements:
  th: {type: integrator, u: "f(Jw)", y0: th0}   # angle (rad), y' = w
  Jw: {type: "1"}                                # angular velocity w
  Tx: {type: MTF, m: "l*cos(s(th))"}
  Ty: {type: MTF, m: "l*sin(s(th))"}
  Jx: {type: "1"}
  Jy: {type: "1"}
  Mx: {type: I, i: m}
  My: {type: I, i: m}
  W:  {type: Se, e: "-m*g"}                      # weight, along -y
bonds:
  - [Jw, Tx]
  - [Tx, Jx]
  - [Jx, Mx]
  - [Jw, Ty]
  - [Ty, Jy]
  - [Jy, My]
  - [W, Jy]
outputs: ["s(th)", "f(Jw)", "p(Mx)^2/(2*m) + p(My)^2/(2*m) - m*g*l*cos(s(th))"]
