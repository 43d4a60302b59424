# Geared inertias without compliance, in two dimensions: a 2-D torque source on an inertia
# field J1, a constant 2x2 gear matrix M (w2 = M w1, tau1 = M^T tau2) and a full inertia field
# J2, which ends in derivative causality: one class-1 ZCP (reported once, not per component).
# With a constant torque T: w1 = (J1 + M^T J2 M)^-1 T t.
bondgraph: geared_mb
parameters: {T1: 0.5, T2: -0.2, a1: 2.0e-3, a2: 3.0e-3}
elements:
  M0: {type: Se, e: [T1, T2]}
  A:  {type: "1"}
  J1: {type: I, i: [[a1, 0], [0, a2]]}
  G:  {type: TF, m: [[0.05, 0.01], [-0.02, 0.04]]}
  B:  {type: "1"}
  J2: {type: I, i: [[0.8, 0.1], [0.1, 0.5]]}
bonds:
  - {from: M0, to: A, dim: 2}
  - {from: A, to: J1, dim: 2}
  - {from: A, to: G, dim: 2}
  - {from: G, to: B, dim: 2}
  - {from: B, to: J2, dim: 2}
outputs: ["f(J1)[1]", "f(J1)[2]", "f(J2)[1]", "f(J2)[2]"]
