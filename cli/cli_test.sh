#!/bin/sh
# End-to-end test of the `iac` command line: cli_test.sh IAC_PROGRAM WORK_DIR.
# Checks list, keys, show (its YAML runs exactly as the shipped scenario), a short run (CSV,
# summary JSON, resolved scenario), parallel runs equal to sequential ones, SIGINT stopping a
# run with its files and exit code 130, the rejection of an unknown --set key with the valid
# keys in the message (exit code 2), DOT accepted by `dot -Tsvg`, `iac plot` writing at
# least fig2.png and fig2.svg, and `iac robot`.
set -u
iac=$1
work=$2
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$work" && mkdir -p "$work" || fail "cannot create $work"

"$iac" list > "$work/list.txt" || fail "iac list exited $?"
grep -q '^fig2 ' "$work/list.txt" || fail "iac list does not show fig2"
grep -q '^fig8-ext ' "$work/list.txt" || fail "iac list does not show fig8-ext"

"$iac" keys > "$work/keys.txt" || fail "iac keys exited $?"
grep -q 'payload_mass *payloads\[0\].mass' "$work/keys.txt" ||
  fail "iac keys does not map payload_mass: $(cat "$work/keys.txt")"
"$iac" keys fig4 | grep -q 'k0 *adaptation.k0 *50' || fail "iac keys fig4 does not show k0 = 50"

"$iac" show fig4 --set t_end=0.5 > "$work/my.yaml" || fail "iac show fig4 exited $?"
grep -q '^duration: 0.5' "$work/my.yaml" || fail "iac show does not apply --set"
"$iac" run "$work/my.yaml" --out "$work/mine" > /dev/null 2>&1 || fail "iac run my.yaml exited $?"
"$iac" run fig4 --set t_end=0.5 --out "$work/shipped" > /dev/null 2>&1 || fail "iac run fig4 exited $?"
cmp -s "$work/mine/fig4.csv" "$work/shipped/fig4.csv" || fail "iac show fig4 | iac run differs from iac run fig4"
cmp -s "$work/mine/fig4.scenario.yaml" "$work/my.yaml" || fail "the run's scenario.yaml is not what show printed"

"$iac" run fig2 --set t_end=0.5 --out "$work/run" > "$work/run.txt" 2> "$work/run.err" ||
  fail "iac run fig2 exited $?: $(cat "$work/run.err")"
test -s "$work/run/fig2.csv" || fail "no $work/run/fig2.csv"
head -n 1 "$work/run/fig2.csv" | grep -q '^t,ee_x,ee_y,ee_x_des,ee_y_des' ||
  fail "fig2.csv header: $(head -n 1 "$work/run/fig2.csv")"
grep -q '"rms_error_m"' "$work/run/fig2.summary.json" || fail "no rms_error_m in the summary JSON"
grep -q '^fig2: rms ' "$work/run.txt" || fail "no summary line: $(cat "$work/run.txt")"
test -s "$work/run/fig2.scenario.yaml" || fail "no $work/run/fig2.scenario.yaml"

"$iac" run fig3 fig4-ext fig8 --set t_end=0.6 --jobs 1 --out "$work/seq" > "$work/seq.txt" 2>&1 ||
  fail "sequential run exited $?"
"$iac" run fig3 fig4-ext fig8 --set t_end=0.6 --jobs 2 --out "$work/par" > "$work/par.txt" 2>&1 ||
  fail "parallel run exited $?"
for name in fig3 fig4-ext fig8; do
  cmp -s "$work/seq/$name.csv" "$work/par/$name.csv" || fail "$name.csv differs between -j1 and -j2"
done
test "$(cut -d: -f1 "$work/par.txt" | head -n 3 | tr '\n' ' ')" = "fig3 fig4-ext fig8 " ||
  fail "parallel summaries out of order: $(cat "$work/par.txt")"

"$iac" run fig2 --set t_end=600 --out "$work/int" > "$work/int.txt" 2>&1 &
pid=$!
sleep 2
kill -INT $pid
wait $pid
status=$?
test $status -eq 130 || fail "an interrupted run exited $status, expected 130"
grep -q '"interrupted": true' "$work/int/fig2.summary.json" ||
  fail "the interrupted run's summary is not marked: $(cat "$work/int.txt")"
test -s "$work/int/fig2.csv" || fail "the interrupted run kept no CSV"

"$iac" run fig2 --set nope=1 --out "$work/bad" > /dev/null 2> "$work/bad.err"
status=$?
test $status -eq 2 || fail "iac run --set nope=1 exited $status, expected 2"
grep -q "nope" "$work/bad.err" || fail "the error does not name the key: $(cat "$work/bad.err")"
grep -q "duration" "$work/bad.err" || fail "the error does not list the keys: $(cat "$work/bad.err")"
test ! -e "$work/bad" || fail "a rejected run wrote $work/bad"

"$iac" run nosuch > /dev/null 2> "$work/name.err"
test $? -eq 2 || fail "iac run nosuch did not exit 2"
grep -q "fig4" "$work/name.err" || fail "unknown experiment error lists no names: $(cat "$work/name.err")"

"$iac" dot fig4 > "$work/fig4.dot" || fail "iac dot fig4 exited $?"
dot -Tsvg "$work/fig4.dot" -o "$work/fig4.svg" || fail "dot -Tsvg rejected iac dot fig4"
grep -q '<svg' "$work/fig4.svg" || fail "dot wrote no SVG"
grep -q 'instrumentation/log' "$work/fig4.dot" && fail "iac dot draws the logger without --all"
"$iac" dot fig4 --all | grep -q 'instrumentation/log"' || fail "iac dot --all does not draw the logger"

"$iac" plot "$work/run" 2> "$work/plot.err" || fail "iac plot exited $?: $(cat "$work/plot.err")"
test -s "$work/run/figures/fig2.png" || fail "no fig2.png: $(cat "$work/plot.err")"
test -s "$work/run/figures/fig2.svg" || fail "no fig2.svg"
grep -q 'skipping fig3' "$work/plot.err" || fail "no note for the missing fig3 CSV"

"$iac" plot "$work/nosuch" 2> /dev/null && fail "iac plot on a missing directory succeeded"

"$iac" robot ets7 > "$work/robot.txt" || fail "iac robot ets7 exited $?"
grep -q "base: free (6 dofs), arm: 6 joints" "$work/robot.txt" || fail "iac robot: $(cat "$work/robot.txt")"
grep -q "condition number" "$work/robot.txt" || fail "iac robot shows no condition number"
sed 's/ixx="[^"]*" ixy="[^"]*" ixz="[^"]*" iyy="[^"]*" iyz="[^"]*" izz="[^"]*"/ixx="0.25" ixy="0" ixz="0" iyy="0.25" iyz="0" izz="1.69"/' \
  "$(dirname "$0")/../robots/ets7.urdf" > "$work/bad.urdf"
"$iac" robot "$work/bad.urdf" > /dev/null 2> "$work/robot.err"
test $? -eq 2 || fail "iac robot on a bad inertia did not exit 2"
grep -q "triangle inequality" "$work/robot.err" || fail "bad inertia: $(cat "$work/robot.err")"
grep -q "bad.urdf:[0-9]*: link" "$work/robot.err" || fail "no file:line: link in: $(cat "$work/robot.err")"
echo "cli_test: all checks passed"
