#!/usr/bin/env bash
# How a step's cost grows with the number of joints n: instructions per integration step
# (valgrind's callgrind, so the machine's load does not matter) of 1 s of IAC with the
# extended law's composed form on the MuJoCo plant, for the paper's arm (n = 2), planar3
# (3), ETS-VII (6), the UR5 on a servicer (6) and Franka's Panda on a servicer (7, the URDF
# of tests/data/robots/), and the shares of the plant's forward dynamics, of the controller's
# sample but the estimate (the hold's event: the law, the PD law and the model queries they
# make) and of the estimator (its derivative and its estimate's solve, without the input
# ports they evaluate). With gnuplot, OUT/cost.png draws them against n. Prints a Markdown table and writes it as CSV to OUT/cost.csv.
#
#   scripts/cost-per-joint.sh [IAC] [OUT]    IAC defaults to build/cli/iac, OUT to a temporary folder
set -euo pipefail
iac=$(realpath "${1:-build/cli/iac}")
out=${2:-$(mktemp -d "${TMPDIR:-/tmp}/cost-per-joint.XXXXXX")}
source_dir=$(cd "$(dirname "$0")/.." && pwd)
command -v valgrind > /dev/null || { echo "cost-per-joint: no valgrind (Debian: valgrind)" >&2; exit 2; }
[ -x "$iac" ] || { echo "cost-per-joint: no program $iac" >&2; exit 2; }
mkdir -p "$out"
cp "$source_dir/tests/data/robots/panda.urdf" "$out/"
cat > "$out/panda-iac-composed.yaml" << 'EOF'
name: panda-iac-composed
robot:
  urdf: panda.urdf
  end_effector: panda_hand_tcp
  mount: {spacecraft: {mass: 500, size: [1, 1, 1]}, position: [0, 0, 0.5]}
  initial: {joints: [0, -0.5, 0, -2.0, 0, 1.6, 0.8]}
payloads:
  - {name: box, frame: panda_hand_tcp, mass: 5, position: [0, 0, 0.05], inertia: [0.02, 0.02, 0.02]}
task: {kind: pose}
path: {segments: [{line: {by: [0, 0.05, 0], duration: 1.0}}]}
controller:
  law: extended
  extended_form: composed
  damping: {singular_threshold: 1e-5, max_damping: 1e-4}
  model: {payloads: [{name: box, frame: panda_hand_tcp, mass: 0}]}
adaptation: {kind: integrated}
duration: 1
EOF

# The inclusive instructions of the function matching $2 in callgrind file $1 (0 if none).
inclusive() {
  callgrind_annotate --inclusive=yes --threshold=100 "$1" 2> /dev/null |
    awk -v pattern="$2" 'index($0, pattern) { gsub(",", "", $1); print $1; exit }' | grep . || echo 0
}

# The instructions of the function matching $2 in callgrind file $1 without those of the
# input ports it evaluates (its callees Context::EvalOutput): its own work (0 if none).
own() {
  callgrind_annotate --tree=calling --inclusive=yes --threshold=100 "$1" 2> /dev/null |
    awk -v pattern="$2" '
      /^ *[0-9,]+ .* \* / { inside = index($0, pattern) > 0; if (inside) { gsub(",", "", $1); total += $1 } next }
      /^$/ { inside = 0 }
      inside && index($0, "Context::EvalOutput") { gsub(",", "", $1); total -= $1 }
      END { print total + 0 }'
}

# callgrind of `iac run` of scenario $1 into $out/$2.out; prints its steps.
profile() {
  valgrind --tool=callgrind --callgrind-out-file="$out/$2.out" "$iac" run "$1" --allow-any-path \
    --set duration=1 --set plant.engine=mujoco --set controller.law=extended \
    --set controller.extended_form=composed --set adaptation.kind=integrated \
    --set logging.signals=default --set logging.period=10 --out "$out/$2" > /dev/null 2>&1
  grep '"steps"' "$out/$2/"*.summary.json | tr -dc '0-9'
}

echo "n,scenario,steps,per_step,plant_per_step,sample_per_step,estimator_per_step" > "$out/cost.csv"
echo "| n | scenario | instructions per step | plant's forward dynamics | laws (the sample but the estimate) | estimator |"
echo "| --- | --- | --- | --- | --- | --- |"
for spec in 2:fig4-ext 3:planar3-iac-composed 6:ets7-iac-composed 6:ur5-servicer-iac-composed \
  7:"$out/panda-iac-composed.yaml"; do
  n=${spec%%:*}
  scenario=${spec#*:}
  name=$(basename "$scenario" .yaml)
  steps=$(profile "$scenario" "$name")
  file=$out/$name.out
  loop=$(inclusive "$file" "iac::Simulator::Loop")
  plant=$(inclusive "$file" "iac::MujocoPlant::Acceleration(")
  sample=$(inclusive "$file" "iac::ZeroOrderHold::ZeroOrderHold")
  derivative=$(own "$file" "iac::IntegratedAdaptiveEstimator::CalcTimeDerivatives(")
  estimate=$(own "$file" "iac::IntegratedAdaptiveEstimator::CalcXbar(")
  awk -v n="$n" -v name="$name" -v s="$steps" -v l="$loop" -v p="$plant" -v c="$sample" \
    -v e="$((derivative + estimate))" -v x="$estimate" -v csv="$out/cost.csv" 'BEGIN {
      c -= x  # the estimate is solved inside the sample: counted with the estimator
      printf "%s,%s,%d,%.0f,%.0f,%.0f,%.0f\n", n, name, s, l / s, p / s, c / s, e / s >> csv
      printf "| %s | %s | %.1f k | %.1f k (%.0f%%) | %.1f k (%.0f%%) | %.1f k (%.0f%%) |\n", n, name,
        l / s / 1e3, p / s / 1e3, 100 * p / l, c / s / 1e3, 100 * c / l, e / s / 1e3, 100 * e / l }'
done
if command -v gnuplot > /dev/null; then
  gnuplot << PLOT
set terminal pngcairo size 720,440 font ",11"
set output "$out/cost.png"
set datafile separator ","
set key top left
set xlabel "joints n"
set ylabel "instructions per integration step (thousands)"
set xrange [1.5:7.5]
set yrange [0:*]
set grid
plot "$out/cost.csv" every ::1 using 1:(\$4/1e3) with linespoints lw 2 title "whole step", \
     "" every ::1 using 1:(\$5/1e3) with linespoints lw 2 title "plant's forward dynamics", \
     "" every ::1 using 1:(\$6/1e3) with linespoints lw 2 title "laws and their model queries", \
     "" every ::1 using 1:(\$7/1e3) with linespoints lw 2 title "estimator"
PLOT
fi
echo "(callgrind files, cost.csv and cost.png in $out)"
