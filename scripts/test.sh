#!/usr/bin/env bash
# The project's whole test suite, stage by stage; each stage prints a banner and its time, and a
# table of all stage times closes the run. What it needs and how long each stage takes: README.md.
#
#   SITSTAND_SKIP_OPENSIM=1   skip the OpenSim stage (e.g. offline: it needs PyPI once)
#   SITSTAND_SKIP_BROWSER=1   skip the headless-Chromium stages (the video's among them)
#   SITSTAND_SKIP_API=1       skip the API fuzzing stage (it needs PyPI once)
#   SITSTAND_SKIP_LOAD=1      skip the load test
#   SITSTAND_SKIP_PYTHON=1    skip the Python package's stage (e.g. offline: it needs PyPI once)
#   SITSTAND_RERUN=1          rerun every stage, also those whose inputs are unchanged since
#                             their last pass
#
# A stage whose inputs (scripts/stage_key.py: its files, the binary it runs, the tools' versions,
# the environment) are byte for byte those of its last pass on this machine is not rerun: it says
# so, with the log of that pass (target/test-stages/). A fresh clone (CI) has no passes on record
# and runs every stage.
set -euo pipefail
cd "$(dirname "$0")/.."

times=()
stage() {
  local name=$1
  shift
  local start=$SECONDS
  printf '\n=== %s\n' "$name"
  "$@"
  local took=$((SECONDS - start))
  times+=("$(printf '%5d s  %s' "$took" "$name")")
  printf '=== %s: %d s\n' "$name" "$took"
}

passes=target/test-stages
mkdir -p "$passes"
# once NAME KEY-ARGS COMMAND...: the stage, unless its inputs (KEY-ARGS for scripts/stage_key.py)
# are those of its last pass. The pass is recorded only when the stage exits 0.
once() {
  local name=$1 keyargs=$2
  shift 2
  local slug key
  slug=$(printf '%s' "$name" | tr -c 'A-Za-z0-9' '_' | cut -c1-48)
  # shellcheck disable=SC2086 # KEY-ARGS is a word list
  key=$(python3 scripts/stage_key.py --stage "$name" $keyargs)
  if [[ "${SITSTAND_RERUN:-0}" != 1 && -f "$passes/$slug.pass" && "$(cat "$passes/$slug.pass")" == "$key" ]]; then
    printf '\n=== %s\n' "$name"
    printf 'unchanged since its pass of %s (inputs %s): not rerun; that pass: %s; SITSTAND_RERUN=1 reruns it\n' \
      "$(date -r "$passes/$slug.pass" '+%F %T')" "${key:0:12}" "$passes/$slug.log"
    times+=("$(printf '    - s  %s (unchanged since its last pass)' "$name")")
    return
  fi
  rm -f "$passes/$slug.pass"
  stage "$name" logged "$passes/$slug.log" "$@"
  # shellcheck disable=SC2086
  python3 scripts/stage_key.py --stage "$name" $keyargs >"$passes/$slug.pass"
}
logged() {
  local log=$1
  shift
  "$@" 2>&1 | tee "$log"
}
# What the stages after the Rust tests read besides their own folders: the binary.
binary=target/release/sitstand

# The main command and this one build each dependency once, with one feature set.
stage "feature sets (cargo tree; no compilation)" python3 scripts/check_features.py
stage "formatting (cargo fmt --check)" cargo fmt --all -- --check
# Clippy type-checks every crate once more in check mode (no code generation): lints need it.
stage "lints (cargo clippy -D warnings)" cargo clippy --workspace --all-targets -- -D warnings
# Its inputs: every file of the repository but the other stages' own folders (tests read
# fixtures, docs and the README at run time).
once "Rust tests (cargo test --workspace --release)" \
  "--files . --except tests/browser tests/api tests/python tests/opensim examples/python fuzz scripts/loadtest.py --tool rustc cargo" \
  cargo test --workspace --release
# The binary the browser test runs: already built by the test stage's profile and features.
stage "binary (cargo build --release)" cargo build --release

browser() {
  # report.html in a browser (tests/browser): Debian's headless Chromium driven by playwright-core
  # from npm (which never downloads a browser); Chromium is installed when missing.
  command -v chromium >/dev/null || (apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y chromium)
  (cd tests/browser && npm ci --no-audit --no-fund && npm test)
}
serve_browser() {
  # `sitstand serve`'s pages in the same browser: the advice form against `sitstand advise`, a
  # shared URL, keyboard-only use, the explore page's sliders, a recording uploaded.
  command -v chromium >/dev/null || (apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y chromium)
  (cd tests/browser && { [[ -d node_modules/playwright-core ]] || npm ci --no-audit --no-fund; } && npm run test:serve)
}
video_browser() {
  # The recording page's video path: the side video of ../shared/data/videos/side_5xsts, its pose
  # estimated in the page by @mediapipe/pose (scripts/pose-assets.sh installs it beside the binary
  # when missing; npm, its checksum verified), five rises, the seat-off times written to
  # target/video-browser-seat-off.json. ≈ 5–8 min on 2 cores (BENCHMARKS.md); skips with one
  # line without the video.
  command -v chromium >/dev/null || (apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y chromium)
  [[ -f target/release/pose-assets/pose.js ]] || scripts/pose-assets.sh target/release/pose-assets
  (cd tests/browser && { [[ -d node_modules/playwright-core ]] || npm ci --no-audit --no-fund; } && npm run test:video)
}
if [[ "${SITSTAND_SKIP_BROWSER:-0}" != 1 ]]; then
  seen_by_browser="--files tests/browser tests/fixtures --artefact $binary --tool node npm chromium"
  once "report in headless Chromium (tests/browser)" "$seen_by_browser" browser
  once "web application in headless Chromium (tests/browser/serve.test.mjs)" "$seen_by_browser" serve_browser
  once "a video's pose in the recording page (tests/browser/video.test.mjs)" \
    "--files tests/browser tests/fixtures scripts/pose-assets.sh scripts/pose-assets --artefact $binary --tool node npm chromium" \
    video_browser
fi

# The JSON API fuzzed against its own OpenAPI document (schemathesis from PyPI in .venv-api,
# created when missing): no 5xx, every answer as documented (docs/serve.md).
if [[ "${SITSTAND_SKIP_API:-0}" != 1 ]]; then
  once "API fuzzed against its OpenAPI document (tests/api, schemathesis)" \
    "--files tests/api --artefact $binary --venv .venv-api --tool python3" tests/api/run.sh
fi

# A bounded load test on loopback: 20 clients for 30 s (advice and the coarse study, every
# request different, one per client every 3 s): no errors, the server's memory flat, latency
# figures printed (BENCHMARKS.md).
if [[ "${SITSTAND_SKIP_LOAD:-0}" != 1 ]]; then
  once "load test of sitstand serve (20 clients, 30 s, loopback)" \
    "--files scripts/loadtest.py --artefact $binary --tool python3" \
    python3 scripts/loadtest.py --clients 20 --seconds 30 --profile mixed-paced
fi

# The Python package (docs/python.md): the wheel built with maturin, installed into a fresh
# virtual environment, its pytest suite against the CLI's outputs (with the Dask shard identity).
# Creates .venv-py (maturin, pytest, pandas, numpy, dask[distributed], matplotlib, tqdm and the
# video extra's smaller set, mediapipe 0.10.14 among them, from PyPI) when missing; the video
# tests read ../shared/data/videos.
if [[ "${SITSTAND_SKIP_PYTHON:-0}" != 1 ]]; then
  # The wheel is built from the crates; the tests compare with the binary's files.
  once "Python package (wheel, fresh venv, pytest: tests/python)" \
    "--files crates Cargo.toml Cargo.lock tests/python tests/fixtures examples/python docs --artefact $binary --outside ../shared/data/videos --venv .venv-py --tool rustc cargo python3" \
    tests/python/run.sh
fi

# OpenSim interoperability (docs/opensim.md): OpenSim 4.6 loads sitstand's exports and its
# inverse dynamics agrees with sitstand's to 1e-3 N·m. Creates .venv-osim (opensim from PyPI,
# ~72 MB) when missing.
if [[ "${SITSTAND_SKIP_OPENSIM:-0}" != 1 ]]; then
  # The checks also read sitstand's constants from the sources and the models in ../shared.
  once "OpenSim interoperability (tests/opensim)" \
    "--files tests/opensim tools tests/fixtures crates --artefact $binary --outside ../shared/models --venv .venv-osim --tool python3" \
    tests/opensim/run.sh
fi

# README.md's install step, as written, into a temporary root (it reuses target/: seconds), and
# the installed command runs from the PATH. crates/sitstand-cli/tests/readme.rs runs the README's
# example commands.
readme_install() {
  local root line
  root=$(mktemp -d)
  line=$(grep -m1 '^cargo install --path' README.md)
  echo "$line  (CARGO_INSTALL_ROOT=$root)"
  CARGO_INSTALL_ROOT=$root bash -c "$line"
  PATH="$root/bin:$PATH" sitstand --version
  rm -rf "$root"
}
stage "README install step (cargo install, temporary root)" readme_install

printf '\n=== all stages passed in %d s\n' "$SECONDS"
printf '%s\n' "${times[@]}"
