# DC motor with an inertial load, viscous friction and a constant load torque.
# Electrical: V = Ra i + La i' + K w;  mechanical: J w' = K i - b w - TL.
bondgraph: dc_motor
parameters: {V: 24, Ra: 1.2, La: 2.0e-3, K: 0.12, Jm: 6.0e-5, b: 2.0e-5, Jl: 4.0e-4, TL: 0.05}
elements:
  V0: {type: Se, e: V}
  Je: {type: "1"}                 # current i
  Ra: {type: R, r: Ra}
  La: {type: I, i: La}
  K:  {type: GY, r: K}            # tau = K i, e_b = K w
  Jw: {type: "1"}                 # rotor speed w
  Jr: {type: I, i: "Jm + Jl"}     # rotor and load on one shaft
  Bv: {type: R, r: b}
  TL: {type: Se, e: "-TL"}        # load torque, opposing
bonds:
  - [V0, Je]
  - [Je, Ra]
  - [Je, La]
  - [Je, K]
  - {from: K, to: Jw, name: bK}
  - [Jw, Jr]
  - [Jw, Bv]
  - [TL, Jw]
outputs: [f(La), f(Jr), e(bK)]
