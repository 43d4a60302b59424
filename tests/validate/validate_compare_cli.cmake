# scansim compare end to end: two runs of servo-step on the two engines; a run compared with
# itself differs by exactly 0; --columns gives one row and one plot per column; a missing column
# and a missing run exit with 2.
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

run(${SCANSIM} compare ${OUT}/a ${OUT}/b --columns alpha,i_az --rtol 1e-8 --out ${OUT}/ab)
expect("compare a b failed (rc ${rc})" rc EQUAL 0)
expect("no alpha row" out MATCHES "alpha +- +alpha +[0-9]\\.[0-9]+e-[0-9]+")
expect("no i_az row" out MATCHES "i_az +- +i_az")
foreach(f compare.csv alpha.png i_az.png)
  expect("${f} missing" EXISTS ${OUT}/ab/${f})
endforeach()
file(STRINGS ${OUT}/ab/compare.csv lines)
list(LENGTH lines n)
expect("compare.csv has ${n} lines, expected 3" n EQUAL 3)

run(${SCANSIM} compare ${OUT}/a ${OUT}/b --columns no_such_column)
expect("a missing column must exit 2" rc EQUAL 2)
expect("the message names the column" err MATCHES "no_such_column")
run(${SCANSIM} compare ${OUT}/a ${OUT}/nowhere)
expect("a missing run must exit 2" rc EQUAL 2)
expect("the message names the file" err MATCHES "nowhere/timeseries.csv")
