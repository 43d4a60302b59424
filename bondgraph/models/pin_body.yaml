# A rigid body with a full inertia tensor on a pin joint about z_G, the frame fixed: the
# components of one body's angular velocity in different causalities. The pin fixes the
# rates about x and y (Sf = 0: those ports of the inertia field are in derivative causality
# and their efforts are the joint's reaction torques); about z a torque T drives it (that port
# stays in integral causality). The inertia field has one scalar port per component; the
# Euler junction structure (the MGY [p x]/2 of rigid_body_mb.yaml) works on 3-D bonds, joined
# to the scalar junctions by splits. Closed form (tests/bg/bg_multibond.c): w = T t / Jzz,
# reaction torques (Jxz w' - Jyz w^2, Jyz w' + Jxz w^2).
bondgraph: pin_body
parameters: {Jxx: 0.25, Jyy: 0.30, Jzz: 0.35, Jxy: 0.01, Jxz: 0.02, Jyz: -0.03, T: 0.7}
elements:
  IG: {type: I, i: [[Jxx, Jxy, Jxz], [Jxy, Jyy, Jyz], [Jxz, Jyz, Jzz]]}
  Wx: {type: "1"}
  Wy: {type: "1"}
  Wz: {type: "1"}
  Px: {type: Sf, f: 0}       # the pin: no rotation about x
  Py: {type: Sf, f: 0}       # nor about y
  Tz: {type: Se, e: T}       # drive torque about the pin axis
  S1: {type: split}          # three scalar rates -> one 3-D bond into the MGY
  S2: {type: split}          # and back
  G:  {type: MGY, r: "skew(p(IG)/2)"}
bonds:
  - {from: Wx, to: IG, name: ix}
  - {from: Wy, to: IG, name: iy}
  - {from: Wz, to: IG, name: iz}
  - {from: Px, to: Wx, name: jx}
  - {from: Py, to: Wy, name: jy}
  - {from: Tz, to: Wz, name: jz}
  - [Wx, S1]
  - [Wy, S1]
  - [Wz, S1]
  - {from: S1, to: G, dim: 3, name: g1}
  - {from: G, to: S2, dim: 3, name: g2}
  - [S2, Wx]
  - [S2, Wy]
  - [S2, Wz]
outputs: [f(Wz), e(jx), e(jy), "f(ix)", "f(iy)"]
