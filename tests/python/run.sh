#!/usr/bin/env bash
# The Python package's tests (docs/python.md): builds the wheel with maturin, installs it into a
# fresh virtual environment (never an editable install: a file missing from the wheel fails the
# tests) and runs the pytest suite against the command line's outputs of the same run.
#
#   .venv-py               created when missing (PyPI): maturin and the test dependencies
#                          (pytest, pandas, numpy, dask[distributed], matplotlib, tqdm) and the
#                          `video` extra's minimal set (docs/video.md, "In Python"): mediapipe
#                          0.10.14 installed --no-deps beside numpy<2, protobuf 4, absl-py, attrs,
#                          flatbuffers, matplotlib and opencv-python-headless (not its jax, jaxlib,
#                          opencv-contrib-python and sounddevice, which pose estimation never imports)
#   target/py-wheel-venv   created afresh on every run: the wheel alone, installed --no-deps,
#                          the dependencies seen from .venv-py (a .pth line); `pip check`
#                          verifies that the wheel's declared requirements are met there
#   SITSTAND_BIN           the CLI the tests compare with (default target/release/sitstand)
set -euo pipefail
cd "$(dirname "$0")/../.."

tools=.venv-py
requirements=("maturin>=1.7,<2" pytest pandas "dask[distributed]" matplotlib tqdm)
# The video extra's smaller set, as `python -m sitstand.install_video` installs it (its MINIMAL;
# matplotlib and pandas are above), then mediapipe --no-deps. mediapipe 0.10.14 has wheels for
# CPython 3.9-3.12 only: elsewhere NumPy is not pinned and the video tests skip.
if python3 -c 'import sys; sys.exit(not (3, 9) <= sys.version_info[:2] <= (3, 12))'; then
  requirements+=("numpy<2" "protobuf>=4.25.3,<5" absl-py "attrs>=19.1.0" "flatbuffers>=2.0" opencv-python-headless)
  video=(mediapipe==0.10.14)
else
  requirements+=(numpy)
  video=()
fi
if [[ ! -x $tools/bin/maturin || ! -f $tools/.requirements ]] ||
  [[ "$(cat $tools/.requirements)" != "${requirements[*]} ${video[*]}" ]]; then
  python3 -m venv "$tools"
  "$tools/bin/pip" install --quiet --upgrade pip
  "$tools/bin/pip" install --quiet "${requirements[@]}"
  if ((${#video[@]})); then
    "$tools/bin/pip" install --quiet --no-deps "${video[@]}"
  fi
  echo "${requirements[*]} ${video[*]}" >"$tools/.requirements"
fi

rm -rf target/wheels
"$tools/bin/maturin" build --release --quiet -m crates/sitstand-py/Cargo.toml --out target/wheels
wheel=$(ls target/wheels/sitstand-*.whl)
echo "built $wheel ($(du -h "$wheel" | cut -f1))"

fresh=target/py-wheel-venv
rm -rf "$fresh"
python3 -m venv "$fresh"
site=$("$tools/bin/python" -c 'import sysconfig; print(sysconfig.get_path("purelib"))')
here=$("$fresh/bin/python" -c 'import sysconfig; print(sysconfig.get_path("purelib"))')
echo "import site; site.addsitedir('$site')" >"$here/zz-sitstand-test-deps.pth"
"$fresh/bin/pip" install --quiet --no-deps --no-index "$wheel"
# Every declared requirement met, but mediapipe's that the minimal video set leaves out on purpose.
if ! out=$("$fresh/bin/pip" check 2>&1); then
  left=$(grep -vE '^mediapipe 0\.10\.14 requires (jax|jaxlib|opencv-contrib-python|sounddevice)[ ,>=<.0-9]*(,|$)' <<<"$out" || true)
  if [[ -n $left ]]; then
    echo "$out" >&2
    exit 1
  fi
fi

export SITSTAND_BIN=${SITSTAND_BIN:-$PWD/target/release/sitstand}
[[ -x $SITSTAND_BIN ]] || cargo build --release
cd tests/python
"../../$fresh/bin/python" -m pytest -q -p no:cacheprovider "$@"
