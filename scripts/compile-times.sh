#!/usr/bin/env bash
# Compile time per target: a fresh Release build into DIR whose compiler launcher records
# each compile's wall time, then the seconds summed per target, largest first (what the
# README's "What keeps it short" compares, file by file against unity). Run on a quiet
# machine; compare two runs made one after the other.
#
#   scripts/compile-times.sh DIR [CMAKE ARGS...]   e.g. scripts/compile-times.sh /tmp/u -DCMAKE_UNITY_BUILD=ON
set -euo pipefail
cd "$(dirname "$0")/.."
dir=$1
shift
mkdir -p "$dir"
log=$dir/compile-times.txt
launcher=$dir/time-compile.sh
cat > "$launcher" <<SCRIPT
#!/usr/bin/env bash
# Runs one compile and appends "seconds output-file" to $log.
start=\$(date +%s.%N)
"\$@"
status=\$?
out=""
previous=""
for arg in "\$@"; do [ "\$previous" = "-o" ] && out=\$arg; previous=\$arg; done
echo "\$(awk -v a="\$start" -v b="\$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }') \$out" >> "$log"
exit \$status
SCRIPT
chmod +x "$launcher"
rm -f "$log"
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" "$@" \
  > /dev/null
cmake --build "$dir" -j "$(nproc)" > "$dir/build.log"
# Output files look like CMakeFiles/TARGET.dir/...: sum per TARGET.
awk '{ if (match($2, /CMakeFiles\/[^\/]+\.dir/)) {
         t = substr($2, RSTART + 11, RLENGTH - 15); s[t] += $1; total += $1 } }
     END { for (t in s) printf "%8.1f s  %s\n", s[t], t; printf "%8.1f s  total\n", total }' \
  "$log" | sort -rn
