# The scansim bg commands end to end (run by ctest as bg_cli): simulate writes bg.csv with the
# columns named exactly as in the file and a non-empty bg.png; analyze --json has the keys the
# issue asks for; equations and dot print what they should; bad input exits with 2 and names
# file and line.
set(CLI_TEST bg_cli)
include(${CMAKE_CURRENT_LIST_DIR}/../cli_script_lib.cmake)

file(REMOVE_RECURSE ${OUT})
run(${SCANSIM} bg simulate ${SRC}/bondgraph/models/rlc.yaml --until 0.04 --rtol 1e-9 --atol 1e-11 --out ${OUT})
expect("simulate failed" rc EQUAL 0)
file(STRINGS ${OUT}/bg.csv lines)
list(GET lines 0 header)
expect("CSV header is '${header}'" header STREQUAL "t,e(R1),f(L1),q(C1),p(L1),E_stored,P_dissipated")
list(LENGTH lines n)
expect("expected 1001 rows, got ${n} lines" n EQUAL 1002)
file(SIZE ${OUT}/bg.png png)
expect("bg.png is ${png} bytes" png GREATER 10000)

run(${SCANSIM} bg analyze ${SRC}/bondgraph/models/caps_series.yaml --json)
expect("analyze --json failed" rc EQUAL 0)
foreach(key states derivative_causality zcps class ends bonds break_variables dae differential algebraic)
  string(FIND "${out}" "\"${key}\"" at)
  expect("key ${key} missing from analyze --json" NOT at EQUAL -1)
endforeach()
string(FIND "${out}" "\"ends\": [\"Ca\", \"Cb\"]" at)
expect("the ZCP between Ca and Cb is missing" NOT at EQUAL -1)
# the ZCP entry's own bonds (not the top-level "bonds" array): cut out the "zcps" list
string(FIND "${out}" "\"zcps\": [" z0)
string(FIND "${out}" "\"zcps_truncated\"" z1)
expect("no zcps list before zcps_truncated" z0 GREATER -1 AND z1 GREATER z0)
math(EXPR zl "${z1} - ${z0}")
string(SUBSTRING "${out}" ${z0} ${zl} zcps)
string(FIND "${zcps}" "\"ends\": [\"Ca\", \"Cb\"], \"causality\": [\"integral\", \"derivative\"], \"bonds\": [\"b2\", \"b3\"]}" at)
expect("the ZCP entry does not list its bonds b2, b3: ${zcps}" NOT at EQUAL -1)

# a bond pointing out of an R, C or I: accepted (law as written) with a warning naming file,
# line, element and bond
file(WRITE ${OUT}/msd_rev.yaml "bondgraph: msd_rev\nparameters: {m: 2.0, k: 8.0, b: 0.5, F: 1.0}\nelements:\n  F0: {type: Se, e: F}\n  J:  {type: \"1\"}\n  M:  {type: I, i: m, p0: 0}\n  K:  {type: C, c: \"1/k\", q0: 0}\n  B:  {type: R, r: b}\nbonds:\n  - [F0, J]\n  - [M, J]\n  - [J, K]\n  - [J, B]\n")
run(${SCANSIM} bg analyze ${OUT}/msd_rev.yaml)
expect("analyze of a reversed bond should succeed (got ${rc})" rc EQUAL 0)
string(FIND "${err}" "msd_rev.yaml:11: M: warning: bond b2 [M, J] points out of the I element" at)
expect("no warning naming file, line, element and bond" NOT at EQUAL -1)
run(${SCANSIM} bg analyze ${SRC}/bondgraph/models/rlc.yaml)
string(FIND "${err}" "warning" at)
expect("rlc.yaml should give no warning" at EQUAL -1)

# the text analysis says that Cb's q0 (derivative causality) is not a free initial value
run(${SCANSIM} bg analyze ${SRC}/bondgraph/models/caps_series.yaml)
expect("analyze failed" rc EQUAL 0)
string(FIND "${out}" "with q0/p0 given: Cb (not free initial values" at)
expect("no note on Cb's q0 in derivative causality" NOT at EQUAL -1)

run(${SCANSIM} bg equations ${SRC}/bondgraph/models/resistive_loop.yaml)
expect("equations failed" rc EQUAL 0)
string(FIND "${out}" "0 = f_b2 - f_b2*" at)
expect("the break-variable constraint is missing" NOT at EQUAL -1)

run(${SCANSIM} bg dot ${SRC}/bondgraph/models/geared.yaml)
expect("dot failed" rc EQUAL 0)
string(FIND "${out}" "digraph" at)
expect("not a digraph" at EQUAL 0)
string(FIND "${out}" "color=red" at)
expect("no ZCP highlighted" NOT at EQUAL -1)

file(WRITE ${OUT}/bad.yaml "bondgraph: bad\nelements:\n  U: {type: Se, e: 10}\nbonds:\n  - [U, X]\n")
run(${SCANSIM} bg analyze ${OUT}/bad.yaml)
expect("bad input should exit 2 (got ${rc})" rc EQUAL 2)
string(FIND "${err}" "bad.yaml:5: X:" at)
expect("the message does not name file, line and element" NOT at EQUAL -1)

# --set overrides a parameter (geared inertias: omega_1(1 s) = T / (J1 + n^2 J2) = 100 rad/s
# with T = 1, n = 0.1); an unknown parameter is an error
run(${SCANSIM} bg simulate ${SRC}/bondgraph/models/geared.yaml --until 1 --set T=1 --set n=0.1 --out ${OUT}/set)
expect("simulate --set failed" rc EQUAL 0)
file(STRINGS ${OUT}/set/bg.csv lines)
list(GET lines -1 last)
string(REPLACE "," ";" last "${last}")
list(GET last 1 w1)
string(SUBSTRING "${w1}" 0 6 w1_head)
expect("omega_1(1 s) is ${w1}, expected 100 (99.999...)" w1_head STREQUAL "99.999" OR w1_head STREQUAL "100")
run(${SCANSIM} bg analyze ${SRC}/bondgraph/models/geared.yaml --set X=1)
expect("an unknown --set parameter should exit 2" rc EQUAL 2)
string(FIND "${err}" "no parameter 'X'" at)
expect("the message does not name the parameter" NOT at EQUAL -1)

# --help on every subcommand: exit 0 and a text that says what it does and writes (it said
# "--help: cannot open" and "--until T is required")
foreach(pair "analyze;derivative causality" "equations;sorted causal equations" "dot;Graphviz" "simulate;bg.csv")
  list(GET pair 0 sub)
  list(GET pair 1 phrase)
  run(${SCANSIM} bg ${sub} --help)
  expect("bg ${sub} --help exits ${rc}" rc EQUAL 0)
  string(FIND "${out}" "usage: scansim bg ${sub}" at)
  expect("bg ${sub} --help has no usage line" NOT at EQUAL -1)
  string(FIND "${out}" "${phrase}" at)
  expect("bg ${sub} --help does not mention '${phrase}'" NOT at EQUAL -1)
endforeach()
run(${SCANSIM} bg simulate ${SRC}/bondgraph/models/rlc.yaml --help)
expect("bg simulate FILE --help exits ${rc}" rc EQUAL 0)

# dot --power leaves the signal blocks out (the scanner's drawing in docs/)
run(${SCANSIM} bg dot ${SRC}/bondgraph/models/servo_axis.yaml)
expect("bg dot failed" rc EQUAL 0)
string(FIND "${out}" "shape=box" at)
expect("bg dot should draw the signal blocks" NOT at EQUAL -1)
run(${SCANSIM} bg dot ${SRC}/bondgraph/models/servo_axis.yaml --power)
expect("bg dot --power failed" rc EQUAL 0)
string(FIND "${out}" "shape=box" at)
expect("bg dot --power should leave the signal blocks out" at EQUAL -1)
string(FIND "${out}" "TF_4" at)
expect("bg dot --power lost the power elements" NOT at EQUAL -1)

# a model with C inputs: --input holds cb(NAME) at a value (servo_axis.yaml, a 5 deg step);
# without it the run names the missing callback with file:line
run(${SCANSIM} bg simulate ${SRC}/bondgraph/models/servo_axis.yaml --until 0.3 --input theta_d=0.0872665 --input rate_d=0 --input g=0 --out ${OUT}/servo)
expect("simulate with --input failed" rc EQUAL 0)
file(STRINGS ${OUT}/servo/bg.csv slines)
list(GET slines 0 sheader)
string(FIND "${sheader}" "t,theta_L,rate_m,u,i,v_m" at)
expect("servo_axis columns are '${sheader}'" at EQUAL 0)
run(${SCANSIM} bg simulate ${SRC}/bondgraph/models/servo_axis.yaml --until 0.3 --out ${OUT}/servo2)
expect("simulate without the inputs should fail" NOT rc EQUAL 0)
string(REGEX MATCH "servo_axis.yaml:[0-9]+: th_d: cb\\(theta_d\\): no C callback" named "${err}")
expect("the missing input is not named with file:line" named)
