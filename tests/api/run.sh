#!/usr/bin/env bash
# The API of `sitstand serve` fuzzed against its own OpenAPI document (/api/openapi.json) with
# schemathesis (from PyPI, in .venv-api, created when missing): a bounded number of generated
# requests per operation, valid and invalid; no answer may be a server error (5xx), and every
# answer must have a documented status, content type and schema. The server runs on 127.0.0.1
# only, with the cache off so that every request is computed.
#
#   SITSTAND_BIN   the binary (default target/release/sitstand)
#   API_EXAMPLES   generated requests per operation and phase (default 25)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${SITSTAND_BIN:-target/release/sitstand}
examples=${API_EXAMPLES:-25}
venv=.venv-api
if [[ ! -x $venv/bin/st ]]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet --disable-pip-version-check schemathesis==4.32.5
fi
out=$(mktemp -d)
"$bin" serve --port 0 --cache-mb 0 >"$out/url" 2>"$out/stderr" &
pid=$!
trap 'kill -INT $pid 2>/dev/null || true; wait $pid 2>/dev/null || true; rm -rf "$out"' EXIT
for _ in $(seq 100); do
  grep -q http "$out/url" 2>/dev/null && break
  sleep 0.1
done
url=$(grep -o 'http://127\.0\.0\.1:[0-9]*' "$out/url")
echo "fuzzing $url/api/openapi.json ($examples examples per operation and phase)"
# Schemathesis keeps its example database under the working directory: keep it out of the tree.
(cd "$out" && "$OLDPWD/$venv/bin/st" run "$url/api/openapi.json" --url "$url" \
  --checks not_a_server_error,status_code_conformance,content_type_conformance,response_schema_conformance,response_headers_conformance \
  --phases examples,coverage,fuzzing --max-examples "$examples" --workers 1 --request-timeout 60 \
  --seed 20180177 --generation-database none --suppress-health-check too_slow,filter_too_much)
# The server survived every request: it still answers and stops cleanly.
curl -sf "$url/api/health" >/dev/null
kill -INT $pid
wait $pid
trap 'rm -rf "$out"' EXIT
echo "the server stopped cleanly after the fuzzing"
