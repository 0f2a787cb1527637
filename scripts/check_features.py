#!/usr/bin/env python3
"""Fails when a workspace crate builds a shared dependency with another feature set than the
whole-workspace test build does: the main command (`cargo run --release`) and the test command
(`cargo test --workspace --release`) would then compile that dependency, and everything above it,
twice. The fix is to add the missing features to crates/sitstand-workspace-hack/Cargo.toml.
Uses `cargo tree` only (no compilation; a few seconds)."""
import re
import subprocess
import sys


def features(args):
    out = subprocess.run(
        ["cargo", "tree", "--prefix", "none", "-f", "{p}|{f}"] + args,
        capture_output=True, text=True, check=True,
    ).stdout
    found = {}
    for line in out.splitlines():
        if "|" not in line:
            continue
        package, feats = line.split("|", 1)
        package = re.sub(r" \(.*?\)", "", package).strip()
        feats = feats.replace(" (*)", "").strip()
        found.setdefault(package, set()).update(f for f in feats.split(",") if f)
    return found


def main():
    everything = features(["--workspace", "-e", "normal,build,dev"])
    builds = [["-p", "sitstand-cli", "-e", "normal,build"]]  # the main command
    members = [p for p in everything if p.startswith("sitstand")]
    for m in members:
        builds.append(["-p", m.split()[0], "-e", "normal,build,dev"])
    bad = []
    for b in builds:
        for package, feats in features(b).items():
            if feats != everything.get(package):
                bad.append(f"  {' '.join(b)}: {package} {sorted(feats)} != workspace {sorted(everything[package])}")
    if bad:
        print("feature sets differ (add the features to crates/sitstand-workspace-hack):")
        print("\n".join(sorted(set(bad))))
        sys.exit(1)
    print(f"feature sets: one per dependency across {len(builds)} builds")


main()
