# Two inertias geared without compliance: J2 is in derivative causality (ZCP class 1).
# With a constant torque T: omega_1 = T t / (J1 + n^2 J2).
bondgraph: geared
parameters: {T: 0.5, J1: 2.0e-3, J2: 0.8, n: 0.05}
elements:
  M:  {type: Se, e: T}
  A:  {type: "1"}          # omega_1
  J1: {type: I, i: J1}
  G:  {type: TF, m: n}     # omega_2 = n omega_1, tau_1 = n tau_2
  B:  {type: "1"}          # omega_2
  J2: {type: I, i: J2}
bonds:
  - [M, A]
  - [A, J1]
  - [A, G]
  - [G, B]
  - [B, J2]
outputs: [f(J1), f(J2), e(J2)]
