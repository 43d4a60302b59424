# A 2-port I field with a full mass matrix, in mixed causality: a force F1 on port 1 and an
# imposed velocity v2 = V0 sin(w t) on port 2, so port 1 is in integral causality (state p1)
# and port 2 in derivative causality. Analytic: v1 = (F1 t - m12 v2) / m1 and the force the
# velocity source must give, F2 = m12 F1 / m1 + (m2 - m12^2 / m1) V0 w cos(w t).
bondgraph: mass_matrix
parameters: {m1: 2.0, m2: 3.0, m12: 0.5, F1: 4.0, V0: 0.2, w: 3.0}
elements:
  F: {type: Se, e: F1}
  A: {type: "1"}
  V: {type: Sf, f: "V0*sin(w*t)"}
  B: {type: "1"}
  M: {type: I, i: [[m1, m12], [m12, m2]]}
bonds:
  - [F, A]
  - {from: A, to: M, name: p1}
  - [V, B]
  - {from: B, to: M, name: p2}
outputs: [f(p1), e(p2), "p(M)[1]", "p(M)[2]"]
