#!/usr/bin/env python3
"""Every measured number in README.md and docs/ comes from a committed result file under results/published/.

  scripts/docs.py write              regenerate every marked region and figure from results/published/
  scripts/docs.py check [--root DIR] exit 1 naming each region or figure that differs from what `write` makes
  scripts/docs.py publish KIND SRC   copy a finished result into results/published/ (KIND below), with the
                                     machine it ran on
  scripts/docs.py self-test          check that `check` fails on a hand-edited table

A region is the text between `<!-- generated: NAME -->` and `<!-- end generated: NAME -->`. Re-measuring is:
run, publish, write (docs/performance.md, "Re-measuring").
"""
import argparse
import csv
import io
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DOCS = ["README.md", "docs/results.md", "docs/performance.md", "docs/lm.md", "docs/contributing.md",
        "docs/testing.md"]
MARK = re.compile(r"<!-- generated: ([a-z0-9-]+) -->\n(.*?)<!-- end generated: \1 -->\n", re.S)
# the published kinds: what `publish` copies, and from where
SWEEPS = {"quick": "<= 90 s", "paper": "<= 15 min", "paper-oracle": "", "bounds": ""}  # name: its time target
FIGURES = {  # docs image <- published file
    "docs/images/paper_oracle_success_generic.png": "paper-oracle/figures/success_generic.png",
    "docs/images/paper_offline_success_generic.png": "paper/figures/success_generic.png",
    "docs/images/paper_panel_ripe.png": "paper/figures/panel_ripe.png",
    "docs/images/report.png": "paper/report.png",
}
GENERIC = ["ripe", "container", "dry", "non-electronic", "stable", "content", "hot", "sweepable", "sharp"]
PERSONAL = ["favorite-food", "preferred-dish", "object-to-avoid"]


class Missing(Exception):
    pass


def load(pub, rel, kind="json"):
    path = pub / rel
    if not path.is_file():
        raise Missing(f"{path.relative_to(pub.parent.parent)}: missing (scripts/docs.py publish makes it)")
    text = path.read_text(encoding="utf-8")
    return json.loads(text) if kind == "json" else text


def num(v, digits=2):
    return "" if v is None else f"{v:.{digits}f}"


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


def cells(summary):
    return {(c["scenario"], c["method"]): c for c in summary["cells"]}


def mean(cs, scenario, method):
    c = cs.get((scenario, method))
    return num(c["mean"]) if c else ""


def triple(cs, s, methods=("plga", "lga", "gcbc")):
    return " / ".join(mean(cs, s, m) or "-" for m in methods)


def origin(machine, summary=None):
    """One line: which commit on which machine made a result."""
    rev = machine.get("commit", "")
    if summary:
        revs = summary["context"].get("git_revisions", [])
        rev = ", ".join(revs) or rev
    family = f", CPU family {machine['family']}" if machine.get("family") else ""
    return f"{machine['cpu']} ({machine['cores']} cores{family}, {machine['os']}), {machine['date']}, build {rev}"


# ---- the regions: each returns its markdown from results/published ----

def paper_numbers():
    return json.loads((ROOT / "assets/paper/results.json").read_text())


def region_headline(pub):
    off, ora, paper = cells(load(pub, "paper/summary.json")), cells(load(pub, "paper-oracle/summary.json")), paper_numbers()
    rows = []
    for s in GENERIC + PERSONAL:
        personal = s in PERSONAL
        p = paper["personalised" if personal else "generic"][s]
        active = (f"{mean(off, s, 'active-plga') or '-'} / {mean(ora, s, 'active-plga') or '-'} / "
                  f"{p['active-plga']:.2f}") if personal else ""
        rows.append([s, mean(off, s, "floor"), triple(off, s), triple(ora, s),
                     f"{p['plga']:.2f} / {p['lga']:.2f} / {p['gcbc']:.2f}", active])
    return table(["scenario", "floor", "offline: PLGA / LGA / GCBC", "oracle: PLGA / LGA / GCBC",
                  "paper: PLGA / LGA / GCBC", "active PLGA: offline / oracle / paper"], rows)


def region_paper_sweep(pub):
    so, sr = load(pub, "paper/summary.json"), load(pub, "paper-oracle/summary.json")
    off, ora, paper = cells(so), cells(sr), paper_numbers()
    rows = []
    for s in GENERIC + PERSONAL:
        personal = s in PERSONAL
        p = paper["personalised" if personal else "generic"][s]
        rows.append([
            s, mean(off, s, "floor"), mean(ora, s, "outline"), triple(off, s),
            triple(off, s, ("active-plga", "active-lga")) if personal else "",
            triple(ora, s), triple(ora, s, ("active-plga", "active-lga")) if personal else "",
            mean(ora, s, "ceiling"), f"{p['plga']:.2f} / {p['lga']:.2f} / {p['gcbc']:.2f}",
            f"{p['active-plga']:.2f}" if personal else ""])
    mo, mr = load(pub, "paper/machine.json"), load(pub, "paper-oracle/machine.json")
    return (table(["scenario", "floor", "outline floor", "offline LM: PLGA / LGA / GCBC",
                   "active PLGA / active LGA", "oracle LM: PLGA / LGA / GCBC", "active PLGA / active LGA",
                   "ceiling", "paper: PLGA / LGA / GCBC", "paper active PLGA"], rows)
            + f"\nOffline: {so['context']['items']} items, {origin(mo, so)}.  \n"
            f"Oracle: {sr['context']['items']} items, {origin(mr, sr)}.\n")


def claims(report):
    """The rows of a report.md's Claims table."""
    m = re.search(r"^## Claims\n\n(.*?)\n\n", report, re.S | re.M)
    if not m:
        raise Missing("report.md has no Claims table")
    rows = [[c.strip() for c in line.strip().strip("|").split("|")] for line in m.group(1).splitlines()]
    return [r for r in rows[2:]]


def region_verdicts(pub):
    off, ora = claims(load(pub, "paper/report.md", "text")), claims(load(pub, "paper-oracle/report.md", "text"))
    by_claim = {r[0]: r for r in ora}
    rows = []
    for r in off:
        o = by_claim.get(r[0], ["", "", "", ""])
        rows.append([r[0], f"{r[1]} ({r[3]})", f"{o[1]} ({o[3]})" if o[1] else "", r[2]])
    return table(["claim", "offline LM (verdict)", "oracle LM (verdict)", "paper"], rows)


def region_sweep_timing(pub):
    rows = []
    machines = set()
    for name, target in SWEEPS.items():
        s, m = load(pub, f"{name}/summary.json"), load(pub, f"{name}/machine.json")
        t = s["timing"]
        stages = " / ".join(num(t[k]["mean_s"]) for k in ("demos", "render", "lm", "train", "eval"))
        rows.append([f"`bench/{name}.yaml`", s["context"]["items"], f"{s['context']['wall_seconds']:.0f} s",
                     "/".join(str(w) for w in s["context"]["workers"]),
                     f"{num(t['total']['mean_s'])} s ({stages})", t["policies_reused"], target])
        machines.add(origin(m, s))
    return (table(["experiment", "items", "wall time", "workers", "per item (demos / render / LM / training / evaluation)",
                   "items that loaded a policy", "target"], rows)
            + "".join(f"\n{m}." for m in sorted(machines)) + " Each run alone on the machine.\n")


PERF = {  # benchmark: what it measures, its target
    "BM_BulletStep10Objects": ("Bullet steps, 10-object scene", ""),
    "BM_RenderRgbSegRipe": ("RGB + segmentation frame at 128 x 256, ripe scene (4 objects)", ">= 1,000 frames/s"),
    "BM_RenderRgbSeg10Objects": ("RGB + segmentation frame at 128 x 256, 10 objects", ""),
    "BM_CaptionAndMask": ("caption + mask of a rendered scene", ""),
    "BM_PickAndPlacePrimitive": ("pick-and-place primitive, fresh world, until at rest", ">= 50/s"),
    "BM_EpisodeObserveStepObserve": ("episode: observe, ground, execute on a fresh world, observe", ""),
    "BM_OfflineAbstractionAnswer": ("offline model: an abstraction answer", ""),
    "BM_OfflinePreferenceAnswer": ("offline model: a preference answer, the scene's profiles built", ""),
    "BM_OfflinePreferenceAnswerCold": ("offline model: the first preference answer of a scene", ""),
    "BM_OfflineLoadKnowledge": ("offline model: loading WordNet and the vectors", ""),
}


def duration(b):
    t = b["real_time"] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b.get("time_unit", "ns")]
    return f"{t * 1e6:.0f} µs" if t < 1e-3 else (f"{t * 1e3:.2f} ms" if t < 1 else f"{t:.2f} s"), t


def region_perf_micro(pub):
    perf, m = load(pub, "perf/plga-perf.json"), load(pub, "perf/machine.json")
    rows = []
    for b in perf["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"]).split("/")[0]
        what, target = PERF.get(name, (name, ""))
        text, seconds = duration(b)
        rows.append([what, f"{text} ({1 / seconds:,.0f}/s)", target, f"`{name}`"])
    c = perf["context"]
    return (table(["what", "median time (rate)", "target", "benchmark"], rows)
            + f"\n`plga-perf --benchmark_repetitions=3`, one core, {c.get('num_cpus', '')} CPUs at "
            f"{c.get('mhz_per_cpu', '')} MHz; {origin(m)}.\n")


def region_python_overhead(pub):
    perf, py, m = load(pub, "perf/plga-perf.json"), load(pub, "perf/python-step.json"), load(pub, "perf/machine.json")
    cpp = [b for b in perf["benchmarks"] if b.get("run_name", b["name"]).startswith("BM_EpisodeObserveStepObserve")
           and b.get("aggregate_name", "median") == "median"]
    if not cpp:
        raise Missing("perf/plga-perf.json has no BM_EpisodeObserveStepObserve median")
    c = cpp[0]["real_time"] / {"ns": 1e6, "us": 1e3, "ms": 1.0, "s": 1e-3}[cpp[0].get("time_unit", "ns")]
    p = py["median_ms"]
    return (table(["episode (reset + step of the oracle's choice, ripe)", "C++", "Python", "overhead"],
                  [["median", f"{c:.2f} ms", f"{p:.2f} ms", f"{(p / c - 1) * 100:+.1f}%"]])
            + f"\n{origin(m)}.\n")


def region_training_peer(pub):
    t, m = load(pub, "perf/bench-policy.json"), load(pub, "perf/machine.json")
    rows = []
    for r in t["rows"]:
        peer = f"{r['peer']:,.0f}" if r["peer"] else ""
        ratio = f"{r['cpp'] / r['peer']:.2f}x" if r["peer"] else ""
        rows.append([r["policy"], f"{r['cpp']:,.0f} {r['unit']}", peer, ratio])
    return (table(["policy", "C++", "PyTorch peer", "ratio"], rows)
            + f"\nOne thread each, medians of 3; {t['seconds_per_mask_model']:.2f} s per mask model in C++; "
            f"PyTorch {t['torch']}; {origin(m)}.\n")


def lm_eval_table(pub, rel):
    report = load(pub, rel)
    rows, f1s, floors, lgas, exact, generic, sure = [], [], [], [], 0, 0, 0
    for r in report["results"]:
        plga = r["plga"]
        f1 = plga.get("f1")
        if f1 is not None:
            f1s.append(f1)
            floors.append(r["floor"].get("f1") or 0.0)
            lgas.append(r["lga"].get("f1") or 0.0)
            exact += bool(plga.get("exact"))
        if r["scenario"] in GENERIC and r.get("entropy_bits") is not None:
            generic += 1
            sure += r["entropy_bits"] < 1.0
        rows.append([r["scenario"], r.get("top_preference", "-"), num(r.get("top_score")), num(r.get("entropy_bits")),
                     num(plga.get("precision")), num(plga.get("recall")), num(f1), "yes" if plga.get("exact") else "no",
                     num(r["lga"].get("f1")), num(r["floor"].get("f1"))])
    models = sorted({f"{r['backend']} {r['model']}".strip() for r in report["results"]})
    mean = lambda xs: sum(xs) / len(xs)
    tail = ""
    if f1s:
        tail = (f"\nMean PLGA F1 {mean(f1s):.3f} over {len(f1s)} scenarios, against a floor (the command-only "
                f"answers) of {mean(floors):.2f} and LGA's own {mean(lgas):.2f}; the exact relevant set on {exact}")
        tail += f"; entropy below 1 bit on {sure} of {generic} generic scenarios" if generic else ""
        tail += f". Model {', '.join(models)}, prompts {report['prompts']}.\n"
    return table(["scenario", "top preference", "p", "H bits", "PLGA P", "R", "F1", "exact", "LGA F1", "floor F1"],
                 rows) + tail


def region_lm_eval_paper(pub):
    return lm_eval_table(pub, "lm-eval/paper.json")


def region_lm_eval_heldout(pub):
    return lm_eval_table(pub, "lm-eval/heldout.json")


def region_test_time(pub):
    t = load(pub, "test-time.json")
    stages = ", ".join(f"{s['name']} {s['seconds']:.0f} s" for s in t["stages"])
    return (f"From a clean clone, `scripts/test.sh` took {t['total_seconds'] / 60:.0f} minutes "
            f"({t['total_seconds']:.0f} s: {stages}) on {t['machine']['cpu']} ({t['machine']['cores']} cores"
            f"{', CPU family ' + t['machine']['family'] if t['machine'].get('family') else ''}), "
            f"build {t['commit']}.\n")


def region_test_profile(pub):
    t = load(pub, "test-time.json")
    rows = [[s["name"], f"{s['seconds']:.0f} s"] for s in t["stages"]]
    slow = sorted(t.get("tests", []), key=lambda x: -x["seconds"])[:12]
    return (table(["stage of scripts/test.sh", "wall time"], rows) + "\n"
            + table(["slowest ctest tests (unsanitized pass)", "seconds", "labels"],
                    [[f"`{x['name']}`", f"{x['seconds']:.0f}", ", ".join(x.get("labels", []))] for x in slow]))


def region_tree_stats(pub):
    t = load(pub, "tree-stats.json")
    c = t["commits"]
    touched = {**c["by_area"], **c["by_src_module"]}
    rows = [[f"`{name}`", m["files"], m["lines"], touched.get(name, ""),
             ", ".join(f"`{f['path'].rsplit('/', 1)[-1]}` {f['lines']}" for f in m["largest"])]
            for name, m in sorted(t["modules"].items())]
    return (table(["module", "files", "lines", "commits touching it", "largest files (lines)"], rows)
            + f"\n{t['totals']['files']} source files, {t['totals']['lines']} lines (limits: "
            f"{t['limits']['file_lines']} lines a file, {t['limits']['function_lines']} a function without a comment "
            f"saying why); {c['total']} commits, {c['readme_share'] * 100:.0f}% of them touching README.md. "
            f"`scripts/tree_stats.py --json` at {t.get('commit', 'the published commit')}.\n")


REGIONS = {
    "headline": region_headline, "paper-sweep": region_paper_sweep, "verdicts": region_verdicts,
    "sweep-timing": region_sweep_timing, "perf-micro": region_perf_micro, "lm-eval-paper": region_lm_eval_paper,
    "lm-eval-heldout": region_lm_eval_heldout, "test-time": region_test_time, "test-profile": region_test_profile,
    "tree-stats": region_tree_stats, "python-overhead": region_python_overhead,
    "training-peer": region_training_peer,
}


def render(root):
    """{doc path: (current text, regenerated text)} and the problems found."""
    pub, out, problems, seen = root / "results/published", {}, [], set()
    for rel in DOCS:
        path = root / rel
        if not path.is_file():
            continue
        text = path.read_text(encoding="utf-8")

        def fill(m):
            name = m.group(1)
            seen.add(name)
            if name not in REGIONS:
                problems.append(f"{rel}: region '{name}' is not one scripts/docs.py knows ({', '.join(REGIONS)})")
                return m.group(0)
            try:
                body = REGIONS[name](pub)
            except Missing as e:
                problems.append(f"{rel}: region '{name}': {e}")
                return m.group(0)
            return f"<!-- generated: {name} -->\n{body}<!-- end generated: {name} -->\n"

        new = MARK.sub(fill, text)
        for bad in re.findall(r"<!-- (?:end )?generated: ([a-z0-9-]+) -->", MARK.sub("", text)):
            problems.append(f"{rel}: marker for region '{bad}' has no matching start or end")
        out[rel] = (text, new)
    for name in sorted(set(REGIONS) - seen):
        problems.append(f"region '{name}' is in no document (its markers were removed?)")
    return out, problems


def diff_regions(old, new):
    a, b = dict(MARK.findall(old)), dict(MARK.findall(new))
    return [n for n in b if a.get(n) != b[n]]


def cmd_write(root):
    docs, problems = render(root)
    for rel, (old, new) in docs.items():
        if old != new:
            (root / rel).write_text(new, encoding="utf-8")
            print(f"docs: wrote {rel} ({', '.join(diff_regions(old, new))})")
    for dst, src in FIGURES.items():
        s = root / "results/published" / src
        if not s.is_file():
            problems.append(f"{dst}: its source results/published/{src} is missing")
        elif not (root / dst).is_file() or (root / dst).read_bytes() != s.read_bytes():
            shutil.copyfile(s, root / dst)
            print(f"docs: wrote {dst}")
    for p in problems:
        print(f"docs: {p}", file=sys.stderr)
    return 1 if problems else 0


def cmd_check(root):
    docs, problems = render(root)
    for rel, (old, new) in docs.items():
        for name in diff_regions(old, new):
            problems.append(f"{rel}: region '{name}' differs from what results/published gives "
                            "(edited by hand? run scripts/docs.py write)")
    for dst, src in FIGURES.items():
        s, d = root / "results/published" / src, root / dst
        if not s.is_file() or not d.is_file() or s.read_bytes() != d.read_bytes():
            problems.append(f"{dst}: not the bytes of results/published/{src} (run scripts/docs.py write)")
    for p in problems:
        print(f"docs: {p}")
    if not problems:
        print(f"docs: {len(REGIONS)} regions and {len(FIGURES)} figures match results/published")
    return 1 if problems else 0


def machine():
    from test_profile import cpu, family  # one reading of the CPU for every published file
    osname = "unknown OS"
    try:
        osname = re.search(r'PRETTY_NAME="([^"]+)"', Path("/etc/os-release").read_text()).group(1)
    except (OSError, AttributeError):
        pass
    # the build that measured: the binary's own revision (BUILD_DIR, default build/), else the tree's
    cli = Path(os.environ.get("BUILD_DIR", ROOT / "build")) / "src/cli/plga-bench"
    version = subprocess.run([str(cli), "--version"], capture_output=True, text=True).stdout if cli.exists() else ""
    m = re.search(r"\(git ([0-9a-z-]+),", version)
    commit = m.group(1) if m else subprocess.run(["git", "-C", str(ROOT), "describe", "--always", "--dirty"],
                                                 capture_output=True, text=True).stdout.strip()
    date = subprocess.run(["date", "-u", "+%Y-%m-%d"], capture_output=True, text=True).stdout.strip()
    return {"cpu": cpu(), "cores": os.cpu_count(), "family": family(), "os": osname, "arch": platform.machine(),
            "date": date, "commit": commit}


def cmd_publish(kind, src):
    pub = ROOT / "results/published"
    pub.mkdir(parents=True, exist_ok=True)
    src = Path(src)
    if kind in SWEEPS:
        dst = pub / kind
        need = ["summary.json", "summary.csv", "stats.csv", "report.md"]
        if kind in ("paper", "paper-oracle"):
            need += ["figures/success_generic.png"] + (["figures/panel_ripe.png"] if kind == "paper" else [])
        for rel in need:
            if not (src / rel).is_file():
                sys.exit(f"docs: publish {kind}: {src / rel} is missing (is the run finished?)")
        for rel in need:
            (dst / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(src / rel, dst / rel)
        (dst / "machine.json").write_text(json.dumps(machine(), indent=1) + "\n")
    elif kind in ("perf", "python-step", "training-peer", "lm-eval/paper", "lm-eval/heldout"):
        json.loads(Path(src).read_text())  # a JSON file, whole
        dst = pub / {"perf": "perf/plga-perf.json", "python-step": "perf/python-step.json",
                     "training-peer": "perf/bench-policy.json"}.get(kind, kind + ".json")
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src, dst)
        (dst.parent / "machine.json").write_text(json.dumps(machine(), indent=1) + "\n")
    elif kind == "tree-stats":  # measured now, on this tree
        out = subprocess.run([sys.executable, str(ROOT / "scripts/tree_stats.py"), "--json"], capture_output=True,
                             text=True, check=True).stdout
        stats = json.loads(out)
        stats["commit"] = machine()["commit"]
        (pub / "tree-stats.json").write_text(json.dumps(stats, indent=1) + "\n")
    elif kind in ("test-time", "report-png"):
        dst = pub / {"test-time": "test-time.json", "report-png": "paper/report.png"}[kind]
        if kind != "report-png":
            json.loads(Path(src).read_text())
        shutil.copyfile(src, dst)
    else:
        sys.exit(f"docs: publish: kind '{kind}' is not known; allowed: {', '.join(list(SWEEPS) + ['perf', 'python-step', 'training-peer', 'lm-eval/paper', 'lm-eval/heldout', 'test-time', 'tree-stats', 'report-png'])}")
    print(f"docs: published {kind} from {src}; now run scripts/docs.py write")
    return 0


def cmd_self_test():
    """check passes on the tree, then fails, naming the region, once one cell of a table is edited by hand."""
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for rel in DOCS:
            if (ROOT / rel).is_file():
                (tmp / rel).parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(ROOT / rel, tmp / rel)
        shutil.copytree(ROOT / "results/published", tmp / "results/published")
        shutil.copytree(ROOT / "docs/images", tmp / "docs/images", dirs_exist_ok=True)
        (tmp / "assets/paper").mkdir(parents=True)
        shutil.copyfile(ROOT / "assets/paper/results.json", tmp / "assets/paper/results.json")
        out = io.StringIO()
        if run_check_quietly(tmp, out) != 0:
            print("self-test: check fails on an unedited copy:\n" + out.getvalue())
            return 1
        readme = (tmp / "README.md").read_text()
        edited = re.sub(r"(<!-- generated: headline -->\n(?:.*\n){2}\| ripe \| \d\.\d\d \| )\d\.\d\d", r"\g<1>9.99", readme, 1)
        if edited == readme:
            print("self-test: found no headline row for ripe to edit")
            return 1
        (tmp / "README.md").write_text(edited)
        out = io.StringIO()
        if run_check_quietly(tmp, out) == 0 or "region 'headline' differs" not in out.getvalue():
            print("self-test: check did not catch a hand-edited headline cell:\n" + out.getvalue())
            return 1
    print("self-test: check passes on the tree and names the region edited by hand")
    return 0


def run_check_quietly(root, out):
    old = sys.stdout
    sys.stdout = out
    try:
        return cmd_check(root)
    finally:
        sys.stdout = old


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("write")
    c = sub.add_parser("check")
    c.add_argument("--root", default=str(ROOT))
    p = sub.add_parser("publish")
    p.add_argument("kind")
    p.add_argument("src")
    sub.add_parser("self-test")
    a = ap.parse_args()
    if a.cmd == "write":
        return cmd_write(ROOT)
    if a.cmd == "check":
        return cmd_check(Path(a.root))
    if a.cmd == "publish":
        return cmd_publish(a.kind, a.src)
    return cmd_self_test()


if __name__ == "__main__":
    sys.exit(main())
