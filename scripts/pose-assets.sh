#!/usr/bin/env bash
# Installs the recording page's pose estimator, npm @mediapipe/pose (Apache-2.0; the version
# pinned in scripts/pose-assets/package.json, its checksum verified by npm against
# scripts/pose-assets/package-lock.json's integrity), and copies its files to DIR, where
# `sitstand serve` finds them (--pose-assets DIR, $SITSTAND_POSE_ASSETS, or pose-assets/ beside
# the executable: the default DIR, target/release/pose-assets). Needs node and npm (and the npm
# registry once); ≈ 45 MB. docs/video.md, "In the browser".
#
#   scripts/pose-assets.sh [DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
dir="${1:-$root/target/release/pose-assets}"
command -v npm >/dev/null || { echo "pose-assets.sh: npm is needed (apt-get install npm)" >&2; exit 1; }
work="$root/target/pose-assets-npm"
mkdir -p "$work"
cp "$root/scripts/pose-assets/package.json" "$root/scripts/pose-assets/package-lock.json" "$work/"
# npm ci installs exactly the lockfile's version and fails when the tarball's sha512 differs.
(cd "$work" && npm ci --no-audit --no-fund --ignore-scripts --loglevel=error)
src="$work/node_modules/@mediapipe/pose"
want="$(sed -n 's/.*"@mediapipe\/pose": "\(.*\)".*/\1/p' "$root/scripts/pose-assets/package.json")"
got="$(sed -n 's/^ *"version": "\(.*\)".*/\1/p' "$src/package.json" | head -1)"
[[ "$got" == "$want" ]] || { echo "pose-assets.sh: installed @mediapipe/pose $got, expected $want" >&2; exit 1; }
# The files `sitstand serve` serves (crates/sitstand-serve/src/pose.rs, FILES), and the licence.
files=(pose.js pose_solution_packed_assets_loader.js pose_solution_simd_wasm_bin.js
  pose_solution_wasm_bin.js pose_solution_simd_wasm_bin.wasm pose_solution_wasm_bin.wasm
  pose_solution_packed_assets.data pose_solution_simd_wasm_bin.data pose_web.binarypb
  pose_landmark_lite.tflite pose_landmark_full.tflite pose_landmark_heavy.tflite)
mkdir -p "$dir"
for f in "${files[@]}"; do
  if [[ -f "$src/$f" ]]; then cp "$src/$f" "$dir/$f"; fi
done
for f in pose.js pose_solution_packed_assets.data pose_web.binarypb pose_landmark_full.tflite pose_landmark_lite.tflite; do
  [[ -f "$dir/$f" ]] || { echo "pose-assets.sh: @mediapipe/pose $got has no $f" >&2; exit 1; }
done
[[ -f "$src/LICENSE" ]] && cp "$src/LICENSE" "$dir/LICENSE"
echo "@mediapipe/pose $got" > "$dir/VERSION"
echo "pose-assets.sh: @mediapipe/pose $got in $dir ($(du -sh "$dir" | cut -f1)); sitstand serve --pose-assets $dir"
