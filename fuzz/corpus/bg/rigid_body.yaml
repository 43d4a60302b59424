# A torque-free rigid body as an Euler junction structure: three 1-junctions (body rates),
# three I elements (principal inertias), a ring of three MGYs with moduli p1, p2, p3:
# p' = p x w. The intermediate axis (2) is unstable: w2 flips sign.
bondgraph: rigid_body
parameters: {J1: 1.0, J2: 2.0, J3: 3.0, w10: 0.01, w20: 1.0, w30: 0.01}
elements:
  w1: {type: "1"}
  w2: {type: "1"}
  w3: {type: "1"}
  I1: {type: I, i: J1, p0: "J1*w10"}
  I2: {type: I, i: J2, p0: "J2*w20"}
  I3: {type: I, i: J3, p0: "J3*w30"}
  G1: {type: MGY, r: "p(I1)"}
  G2: {type: MGY, r: "p(I2)"}
  G3: {type: MGY, r: "p(I3)"}
bonds:
  - [w1, I1]
  - [w2, I2]
  - [w3, I3]
  - [w2, G1]
  - [G1, w3]
  - [w3, G2]
  - [G2, w1]
  - [w1, G3]
  - [G3, w2]
outputs: [f(I1), f(I2), f(I3), "p(I1)^2 + p(I2)^2 + p(I3)^2"]
