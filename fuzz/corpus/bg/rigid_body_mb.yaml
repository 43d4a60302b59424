# The torque-free rigid body with multibonds: one 3-D 1-junction (body rates w), a 3-port
# I field with a full inertia tensor J = Q diag(1, 2, 3) Q^T (principal axes turned 30 deg
# about z), and the Euler junction structure as one MGY on the junction whose ratio is the
# skew matrix [p x] / 2 of the momentum: the junction then adds (R - R^T) w = p x w, so
# p' = p x w (Euler's equations). Same motion as rigid_body.yaml seen in a turned frame.
bondgraph: rigid_body_mb
parameters:
  c: "cos(pi/6)"
  s: "sin(pi/6)"
  J11: "c*c*1 + s*s*2"
  J12: "c*s*(1 - 2)"
  J22: "s*s*1 + c*c*2"
  J33: 3
  # principal rates (0.01, 1, 0.01): p0 = Q diag(1, 2, 3) (0.01, 1, 0.01)
  p10: "c*0.01 - s*2"
  p20: "s*0.01 + c*2"
  p30: 0.03
elements:
  W: {type: "1"}
  I: {type: I, i: [[J11, J12, 0], [J12, J22, 0], [0, 0, J33]], p0: [p10, p20, p30]}
  G: {type: MGY, r: [["0", "-p(I)[3]/2", "p(I)[2]/2"],
                     ["p(I)[3]/2", "0", "-p(I)[1]/2"],
                     ["-p(I)[2]/2", "p(I)[1]/2", "0"]]}
bonds:
  - {from: W, to: I, dim: 3}
  - {from: W, to: G, dim: 3, name: g1}
  - {from: G, to: W, dim: 3, name: g2}
outputs: ["f(I)[1]", "f(I)[2]", "f(I)[3]", "p(I)[1]^2 + p(I)[2]^2 + p(I)[3]^2"]
