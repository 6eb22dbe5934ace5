#!/bin/sh
# End-to-end test of the `iac` command line: cli_test.sh IAC_PROGRAM WORK_DIR.
# Checks list, keys, show (its YAML runs exactly as the shipped scenario), a short run (CSV,
# summary JSON, resolved scenario), parallel runs equal to sequential ones (on either
# engine), SIGINT stopping a run with its files and exit code 130, the rejection of an
# unknown --set key with the valid keys in the message (exit code 2), DOT accepted by
# `dot -Tsvg`, `iac animate` and `iac run --animate` writing a self-contained page (and exit
# code 2 naming the file for a missing or mismatched run), `iac plot` writing at least
# fig2.png, fig2.svg and the animations' index, `iac robot`, and `iac sweep`: the same
# table on 1 and 2 threads (and on 2 MPI ranks when built with MPI and mpirun is there), a
# sweep interrupted by SIGINT and resumed giving the uninterrupted table, a bad sweep file
# rejected with its position (exit code 2), and `iac plot` on a sweep folder.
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
# Every scenario on the MuJoCo plant (its models load on the threads at once), likewise.
"$iac" run all --set t_end=0.3 --set plant=mujoco --jobs 1 --out "$work/mj-seq" \
  > /dev/null 2>&1 || fail "sequential MuJoCo run exited $?"
"$iac" run all --set t_end=0.3 --set plant=mujoco --jobs 2 --out "$work/mj-par" \
  > /dev/null 2>&1 || fail "parallel MuJoCo run exited $?"
for file in "$work"/mj-seq/*.csv "$work"/mj-seq/*.scenario.yaml; do
  cmp -s "$file" "$work/mj-par/${file##*/}" || fail "${file##*/} differs between -j1 and -j2"
done
grep -q 'engine: mujoco' "$work/mj-par/fig2.scenario.yaml" || fail "plant=mujoco not in fig2's scenario"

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

"$iac" animate "$work/run/fig2.csv" > "$work/animate.txt" 2>&1 || fail "iac animate exited $?: $(cat "$work/animate.txt")"
grep -q 'fig2.html: 501 frames' "$work/animate.txt" || fail "iac animate: $(cat "$work/animate.txt")"
grep -q 'OrbitControls' "$work/run/fig2.html" || fail "fig2.html lacks the inlined OrbitControls"
grep -q '<script src\|<link \|src="http\|href="http' "$work/run/fig2.html" &&
  fail "fig2.html loads something from elsewhere"
"$iac" animate "$work/run/fig2.csv" -o "$work/mine.html" > /dev/null || fail "iac animate -o exited $?"
cmp -s "$work/mine.html" "$work/run/fig2.html" || fail "iac animate -o wrote another page"
"$iac" animate "$work/nosuch.csv" > /dev/null 2> "$work/animate.err"
test $? -eq 2 || fail "iac animate on a missing CSV did not exit 2"
grep -q "nosuch.csv: no such file" "$work/animate.err" || fail "missing CSV: $(cat "$work/animate.err")"
mkdir -p "$work/mismatch" && cp "$work/run/fig2.csv" "$work/mismatch/"
"$iac" show fig2 --set task.offset.position=[0.1,0,0] > "$work/mismatch/fig2.scenario.yaml" ||
  fail "iac show --set task.offset.position exited $?"
"$iac" animate "$work/mismatch/fig2.csv" > /dev/null 2> "$work/mismatch.err"
test $? -eq 2 || fail "iac animate on a mismatched scenario did not exit 2"
grep -q "mismatch/fig2.csv: line 2 (t = 0 s): the task position" "$work/mismatch.err" ||
  fail "mismatched scenario: $(cat "$work/mismatch.err")"
"$iac" run fig2 --set t_end=0.2 --out "$work/animated" --animate > "$work/animated.txt" 2>&1 ||
  fail "iac run --animate exited $?: $(cat "$work/animated.txt")"
grep -q "animation: $work/animated/fig2.html" "$work/animated.txt" || fail "run --animate: $(cat "$work/animated.txt")"
test -s "$work/animated/fig2.html" || fail "iac run --animate wrote no fig2.html"

"$iac" plot "$work/run" 2> "$work/plot.err" || fail "iac plot exited $?: $(cat "$work/plot.err")"
test -s "$work/run/figures/fig2.png" || fail "no fig2.png: $(cat "$work/plot.err")"
test -s "$work/run/figures/fig2.svg" || fail "no fig2.svg"
grep -q 'skipping fig3' "$work/plot.err" || fail "no note for the missing fig3 CSV"
grep -q 'href="fig2.html"><img src="stills/fig2.svg"' "$work/run/index.html" ||
  fail "the index does not link fig2's animation and still: $(cat "$work/plot.err")"
grep -q '<g class="shape" data-body="link2"' "$work/run/stills/fig2.svg" || fail "fig2's still draws no link2"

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

cat > "$work/sweep.yaml" <<'EOF'
base: fig4
set: {duration: 0.5}
grid:
  controller.law: [paper, extended]
  payloads[0].mass: [0, 300]
EOF
"$iac" sweep "$work/sweep.yaml" --out "$work/sweep1" -j1 > /dev/null 2> "$work/sweep1.err" ||
  fail "iac sweep -j1 exited $?: $(cat "$work/sweep1.err")"
test "$(wc -l < "$work/sweep1/sweep.csv")" -eq 5 || fail "sweep.csv: $(cat "$work/sweep1/sweep.csv")"
head -n 1 "$work/sweep1/sweep.csv" | grep -q '^index,seed,controller.law,payloads\[0\].mass,rms_error_m,' ||
  fail "sweep.csv header: $(head -n 1 "$work/sweep1/sweep.csv")"
grep -q '^3,[0-9]*,extended,300,.*,ok,$' "$work/sweep1/sweep.csv" ||
  fail "no row 3 (extended, 300 kg, ok): $(cat "$work/sweep1/sweep.csv")"
grep -q 'sweep sweep: 4/4 done, 0 failed, 0 diverged' "$work/sweep1.err" ||
  fail "no progress line: $(cat "$work/sweep1.err")"
"$iac" sweep "$work/sweep.yaml" --out "$work/sweep2" -j2 > /dev/null 2>&1 || fail "iac sweep -j2 exited $?"
cmp -s "$work/sweep1/sweep.csv" "$work/sweep2/sweep.csv" || fail "sweep.csv differs between -j1 and -j2"
"$iac" sweep "$work/sweep.yaml" --out "$work/sweep2" > /dev/null 2> "$work/again.err"
test $? -eq 2 || fail "a second sweep into the same folder did not exit 2"
grep -q -- '--resume' "$work/again.err" || fail "no hint at --resume: $(cat "$work/again.err")"
"$iac" sweep "$work/sweep.yaml" --out "$work/sweep2" --resume > /dev/null 2> "$work/done.err" ||
  fail "resuming a finished sweep exited $?"
grep -q '4 runs, 4 finished before' "$work/done.err" || fail "resume ran again: $(cat "$work/done.err")"
cmp -s "$work/sweep1/sweep.csv" "$work/sweep2/sweep.csv" || fail "a resumed finished sweep changed its table"

printf 'base: fig4\ngrid:\n  payloads[0].mass: [0, -5]\n' > "$work/bad-sweep.yaml"
"$iac" sweep "$work/bad-sweep.yaml" --out "$work/bad-sweep" > /dev/null 2> "$work/bad-sweep.err"
test $? -eq 2 || fail "a bad sweep file did not exit 2"
grep -q 'bad-sweep.yaml:3:25: grid.payloads\[0\].mass\[1\]: payloads\[0\].mass: expected a number >= 0, got -5' \
  "$work/bad-sweep.err" || fail "bad sweep file: $(cat "$work/bad-sweep.err")"
test ! -e "$work/bad-sweep" || fail "a rejected sweep wrote $work/bad-sweep"

cat > "$work/long-sweep.yaml" <<'EOF'
base: fig4-ext
set: {duration: 4}
grid:
  payloads[0].mass: [0, 100, 200, 300, 400, 500, 600, 700]
EOF
"$iac" sweep "$work/long-sweep.yaml" --out "$work/whole" -j2 > /dev/null 2>&1 || fail "long sweep exited $?"
"$iac" sweep "$work/long-sweep.yaml" --out "$work/cut" -j1 > /dev/null 2> "$work/cut.err" &
pid=$!
rows() { if [ -f "$work/cut/journal.csv" ]; then wc -l < "$work/cut/journal.csv"; else echo 0; fi; }
tries=0
while [ "$(rows)" -lt 3 ] && [ $tries -lt 600 ]; do  # the first run recorded, 7 to go
  sleep 0.1
  tries=$((tries + 1))
done
kill -INT $pid
wait $pid
status=$?
test $status -eq 130 || fail "an interrupted sweep exited $status, expected 130: $(cat "$work/cut.err")"
test ! -e "$work/cut/sweep.csv" || fail "an interrupted sweep wrote sweep.csv"
grep -q 'finish with `iac sweep' "$work/cut.err" || fail "no resume hint: $(cat "$work/cut.err")"
"$iac" sweep "$work/long-sweep.yaml" --out "$work/cut" -j2 --resume > /dev/null 2>&1 ||
  fail "the resumed sweep exited $?"
cmp -s "$work/whole/sweep.csv" "$work/cut/sweep.csv" || fail "interrupted and resumed differs from whole"

if "$iac" sweep --help | grep -q 'MPI enabled' && command -v mpirun > /dev/null; then
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 \
    "$iac" sweep "$work/sweep.yaml" --out "$work/sweepm" > "$work/mpi.txt" 2>&1 ||
    fail "mpirun -np 2 iac sweep exited $?: $(cat "$work/mpi.txt")"
  grep -q 'on 2 MPI ranks' "$work/mpi.txt" || fail "not on 2 ranks: $(cat "$work/mpi.txt")"
  cmp -s "$work/sweep1/sweep.csv" "$work/sweepm/sweep.csv" ||
    fail "sweep.csv differs between -j1 and 2 MPI ranks"
else
  echo "cli_test: no MPI build or no mpirun: the MPI sweep is not tested"
fi

"$iac" plot "$work/sweep1" 2> "$work/sweep-plot.err" ||
  fail "iac plot on a sweep exited $?: $(cat "$work/sweep-plot.err")"
test -s "$work/sweep1/figures/sweep.png" || fail "no sweep.png: $(cat "$work/sweep-plot.err")"
test -s "$work/sweep1/figures/sweep.svg" || fail "no sweep.svg"
echo "cli_test: all checks passed"
