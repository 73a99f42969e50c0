#!/usr/bin/env bash
# Whole-process linking matrices of the yarn models, hsig against the reference code of Qu & James, "Fast Linking
# Numbers for Topology Verification of Loopy Structures" (SIGGRAPH 2021), measured in the same run: wall time
# (median of REPS runs) and peak resident memory, and whether each tool's matrix matches the model's certificate.
# The peer is not part of hsig: build it yourself outside this tree and pass its `verifycurves`, e.g.
#   git clone https://github.com/antequ/fastlinkingnumbers /tmp/peer/src && cmake -S /tmp/peer/src -B /tmp/peer/build
#   -DCMAKE_BUILD_TYPE=Release && make -C /tmp/peer/build verifycurves     (needs libgflags-dev; it builds with
#   -O3 -march=native, hsig's Release with -O3 for generic x86-64)
# Usage: bench/linking_vs_peer.sh HSIG_BINARY [VERIFYCURVES] [REPS]   (from the repository root); two tables:
# the exact certified count against the peer's Barnes-Hut, then Barnes-Hut against Barnes-Hut
set -euo pipefail
hsig=${1:?usage: bench/linking_vs_peer.sh HSIG_BINARY [VERIFYCURVES] [REPS]}
peer=${2:-}
reps=${3:-5}
data=data/external/curves
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# median wall seconds and max peak MiB of REPS runs of a command; sets $med and $mem.  The wall time is bash's
# clock around the run (microseconds, no process of its own), the memory /usr/bin/time's peak resident size.
measure() {
  local times=() mems=()
  for _ in $(seq "$reps"); do
    local t0=$EPOCHREALTIME
    /usr/bin/time -f "%M" -o "$work/t" "$@" > /dev/null 2>&1
    local t1=$EPOCHREALTIME kb
    read -r kb < "$work/t"
    times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.3f", b - a}')")
    mems+=("$kb")
  done
  med=$(printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
  mem=$(printf '%s\n' "${mems[@]}" | sort -g | tail -1 | awk '{printf "%.1f", $1/1024}')
}

# The certificate's pairs (i,j,lk with i < j, non-zero) sorted, from a peer certificate file or hsig's JSON.
cert_pairs() { tail -n +2 "$1" | awk -F, '$3 != 0 {i=$1; j=$2; if (i > j) {t=i; i=j; j=t}; print i","j","$3}' | sort; }
hsig_pairs() {
  python3 -c 'import json,sys; [print("%d,%d,%d" % (a, b, v)) for a, b, v in json.load(open(sys.argv[1]))["nonzero"]]' "$1" | sort
}

echo "| model | spans -> certified segments | hsig exact, certified, 1 / 2 threads | peer Barnes-Hut, 1 / 2 threads | ratio hsig / peer, 1 / 2 threads | memory hsig / peer, 1 thread (MiB) | both match the certificate |"
echo "|---|---|---|---|---|---|---|"
for m in glove knittubeinit knittubebroken; do
  "$hsig" signature --cycle "$data/$m.bcc" -o "$work/$m.json"
  spans=$(python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(j["bcc_spans"], "->", j["segments"])' "$work/$m.json")
  ok=yes
  cmp -s <(hsig_pairs "$work/$m.json") <(cert_pairs "$data/$m.linking.txt") || ok="hsig differs"
  measure "$hsig" signature --cycle "$data/$m.bcc" --threads 1 -o "$work/$m.json"
  h=$med
  hm=$mem
  measure "$hsig" signature --cycle "$data/$m.bcc" --threads 2 -o "$work/$m.json"
  h2=$med
  p1=- p2=- ratio=- ratio2=- pm=-
  if [ -n "$peer" ]; then
    OMP_NUM_THREADS=1 "$peer" -input "$data/$m.bcc" -output "$work/$m.peer.txt" > /dev/null 2>&1
    cmp -s <(cert_pairs "$work/$m.peer.txt") <(cert_pairs "$data/$m.linking.txt") || ok="$ok; peer differs"
    OMP_NUM_THREADS=1 measure "$peer" -input "$data/$m.bcc" -output "$work/$m.peer.txt"
    p1=$med
    pm=$mem
    OMP_NUM_THREADS=2 measure "$peer" -input "$data/$m.bcc" -output "$work/$m.peer.txt"
    p2=$med
    ratio=$(awk -v a="$h" -v b="$p1" 'BEGIN {printf "%.2f", a / b}')
    ratio2=$(awk -v a="$h2" -v b="$p2" 'BEGIN {printf "%.2f", a / b}')
  fi
  echo "| $m | $spans | $h / $h2 s | $p1 / $p2 s | $ratio / $ratio2 | $hm / $pm | $ok |"
done

# Barnes-Hut against Barnes-Hut: hsig at theta 0.5 (its default) and the peer at its defaults, 1 and 2 threads; the
# error is the largest deviation of any entry from the certificate (hsig: from its JSON; the peer: its logged
# "Max Off-Integer Error", the same quantity while it rounds right), and hsig's largest error estimate.
bh_error() {
  python3 - "$1" "$2" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
L = j["loops"]
cert = [[0] * L for _ in range(L)]
for line in open(sys.argv[2]).read().split("\n")[1:]:
    if line.strip():
        i, k, v = map(int, line.split(","))
        cert[i][k] = cert[k][i] = v
err = max(abs(j["phi"][a][b] - cert[a][b]) for a in range(L) for b in range(L))
print("%.3g %.3g" % (err, j["max_error_estimate"]))
PY
}
echo
echo "| model | hsig Barnes-Hut theta 0.5, 1 / 2 threads | its max error / max estimate | peer Barnes-Hut, 1 / 2 threads | peer max error | time ratio hsig / peer, 1 / 2 threads |"
echo "|---|---|---|---|---|---|"
for m in glove knittubeinit knittubebroken; do
  "$hsig" signature --cycle "$data/$m.bcc" --method barnes-hut -o "$work/$m.bh.json"
  read -r herr hest < <(bh_error "$work/$m.bh.json" "$data/$m.linking.txt")
  measure "$hsig" signature --cycle "$data/$m.bcc" --method barnes-hut --threads 1 -o "$work/$m.bh.json"
  h=$med
  measure "$hsig" signature --cycle "$data/$m.bcc" --method barnes-hut --threads 2 -o "$work/$m.bh.json"
  h2=$med
  p1=- p2=- perr=- ratio=- ratio2=-
  if [ -n "$peer" ]; then
    perr=$(OMP_NUM_THREADS=1 "$peer" -input "$data/$m.bcc" -output "$work/$m.peer.txt" 2>&1 |
           sed -n 's/.*Max  *Off-Integer Error: *//p')
    OMP_NUM_THREADS=1 measure "$peer" -input "$data/$m.bcc" -output "$work/$m.peer.txt"
    p1=$med
    OMP_NUM_THREADS=2 measure "$peer" -input "$data/$m.bcc" -output "$work/$m.peer.txt"
    p2=$med
    ratio=$(awk -v a="$h" -v b="$p1" 'BEGIN {printf "%.2f", a / b}')
    ratio2=$(awk -v a="$h2" -v b="$p2" 'BEGIN {printf "%.2f", a / b}')
  fi
  echo "| $m | $h / $h2 s | $herr / $hest | $p1 / $p2 s | $perr | $ratio / $ratio2 |"
done
