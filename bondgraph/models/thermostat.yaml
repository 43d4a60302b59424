# An RC "heater" switched by a thermostat with hysteresis (the pattern of the servo's mode
# switch): the source is V0 while d(heat) = 1 and 0 while d(heat) = 0; root functions on
# e(C1) - high (rising) and e(C1) - low (falling) flip d(heat) from C (tests/bg/bg_events.c).
bondgraph: thermostat
parameters: {V0: 10, R: 100, C: 1.0e-3}
discrete: {heat: 1}
elements:
  U:  {type: Se, e: "V0*d(heat)"}
  J:  {type: "1"}
  R1: {type: R, r: R}
  C1: {type: C, c: C, q0: 0}
bonds: [[U, J], [J, R1], [J, C1]]
outputs: [e(C1), d(heat)]
