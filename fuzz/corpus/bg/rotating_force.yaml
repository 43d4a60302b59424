# A point mass in the plane pushed by a force fixed in a frame turning at a constant rate:
# a 2-D multibond MTF whose matrix is the rotation R(w t) (v_N = R v_B), declared orthogonal so
# that the causality the mass imposes (flow in at port 2) can use R^T as its inverse.
# Analytic: v_N(t) = F / (m w) (sin w t, 1 - cos w t).
bondgraph: rotating_force
parameters: {m: 2.0, F: 3.0, w: 5.0}
elements:
  U: {type: Se, e: [F, 0]}          # N, in the turning frame B
  A: {type: "1"}                     # velocity in B
  R: {type: MTF, m: [["cos(w*t)", "-sin(w*t)"], ["sin(w*t)", "cos(w*t)"]], orthogonal: true}
  B: {type: "1"}                     # velocity in N
  M: {type: I, i: m, p0: [0, 0]}
bonds:
  - {from: U, to: A, dim: 2}
  - {from: A, to: R, dim: 2}
  - {from: R, to: B, dim: 2}
  - {from: B, to: M, dim: 2}
outputs: ["f(M)[1]", "f(M)[2]", "f(A)[1]", "f(A)[2]"]
