#!/usr/bin/env bash
# Sensitivity of the paper-form verdicts (fig4, fig4b, fig8: eq. 51 with IAC, rho(G) 0.96-0.98)
# to the numerics: the RK4 step, the controller's sample period and InverseEstimate's skew
# handling. Prints a Markdown table: per run, "RMS (m)" and "diverged at" (or "no"). The RMS
# of a diverged run is over its log up to the stop, so it is not comparable across rows.
#
# Usage: bash scripts/sensitivity-table.sh [OUT_DIR] (default: out/sensitivity); needs a built
# ./build/cli/iac (scripts/build.sh). Only `iac run ... --set` keys; `inverse_symmetry`
# (keep_skew|symmetrize) is the one key added for this table, everything else existed.
set -euo pipefail
cd "$(dirname "$0")/.."
iac=./build/cli/iac
out=${1:-out/sensitivity}
runs=(fig4 fig4b fig8)

# label | --set arguments (fixed_step must be <= sample_period)
variants=(
  "baseline: RK4 1e-3, sample 1e-3, keep_skew|"
  "RK4 5e-4|fixed_step=5e-4"
  "RK4 2.5e-4|fixed_step=2.5e-4"
  "RK4 1e-4|fixed_step=1e-4"
  "sample 5e-4, RK4 5e-4|sample_period=5e-4 fixed_step=5e-4"
  "sample 5e-4, RK4 2.5e-4|sample_period=5e-4 fixed_step=2.5e-4"
  "sample 2e-3, RK4 1e-3|sample_period=2e-3"
  "sample 2e-3, RK4 2e-3|sample_period=2e-3 fixed_step=2e-3"
  "symmetrize|inverse_symmetry=symmetrize"
  "symmetrize, RK4 5e-4|inverse_symmetry=symmetrize fixed_step=5e-4"
  "symmetrize, sample 5e-4, RK4 5e-4|inverse_symmetry=symmetrize sample_period=5e-4 fixed_step=5e-4"
)

# One field of a summary JSON (the files RunSummary::WriteJson writes, one key per line).
field() { sed -n "s/^  \"$2\": \(.*\),\{0,1\}$/\1/p" "$1" | sed 's/,$//; s/"//g'; }

header="| variant |"
rule="| --- |"
for r in "${runs[@]}"; do
  header+=" $r RMS (m) | $r diverged |"
  rule+=" --- | --- |"
done
echo "$header"
echo "$rule"
i=0
for v in "${variants[@]}"; do
  label=${v%%|*}
  sets=()
  for kv in ${v#*|}; do sets+=(--set "$kv"); done
  dir="$out/$i"
  "$iac" run "${runs[@]}" --out "$dir" "${sets[@]}" >/dev/null 2>&1
  row="| $label |"
  for r in "${runs[@]}"; do
    f="$dir/$r.summary.json"
    rms=$(printf '%.4f' "$(field "$f" rms_error_m)")
    if [ "$(field "$f" diverged)" = true ]; then
      div=$(printf 'at %.2f s' "$(field "$f" diverged_at_s)")
    else
      div=no
    fi
    row+=" $rms | $div |"
  done
  echo "$row"
  i=$((i + 1))
done
echo
echo "RMS over each run up to its stop (a diverged run's RMS covers only [0, t_stop])."
