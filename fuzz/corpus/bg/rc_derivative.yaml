# An RC circuit with the capacitor's causality fixed to derivative by the user: a ZCP between
# a storage element in derivative causality and a resistor (class 3). The loop is opened with
# one break variable whose derivative enters the residual (a differential unknown), so the
# DAE stays exact: e_C = U - R C e_C'. With U constant and e_C(0) = 0: e_C = U (1 - exp(-t/RC)).
bondgraph: rc_derivative
parameters: {R: 100, C: 1.0e-3, U0: 10}
elements:
  U:  {type: Se, e: U0}
  J:  {type: "1"}
  R1: {type: R, r: R}
  C1: {type: C, c: C, causality: derivative}
bonds:
  - [U, J]
  - [J, R1]
  - [J, C1]
outputs: [e(C1), f(J)]
