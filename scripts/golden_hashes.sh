#!/usr/bin/env bash
# Golden output hashes: runs every shipped scenario (short where it is long) and two shipped
# sweeps (shortened), and lists the SHA-256 of every deterministic output file.
#
#   scripts/golden_hashes.sh record VTR_BINARY            -> writes tests/data/golden/outputs.sha256
#   scripts/golden_hashes.sh check  VTR_BINARY [WORK_DIR] -> compares; exit 1 and a diff on change
#
# PNG files are hashed by their decoded pixels (the png_pixels tool of the build: $PNG_PIXELS, by
# default BUILD/tests/png_pixels next to BUILD/apps/vtr), so that an encoder setting (compression
# level, filter) is not a change of output. Their hashes were taken from outputs whose bytes
# still matched the byte hashes recorded before the refactor (commit 38e76f5).
#
# Hashed per run: truth.csv, events.jsonl, estimates.csv, hose.csv, registration_clouds.csv and
# every file under frames/.
# CSV files are hashed without the columns whose header starts with "air." (the recorded gust,
# added after the goldens were taken), so the goldens hold the columns that existed before.
# Sweeps: results.csv without the wall-clock columns (wall_time_s, real_time_factor and the
# metrics named *_wall_ms), run from a copy of scenarios/ so the run ids (which hash the sweep's
# relative scenario path) do not depend on where the checkout is.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-}
vtr=${2:-}
if [ "$mode" != record ] && [ "$mode" != check ] || [ -z "$vtr" ]; then
  echo "usage: $0 {record|check} VTR_BINARY [WORK_DIR]" >&2
  exit 2
fi
vtr=$(cd "$(dirname "$vtr")" && pwd)/$(basename "$vtr")
png_pixels=${PNG_PIXELS:-$(dirname "$vtr")/../tests/png_pixels}
if [ ! -x "$png_pixels" ]; then
  echo "golden: no png_pixels tool at $png_pixels (build the png_pixels target or set PNG_PIXELS)" >&2
  exit 2
fi
golden="$here/tests/data/golden/outputs.sha256"
work=${3:-}
if [ -z "$work" ]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
mkdir -p "$work"

# Scenario name and the simulated seconds of its short run ("full" = as shipped).
runs=(
  "airborne_probe_drogue_calm 6"
  "airborne_probe_drogue_light 6"
  "airborne_probe_drogue_moderate 6"
  "boom_lidar_approach 3"
  "boom_lidar_ground_carts 3"
  "conference_room full"
  "falling_bodies full"
  "flash_lidar_demo full"
  "ground_refuel_adaptor 2"
  "ground_refuel_scene full"
  "ground_test_fov30 24"
  "ground_test_fov45 24"
  "ground_test_fov9 24"
  "ground_test_ma3 24"
  "hose_trail_sweep 6"
  "mesh_drop full"
  "multicopter_boom_day 2"
  "multicopter_boom_lowlight 2"
  "rgbd_d435_steps full"
  "robot_arm_demo full"
  "stereo_c12_contact 2"
  "stereo_pseudo_receiver_eo 2"
  "stereo_pseudo_receiver_ir 2"
)

# awk program that prints a CSV file without the columns whose header matches DROP (a regex).
# Quoted fields (JSON values in results.csv) may hold commas; they are split as RFC 4180 says.
csv_without='
  function split_csv(line, field,   n, i, c, quoted, cur) {
    if (index(line, "\"") == 0) return split(line, field, ",")
    n = 0; cur = ""; quoted = 0
    for (i = 1; i <= length(line); ++i) {
      c = substr(line, i, 1)
      if (c == "\"") quoted = !quoted
      if (c == "," && !quoted) { field[++n] = cur; cur = "" } else cur = cur c
    }
    field[++n] = cur
    return n
  }
  { n = split_csv($0, field)
    if (NR == 1) for (i = 1; i <= n; ++i) keep[i] = (field[i] !~ drop)
    line = ""; sep = ""
    for (i = 1; i <= n; ++i) if (!(i in keep) || keep[i]) { line = line sep field[i]; sep = "," }
    print line }'

# Prints the SHA-256 of a file; CSV files without their "air.*" columns, PNG files of their pixels.
hash_file() {
  local file=$1
  case "$file" in
    *.csv) awk -v drop='^air[.]' "$csv_without" "$file" | sha256sum | cut -d' ' -f1 ;;
    *.png) "$png_pixels" "$file" | sha256sum | cut -d' ' -f1 ;;
    *) sha256sum "$file" | cut -d' ' -f1 ;;
  esac
}

# Lists "HASH  LABEL/RELATIVE_PATH" for the deterministic files of a run directory.
hash_run() {
  local label=$1 dir=$2 rel
  local hash
  for rel in truth.csv events.jsonl estimates.csv hose.csv registration_clouds.csv; do
    [ -f "$dir/$rel" ] || continue
    hash=$(hash_file "$dir/$rel")  # a failing hash (unreadable PNG) stops the script
    echo "$hash  $label/$rel"
  done
  if [ -d "$dir/frames" ]; then
    while read -r rel; do
      hash=$(hash_file "$dir/$rel")
      echo "$hash  $label/$rel"
    done < <(cd "$dir" && find frames -type f | LC_ALL=C sort)
  fi
}

# Prints the hash of a sweep's results.csv without the wall-clock columns.
hash_results() {
  awk -v drop='^(wall_time_s|real_time_factor|.*_wall_ms)$' "$csv_without" "$1" | sha256sum | cut -d' ' -f1
}

out="$work/outputs.sha256"
: >"$out"
for entry in "${runs[@]}"; do
  read -r name seconds <<<"$entry"
  args=(run "$name" --out "$work/runs/$name" --overwrite)
  [ "$seconds" != full ] && args+=(--set "duration_s=$seconds")
  echo "golden: run $name (${seconds} s)" >&2
  "$vtr" "${args[@]}" >/dev/null
  hash_run "run/$name" "$work/runs/$name" >>"$out"
done

# Sweeps: the hose trail sweep as shipped; the ground-test grid with one seed and 20 s runs.
# They run from a copy of scenarios/ so that the sweep files keep their relative "scenario:"
# path: the run id hashes that path, and an absolute one would tie the goldens to a checkout.
rm -rf "$work/scenarios"
cp -r "$here/scenarios" "$work/scenarios"
sweep_dir="$work/scenarios/sweeps"
sed -e 's|^set: {duration_s: 120,|set: {duration_s: 20,|' -e 's|^seeds: 5|seeds: 1|' \
  -i "$sweep_dir/ground_test_fov_noise.yaml"
for sweep in hose_trail_airspeed ground_test_fov_noise; do
  echo "golden: sweep $sweep" >&2
  rm -rf "$work/sweeps/$sweep"
  "$vtr" sweep "$sweep_dir/$sweep.yaml" --out "$work/sweeps/$sweep" --jobs "$(nproc)" >/dev/null
  echo "$(hash_results "$work/sweeps/$sweep/results.csv")  sweep/$sweep/results.csv" >>"$out"
done

if [ "$mode" = record ]; then
  mkdir -p "$(dirname "$golden")"
  cp "$out" "$golden"
  echo "golden: wrote $(wc -l <"$golden") hashes to $golden" >&2
  exit 0
fi
if diff -u "$golden" "$out"; then
  echo "golden: all $(wc -l <"$golden") hashes match" >&2
else
  echo "golden: outputs differ from tests/data/golden/outputs.sha256 (outputs kept in $work)" >&2
  trap - EXIT
  exit 1
fi
