#!/usr/bin/env python3
"""Where scripts/test.sh spent its time: the stages, and each ctest test with its labels.

  test_profile.py OUT.json --stage NAME=SECONDS... [--ctest BUILD_DIR JUNIT.xml]...

Prints the stages and the slowest tests, and writes them as JSON (the file docs/testing.md's profile is
generated from, once published: scripts/docs.py publish test-time OUT.json).
"""
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def labels(build_dir):
    out = subprocess.run(["ctest", "--show-only=json-v1"], cwd=build_dir, capture_output=True, text=True)
    if out.returncode != 0:
        return {}
    found = {}
    for t in json.loads(out.stdout).get("tests", []):
        for p in t.get("properties", []):
            if p.get("name") == "LABELS":
                found[t["name"]] = p.get("value", [])
    return found


def tests(build_dir, junit, lane):
    if not Path(junit).is_file():
        return []
    names = labels(build_dir)
    rows = []
    for case in ET.parse(junit).getroot().iter("testcase"):
        name = case.get("name", "")
        rows.append({"name": name, "lane": lane, "seconds": float(case.get("time", "0") or 0),
                     "status": case.get("status", ""), "labels": names.get(name, [])})
    return rows


def cpu():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown CPU"


def family():
    flags = Path("/proc/cpuinfo").read_text() if Path("/proc/cpuinfo").exists() else ""
    return os.uname().machine + ("-avx512" if " avx512f" in flags else "-avx2" if " avx2" in flags else "")


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    out, stages, runs = Path(argv[1]), [], []
    i = 2
    while i < len(argv):
        if argv[i] == "--stage":
            name, _, seconds = argv[i + 1].partition("=")
            stages.append({"name": name, "seconds": float(seconds)})
            i += 2
        elif argv[i] == "--ctest":
            runs += tests(argv[i + 1], argv[i + 2], Path(argv[i + 1]).name)
            i += 3
        else:
            sys.exit(f"test_profile: unexpected argument '{argv[i]}'")
    commit = subprocess.run(["git", "-C", str(ROOT), "describe", "--always", "--dirty"], capture_output=True,
                            text=True).stdout.strip()
    profile = {"total_seconds": sum(s["seconds"] for s in stages), "stages": stages, "commit": commit,
               "machine": {"cpu": cpu(), "cores": os.cpu_count(), "family": family()}, "tests": runs}
    out.write_text(json.dumps(profile, indent=1) + "\n")
    print("test.sh: time per stage")
    for s in stages:
        print(f"  {s['name']:<24} {s['seconds']:7.0f} s")
    print(f"  {'total':<24} {profile['total_seconds']:7.0f} s ({profile['total_seconds'] / 60:.1f} min)")
    if runs:
        print("test.sh: the slowest tests")
        for t in sorted(runs, key=lambda t: -t["seconds"])[:15]:
            print(f"  {t['seconds']:7.1f} s  {t['lane']:<11} {t['name'][:80]}  [{','.join(t['labels'])}]")
    print(f"test.sh: profile -> {out}")


if __name__ == "__main__":
    main(sys.argv)
