#!/usr/bin/env python3
"""The digest of everything a stage of scripts/test.sh reads, so that a rerun can skip a stage
whose inputs are byte for byte those of its last pass (README.md, "Run the tests").

    stage_key.py --stage NAME [--files PATH ...] [--except PATH ...] [--artefact FILE ...]
                 [--outside DIR ...] [--venv DIR ...] [--tool NAME ...]

The digest covers, in order:
- the stage's name;
- the environment that steers builds and tests: every variable named SITSTAND_* (but
  SITSTAND_RERUN), PROPTEST_*, RUST*, CARGO*, PATH and GAIT10DOF18MUSC;
- the versions of the tools the stage runs (`--tool`, names from VERSION_COMMANDS; a missing
  tool counts as "missing");
- the repository's files under `--files` (tracked and untracked, not ignored: what `git ls-files
  -co --exclude-standard` lists, with their working-tree contents, so uncommitted edits count),
  leaving out those under `--except`;
- build artefacts by content (`--artefact`, e.g. the release binary the stage runs);
- data outside the repository by name, size and modification time (`--outside`, e.g.
  ../shared/models; read-only inputs too large to hash on every run);
- virtual environments the stage creates or uses (`--venv`): their `pyvenv.cfg` and the names of
  their installed distributions with versions (`*.dist-info`); a missing one counts as missing.

test.sh computes the digest before a stage, to decide, and again after it passes, to record:
a stage that creates its virtual environment is skipped by the next run only if that
environment is still the same.

Prints the hex SHA-256. Fails (exit 2) if an artefact is missing: a stage that has nothing to run
cannot have passed. Outside a git checkout it prints a key never seen before, so every stage runs.
"""
import argparse
import hashlib
import os
import subprocess
import sys


VERSION_COMMANDS = {
    "rustc": ["rustc", "-vV"],
    "cargo": ["cargo", "-V"],
    "python3": ["python3", "-VV"],
    "node": ["node", "--version"],
    "npm": ["npm", "--version"],
    "chromium": ["chromium", "--version"],
}


def under(path, prefixes):
    return any(path == p or path.startswith(p.rstrip("/") + "/") for p in prefixes)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--stage", required=True)
    ap.add_argument("--files", nargs="*", default=[])
    ap.add_argument("--except", dest="excluded", nargs="*", default=[])
    ap.add_argument("--artefact", nargs="*", default=[])
    ap.add_argument("--outside", nargs="*", default=[])
    ap.add_argument("--venv", nargs="*", default=[])
    ap.add_argument("--tool", nargs="*", default=[], choices=sorted(VERSION_COMMANDS))
    args = ap.parse_args()

    h = hashlib.sha256()

    def put(*parts):
        for p in parts:
            b = p if isinstance(p, bytes) else str(p).encode()
            h.update(len(b).to_bytes(8, "little"))
            h.update(b)

    put("stage", args.stage)
    for k in sorted(os.environ):
        if k == "SITSTAND_RERUN":
            continue
        if k.startswith(("SITSTAND_", "PROPTEST_", "RUST", "CARGO")) or k in ("PATH", "GAIT10DOF18MUSC"):
            put("env", k, os.environ[k])
    for tool in args.tool:
        try:
            out = subprocess.run(VERSION_COMMANDS[tool], capture_output=True, timeout=60).stdout
        except (OSError, subprocess.TimeoutExpired):
            out = b""
        put("tool", tool, out if out else b"missing")
    if args.files:
        try:
            listed = subprocess.run(
                ["git", "ls-files", "-z", "-co", "--exclude-standard", "--", *args.files],
                capture_output=True, check=True).stdout
        except (OSError, subprocess.CalledProcessError):
            # Not a git checkout (or no git): the files cannot be listed, so no pass can be
            # matched; a key never seen before makes the stage run.
            print("unlisted-" + os.urandom(16).hex())
            return 0
        for path in sorted(set(p.decode() for p in listed.split(b"\0") if p)):
            if under(path, args.excluded):
                continue
            try:
                with open(path, "rb") as f:
                    put("file", path, hashlib.sha256(f.read()).digest())
            except FileNotFoundError:  # tracked, deleted in the working tree
                put("deleted", path)
    for path in args.artefact:
        if not os.path.isfile(path):
            print(f"stage_key.py: artefact {path} is missing", file=sys.stderr)
            return 2
        d = hashlib.sha256()
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                d.update(block)
        put("artefact", path, d.digest())
    for top in args.outside:
        for root, dirs, files in os.walk(top):
            dirs.sort()
            for name in sorted(files):
                p = os.path.join(root, name)
                st = os.stat(p)
                put("outside", os.path.relpath(p, top), st.st_size, st.st_mtime_ns)
    for venv in args.venv:
        cfg = os.path.join(venv, "pyvenv.cfg")
        if not os.path.isfile(cfg):
            put("venv missing", venv)
            continue
        with open(cfg, "rb") as f:
            put("venv", venv, f.read())
        lib = os.path.join(venv, "lib")
        for py in sorted(os.listdir(lib)) if os.path.isdir(lib) else []:
            site = os.path.join(lib, py, "site-packages")
            if os.path.isdir(site):
                for name in sorted(os.listdir(site)):
                    if name.endswith(".dist-info"):
                        put("dist", py, name)
    print(h.hexdigest())
    return 0


if __name__ == "__main__":
    sys.exit(main())
