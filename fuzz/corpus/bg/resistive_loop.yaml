# A resistive algebraic loop: U -- R1 -- node(R2 || R3). Two ZCPs (R1-R2, R1-R3), one break
# variable. Closed form: the source current is U / (R1 + R2 R3 / (R2 + R3)).
bondgraph: resistive_loop
parameters: {R1: 10, R2: 20, R3: 30}
elements:
  U:  {type: Se, e: "10 + 2*sin(3*t)"}
  A:  {type: "1"}
  Ra: {type: R, r: R1}
  N:  {type: "0"}
  Rb: {type: R, r: R2}
  Rc: {type: R, r: R3}
bonds:
  - [U, A]
  - [A, Ra]
  - [A, N]
  - [N, Rb]
  - [N, Rc]
outputs: [f(U), e(N), f(Rb), f(Rc)]
