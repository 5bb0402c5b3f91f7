#!/usr/bin/env bash
# The reference tray (4000 spheres, thesis 3.5) in shakebox, LAMMPS and LIGGGHTS for the same
# number of timed steps: prints each program's loop time, microseconds per particle-step, and
# shakebox / peer. What the decks express: docs/peers.md.
#
#   bench/peers/run_peers.sh [options] [SHAKEBOX]      SHAKEBOX defaults to build/shakebox
#     --steps N      timed steps (default 20000)
#     --settle N     steps on the resting tray first (default 6250 = 0.05 s, as `shakebox bench`)
#     --warmup N     untimed shaken steps before the timed ones (default 2000)
#     --out DIR      where logs go (default: a new directory under ${TMPDIR:-/tmp})
#     --only LIST    comma-separated subset of: shakebox,lammps,liggghts
#     --no-install   do not apt-get install missing peers
#     --lammps-tangential nohistory|mindlin   LAMMPS tangential model (default nohistory, the closest to the thesis)
#     --shakebox-tangential NAME   shakebox's contact.tangential (default the reference tray's haff-werner);
#                    mindlin with --lammps-tangential mindlin times both with a Mindlin spring
#     --liggghts-mesh 1|0   LIGGGHTS walls: moving STL mesh (1, default) or tray-frame planes (0)
# Environment: STEPS, SETTLE, WARMUP override the defaults as well.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "${here}/../.." && pwd)"

steps="${STEPS:-20000}"
settle="${SETTLE:-6250}"
warmup="${WARMUP:-2000}"
out=""
only="shakebox,lammps,liggghts"
install=1
lammps_tangential=nohistory
shakebox_tangential=""
liggghts_mesh=1
shakebox=""
dt=8e-6

while [[ $# -gt 0 ]]; do
  case "$1" in
    --steps) steps="$2"; shift 2 ;;
    --settle) settle="$2"; shift 2 ;;
    --warmup) warmup="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --no-install) install=0; shift ;;
    --lammps-tangential) lammps_tangential="$2"; shift 2 ;;
    --shakebox-tangential) shakebox_tangential="$2"; shift 2 ;;
    --liggghts-mesh) liggghts_mesh="$2"; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "run_peers.sh: unknown option $1" >&2; exit 2 ;;
    *) shakebox="$1"; shift ;;
  esac
done
for v in steps settle warmup; do
  [[ "${!v}" =~ ^[0-9]+$ ]] || { echo "run_peers.sh: --$v needs a whole number, got '${!v}'" >&2; exit 2; }
done
[[ -n "$shakebox" ]] || shakebox="${root}/build/shakebox"
wants() { [[ ",${only}," == *",$1,"* ]]; }

# --- peers: install from Debian's archive if missing ---------------------------------------------
if (wants lammps || wants liggghts) && [[ $install -eq 1 ]]; then
  missing=()
  wants lammps && ! command -v lmp >/dev/null && missing+=(lammps)
  wants liggghts && ! command -v liggghts >/dev/null && missing+=(liggghts)
  command -v mpirun >/dev/null || missing+=(openmpi-bin)
  if [[ ${#missing[@]} -gt 0 ]]; then
    sudo=""
    [[ "$(id -u)" -eq 0 ]] || sudo="sudo"
    echo "installing ${missing[*]} ..." >&2
    if ! DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y "${missing[@]}" >&2; then
      $sudo apt-get update >&2
      DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y "${missing[@]}" >&2
    fi
  fi
fi

if [[ -z "$out" ]]; then out="$(mktemp -d "${TMPDIR:-/tmp}/shakebox-peers.XXXXXX")"; fi
mkdir -p "$out"
out="$(cd "$out" && pwd)"
results="${out}/results.tsv"
printf 'program\tparallel\tsteps\tparticles\tloop_s\tus_per_particle_step\n' > "$results"

mpirun_cmd=(mpirun --oversubscribe)
[[ "$(id -u)" -eq 0 ]] && mpirun_cmd+=(--allow-run-as-root)
# The peers run with OMP_NUM_THREADS=1 (their OpenMP builds: one thread per MPI rank); not
# exported, since shakebox's threads are what --threads sets.

record() {  # program parallel steps particles seconds
  local us
  us="$(awk -v s="$5" -v n="$3" -v p="$4" 'BEGIN { printf "%.6g", s * 1e6 / (n * p) }')"
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$4" "$5" "$us" >> "$results"
  printf '  %-10s %-10s %8s steps  %5s particles  %10.4g s  %8.4g us/particle-step\n' "$1" "$2" "$3" "$4" "$5" "$us" >&2
}

# "Loop time of X on P procs for N steps with M atoms" of the last run in a LAMMPS/LIGGGHTS log.
loop_line() { grep -a 'Loop time of' "$1" | tail -n 1; }
run_peer() {  # name binary deck ranks [extra -var pairs...]
  local name="$1" bin="$2" deck="$3" ranks="$4"; shift 4
  local dir="${out}/${name}_np${ranks}" log line seconds n atoms
  mkdir -p "$dir"
  log="${dir}/log.${name}"
  echo "${name}, ${ranks} MPI rank(s): ${bin} -in ${deck} (log: ${log})" >&2
  # Screen output goes to a file, not -screen none: LIGGGHTS's STL reader writes to the
  # screen unconditionally and crashes without one.
  (cd "$dir" && OMP_NUM_THREADS=1 "${mpirun_cmd[@]}" -np "$ranks" "$bin" -in "$deck" -log "$log" \
      -var steps "$steps" -var settle "$settle" -var warmup "$warmup" "$@" > "${dir}/stdout" 2>&1) || {
    echo "  ${name} failed; see ${dir}/stdout and ${log}:" >&2
    grep -a -h 'ERROR' "${dir}/stdout" "$log" 2>/dev/null | head -n 5 >&2 || true
    return 1
  }
  line="$(loop_line "$log")"
  seconds="$(awk '{ print $4 }' <<< "$line")"
  n="$(sed -E 's/.* for ([0-9]+) steps.*/\1/' <<< "$line")"
  atoms="$(sed -E 's/.* with ([0-9]+) atoms.*/\1/' <<< "$line")"
  [[ "$n" == "$steps" ]] || { echo "  ${name}: last run had ${n} steps, expected ${steps}" >&2; return 1; }
  record "$name" "${ranks}rank" "$n" "$atoms" "$seconds"
}

# The tray's walls for LIGGGHTS's moving-mesh variant: floor and side walls as strips of
# 40 quads across the periodic length, so elements wrap at x = 0 / Lx as the tray moves.
write_tray_stl() {  # dir
  awk -v lx=0.4 -v ly=0.02 -v h=0.01 -v segs=40 -v dir="$1" '
    function facet(f, n, ax, ay, az, bx, by, bz, cx, cy, cz) {
      printf "  facet normal %s\n    outer loop\n", n > f
      printf "      vertex %.9g %.9g %.9g\n      vertex %.9g %.9g %.9g\n      vertex %.9g %.9g %.9g\n", ax, ay, az, bx, by, bz, cx, cy, cz > f
      printf "    endloop\n  endfacet\n" > f
    }
    BEGIN {
      f = dir "/floor.stl"; g = dir "/side_y0.stl"; k = dir "/side_y1.stl"
      print "solid floor" > f; print "solid side_y0" > g; print "solid side_y1" > k
      for (s = 0; s < segs; s++) {
        a = lx * s / segs; b = lx * (s + 1) / segs
        facet(f, "0 0 1", a, 0, 0, b, 0, 0, b, ly, 0); facet(f, "0 0 1", a, 0, 0, b, ly, 0, a, ly, 0)
        facet(g, "0 1 0", a, 0, 0, b, 0, 0, b, 0, h); facet(g, "0 1 0", a, 0, 0, b, 0, h, a, 0, h)
        facet(k, "0 -1 0", a, ly, 0, a, ly, h, b, ly, h); facet(k, "0 -1 0", a, ly, 0, b, ly, h, b, ly, 0)
      }
      print "endsolid floor" > f; print "endsolid side_y0" > g; print "endsolid side_y1" > k
    }'
}

status=0
echo "results in ${out}; ${steps} timed steps after ${settle} settling and ${warmup} shaken steps" >&2

if wants shakebox; then
  if [[ ! -x "$shakebox" ]]; then
    echo "shakebox binary not found at ${shakebox} (pass its path as the argument)" >&2; status=1
  else
    settle_s="$(awk -v n="$settle" -v dt="$dt" 'BEGIN { printf "%.10g", n * dt }')"
    law=()
    [[ -z "$shakebox_tangential" ]] || law=(--set "contact.tangential=${shakebox_tangential}")
    for t in 1 2; do
      dir="${out}/shakebox_t${t}"; mkdir -p "$dir"
      echo "shakebox, ${t} thread(s): ${shakebox} bench ${law[*]} --steps ${steps} --warmup ${warmup} --settle ${settle_s} --threads ${t} --json" >&2
      if "$shakebox" bench "${law[@]}" --steps "$steps" --warmup "$warmup" --settle "$settle_s" --threads "$t" --json \
           > "${dir}/bench.json" 2> "${dir}/stderr"; then
        j="$(tr -d ' \n' < "${dir}/bench.json")"
        seconds="$(sed -E 's/.*"seconds":([-0-9.eE+]+).*/\1/' <<< "$j")"
        particles="$(sed -E 's/.*"particles":([0-9.eE+]+).*/\1/' <<< "$j" | awk '{ printf "%d", $1 }')"
        record shakebox "${t}thread" "$steps" "$particles" "$seconds"
      else
        echo "  shakebox failed; see ${dir}/stderr" >&2; status=1
      fi
    done
  fi
fi

if wants lammps; then
  for np in 1 2; do
    run_peer lammps "$(command -v lmp)" "${here}/lammps_tray.in" "$np" -var tangential "$lammps_tangential" || status=1
  done
fi

if wants liggghts; then
  for np in 1 2; do
    mkdir -p "${out}/liggghts_np${np}" && write_tray_stl "${out}/liggghts_np${np}"
    run_peer liggghts "$(command -v liggghts)" "${here}/liggghts_tray.in" "$np" -var mesh "$liggghts_mesh" || status=1
  done
fi

# --- summary ----------------------------------------------------------------------------------
{
  echo
  echo "machine: $(getconf _NPROCESSORS_ONLN) cores, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
  command -v lmp >/dev/null && echo "lammps:   $(lmp -h 2>/dev/null | grep -m1 'Simulator - ' | sed 's/.*Simulator - //' || true) ($(dpkg-query -W -f='${Version}' lammps 2>/dev/null || true))"
  command -v liggghts >/dev/null && echo "liggghts: $(dpkg-query -W -f='${Version}' liggghts 2>/dev/null || true)"
  # The checkout's commit; the binary is whatever was last built from it.
  [[ -x "$shakebox" ]] && echo "shakebox: $("$shakebox" --version 2>/dev/null || true), ${shakebox} (checkout at $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')$(git -C "$root" diff --quiet 2>/dev/null || echo ' with uncommitted changes'))"
  echo
  printf '%-10s %-9s %10s %12s\n' program parallel loop_s us/p-step
  tail -n +2 "$results" | awk -F'\t' '{ printf "%-10s %-9s %10.4g %12.4g\n", $1, $2, $5, $6 }'
  echo
  echo "shakebox / peer (us per particle-step; < 1: shakebox is faster), same parallel width:"
  awk -F'\t' 'NR > 1 {
      w = $2; sub(/[a-z]+$/, "", w)
      if ($1 == "shakebox") sb[w] = $6; else { peer[$1 "," w] = $6; names[$1] = 1; widths[w] = 1 }
    }
    END {
      for (p in names) for (w in widths) if ((p "," w) in peer && (w in sb))
        printf "  %-9s %s-way: shakebox %.4g / %s %.4g = %.3g\n", p, w, sb[w], p, peer[p "," w], sb[w] / peer[p "," w]
    }' "$results" | sort
} | tee "${out}/summary.txt"
exit $status
