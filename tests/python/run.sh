#!/usr/bin/env bash
# The Python package's tests (docs/python.md): builds the wheel with maturin, installs it into a
# fresh virtual environment (never an editable install: a file missing from the wheel fails the
# tests) and runs the pytest suite against the command line's outputs of the same run.
#
#   .venv-py               created when missing (PyPI): maturin and the test dependencies
#                          (pytest, pandas, numpy, dask[distributed], matplotlib, tqdm)
#   target/py-wheel-venv   created afresh on every run: the wheel alone, installed --no-deps,
#                          the dependencies seen from .venv-py (a .pth line); `pip check`
#                          verifies that the wheel's declared requirements are met there
#   SITSTAND_BIN           the CLI the tests compare with (default target/release/sitstand)
set -euo pipefail
cd "$(dirname "$0")/../.."

tools=.venv-py
requirements=("maturin>=1.7,<2" pytest pandas numpy "dask[distributed]" matplotlib tqdm)
if [[ ! -x $tools/bin/maturin || ! -f $tools/.requirements ]] ||
  [[ "$(cat $tools/.requirements)" != "${requirements[*]}" ]]; then
  python3 -m venv "$tools"
  "$tools/bin/pip" install --quiet --upgrade pip
  "$tools/bin/pip" install --quiet "${requirements[@]}"
  echo "${requirements[*]}" >"$tools/.requirements"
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
"$fresh/bin/pip" check

export SITSTAND_BIN=${SITSTAND_BIN:-$PWD/target/release/sitstand}
[[ -x $SITSTAND_BIN ]] || cargo build --release
cd tests/python
"../../$fresh/bin/python" -m pytest -q -p no:cacheprovider "$@"
