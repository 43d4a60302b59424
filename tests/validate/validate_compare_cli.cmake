# scansim compare end to end: two runs of servo-step on the two engines; a run compared with
# itself differs by exactly 0; --columns gives one row and one plot per column, in the unit of
# timeseries.units.csv; a shorter run is compared over the common span, said in the output and
# compare.csv, never as NaN; --rtol is a relative tolerance (runs 10 deg apart fail it, the
# engines' 1e-8 differences pass it) with its floors printed; non-finite values and runs with no
# common time are said, not printed as NaN; a missing column and a missing run exit with 2.
set(CLI_TEST validate_compare_cli)
include(${CMAKE_CURRENT_LIST_DIR}/../cli_script_lib.cmake)

file(REMOVE_RECURSE ${OUT})
run(${SCANSIM} run ${SRC}/scenes/servo-step.yaml --until 0.3 --out ${OUT}/a)
expect("run a failed" rc EQUAL 0)
run(${SCANSIM} run ${SRC}/scenes/servo-step.yaml --until 0.3 --engine bondgraph --out ${OUT}/b)
expect("run b failed" rc EQUAL 0)

run(${SCANSIM} compare ${OUT}/a ${OUT}/a --out ${OUT}/same)
expect("compare with itself failed" rc EQUAL 0)
expect("a run against itself must differ by 0" out MATCHES "joint_angles +rad +alpha +0\\.000e\\+00")

run(${SCANSIM} compare ${OUT}/a ${OUT}/b --columns alpha,i_az --rtol 1e-3 --out ${OUT}/ab)
expect("compare a b failed (rc ${rc})" rc EQUAL 0)
expect("no alpha row in rad" out MATCHES "alpha +rad +alpha +[0-9]\\.[0-9]+e-[0-9]+ +[0-9.e+-]+ +[0-9.e+-]+ +ok")
expect("no i_az row in A" out MATCHES "i_az +A +i_az .* ok")
expect("the floors are stated" out MATCHES "floor alpha 1e-06 rad, i_az 0.0001 A")
expect("the span is stated" out MATCHES "compared over t = 0 to 0.3 s \\(both runs\\)")
foreach(f compare.csv alpha.png i_az.png)
  expect("${f} missing" EXISTS ${OUT}/ab/${f})
endforeach()
file(STRINGS ${OUT}/ab/compare.csv lines)
list(LENGTH lines n)
expect("compare.csv has ${n} lines, expected 3" n EQUAL 3)
list(GET lines 1 l1)
expect("compare.csv's alpha row has unit rad: ${l1}" l1 MATCHES "^,alpha,rad,alpha,")

# a shorter run: compared to its end, said so; either order; no NaN anywhere
run(${SCANSIM} run ${SRC}/scenes/servo-step.yaml --until 0.15 --set output.plots=false --out ${OUT}/short)
expect("run short failed" rc EQUAL 0)
foreach(order "a;short;B" "short;a;A")
  list(GET order 0 x)
  list(GET order 1 y)
  list(GET order 2 who)
  run(${SCANSIM} compare ${OUT}/${x} ${OUT}/${y} --rtol 1e-3 --out ${OUT}/span_${x})
  expect("compare ${x} ${y}: rc ${rc}" rc EQUAL 0)
  expect("compare ${x} ${y}: the span" out MATCHES "compared over t = 0 to 0.15 s, the span both runs cover: ${who} is shorter")
  string(TOLOWER "${out}" lower)
  expect("compare ${x} ${y} prints a NaN" NOT lower MATCHES "nan")
  expect("compare ${x} ${y}: joint angles within 1e-3" out MATCHES "joint_angles +rad +alpha +[0-9.e+-]+ +0.0[0-9]+ +[0-9.e+-]+ +ok")
  file(READ ${OUT}/span_${x}/compare.csv csv)
  string(TOLOWER "${csv}" lower)
  expect("compare.csv of ${x} ${y} has a NaN" NOT lower MATCHES "nan")
  expect("compare.csv of ${x} ${y}: t_to and the note" csv MATCHES ",0,0.1[45][0-9]*,\"compared to t = 0.15 s: ${who} ends first")
endforeach()

# runs to the same time on different output grids (333 Hz ends at 0.2973 s, a sample before
# 0.3 s) end together: neither is "shorter", no row says one ends first
run(${SCANSIM} run ${SRC}/scenes/servo-step.yaml --until 0.3 --set output.plots=false --set output.rate=333
    --out ${OUT}/grid)
expect("run grid failed" rc EQUAL 0)
run(${SCANSIM} compare ${OUT}/grid ${OUT}/a --columns alpha --rtol 1e-3 --out ${OUT}/gridcmp)
expect("compare grid a: rc ${rc}" rc EQUAL 0)
expect("compare grid a: both runs" out MATCHES "\\(both runs: they end within a sample interval")
expect("compare grid a: no shorter run" NOT out MATCHES "shorter")
file(READ ${OUT}/gridcmp/compare.csv csv)
expect("compare.csv of grid a says one ends first" NOT csv MATCHES "ends first")

# but a run that ends more than its own sample interval before the other is shorter, whatever
# the other's interval: 1 kHz to 0.15 s against 1 Hz to 2 s
run(${SCANSIM} run ${SRC}/scenes/servo-step.yaml --until 2 --set output.plots=false --set output.rate=1
    --out ${OUT}/slow)
expect("run slow failed" rc EQUAL 0)
run(${SCANSIM} compare ${OUT}/slow ${OUT}/short --columns alpha --out ${OUT}/slowcmp)
expect("compare slow short: rc ${rc}" rc EQUAL 0)
expect("compare slow short: B is shorter" out MATCHES "B is shorter")

# --rtol is relative: a 15 deg step against the 5 deg one (10 deg apart) is over at 1e-3
run(${SCANSIM} run ${SRC}/scenes/servo-step.yaml --until 0.3 --set output.plots=false
    "--set=demand.azimuth.steps[0].angle_deg=15" --out ${OUT}/big)
expect("run big failed" rc EQUAL 0)
run(${SCANSIM} compare ${OUT}/a ${OUT}/big --rtol 1e-3 --out ${OUT}/abig)
expect("runs 10 deg apart must fail --rtol 1e-3 (rc ${rc})" rc EQUAL 1)
expect("joint angles over" out MATCHES "joint_angles +rad +alpha +1\\.[0-9]+e-01 .* OVER")
expect("the floors per group are stated" out MATCHES "floor position 0.001 m, velocity 0.001 m/s, attitude 1e-06 rad, body_rates 1e-05 rad/s, joint_angles 1e-06 rad")
run(${SCANSIM} compare ${OUT}/a ${OUT}/a --rtol 1e-12 --atol 0 --out ${OUT}/same0)
expect("a run against itself passes any tolerance (rc ${rc})" rc EQUAL 0)
run(${SCANSIM} compare ${OUT}/a ${OUT}/b --atol 1e-3)
expect("--atol without --rtol exits 2" rc EQUAL 2)

# hand-made runs: a NaN inside the span is said (and fails a tolerance); no common time is said
file(MAKE_DIRECTORY ${OUT}/h1 ${OUT}/h2 ${OUT}/h3)
file(WRITE ${OUT}/h1/timeseries.csv "t,alpha\n0,0\n0.1,0.1\n0.2,0.2\n")
file(WRITE ${OUT}/h2/timeseries.csv "t,alpha\n0,0\n0.1,nan\n0.2,0.2\n")
file(WRITE ${OUT}/h3/timeseries.csv "t,alpha\n0.5,0\n0.6,0.1\n")
run(${SCANSIM} compare ${OUT}/h1 ${OUT}/h2 --columns alpha --rtol 1e-3 --out ${OUT}/hh)
expect("a NaN inside the span fails the tolerance (rc ${rc})" rc EQUAL 1)
expect("the NaN is said" out MATCHES "1 non-finite samples from t = 0.1 s")
string(TOLOWER "${out}" lower)
expect("no NaN printed as a difference" NOT lower MATCHES " nan ")
run(${SCANSIM} compare ${OUT}/h1 ${OUT}/h3 --columns alpha --out ${OUT}/hn)
expect("no common time without --rtol exits 0 (rc ${rc})" rc EQUAL 0)
expect("no common time is said" out MATCHES "no common time: A spans t = 0 to 0.2 s, B 0.5 to 0.6 s")
string(TOLOWER "${out}" lower)
expect("no NaN printed for no common time" NOT lower MATCHES "nan")
run(${SCANSIM} compare ${OUT}/h1 ${OUT}/h3 --columns alpha --rtol 1e-3 --out ${OUT}/hn2)
expect("no common time fails --rtol (rc ${rc})" rc EQUAL 1)

run(${SCANSIM} compare ${OUT}/a ${OUT}/b --columns no_such_column)
expect("a missing column must exit 2" rc EQUAL 2)
expect("the message names the column" err MATCHES "no_such_column")
run(${SCANSIM} compare ${OUT}/a ${OUT}/nowhere)
expect("a missing run must exit 2" rc EQUAL 2)
expect("the message names the file" err MATCHES "nowhere/timeseries.csv")
