#!/usr/bin/env bash
# Prints the README's results table (Markdown) from DIR/*.summary.json (default: out).
set -euo pipefail
dir=${1:-out}
echo "| run | RMS (m) | max (m) | final (m) | clearance (m) | peak torque (N m) | param | rho(G) max | diverged |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for name in fig2 fig3 fig4 fig4b fig7 fig8 fig4-ext fig4b-ext fig7-ext fig8-ext; do
  f="$dir/$name.summary.json"
  [ -f "$f" ] || continue
  awk -v name="$name" -F': ' '
    { gsub(/[",]/, "", $2); v[$1] = $2 }
    function num(k, fmt) { k = "  \"" k "\""; return (v[k] == "null") ? "-" : sprintf(fmt, v[k]) }
    END {
      div = (v["  \"diverged\""] == "true") ? sprintf("at %.2f s", v["  \"diverged_at_s\""]) : "no"
      printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", name, num("rms_error_m", "%.4f"),
        num("max_error_m", "%.4f"), num("final_error_m", "%.4f"), num("obstacle_clearance_m", "%.4f"),
        num("peak_torque_Nm", "%.0f"), num("param_error_final", "%.2f"), num("max_rho_G", "%.3f"), div
    }' "$f"
done
