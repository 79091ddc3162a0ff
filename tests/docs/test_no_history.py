#!/usr/bin/env python3
"""The tree describes the tool as it is; its history lives in git log and CHANGELOG.md.

  test_no_history.py SOURCE_DIR [--self-test]

Fails, naming file and line, on a session's number, an internal issue number (the word or a '#' before
it, in brackets) or a commit of
this repository named by its hash, in any text file git tracks or would track. The build a result came
from (git describe output) may be named in result files (results/published/, results/reference/) and in
the regions scripts/docs.py generates from them.
"""
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ALLOWED = ("results/published/", "results/reference/")
WORDS = [
    (re.compile(r"\bsessions? [0-9]", re.I), "names a work session"),
    (re.compile(r"\bissues? #?[0-9]+\b", re.I), "names an internal issue number"),
    (re.compile(r"\(#[0-9]+\)"), "names an internal issue number"),
]
HEX = re.compile(r"\b[0-9a-f]{7,40}\b")


def git(root, *args, stdin=None):
    return subprocess.run(["git", "-C", str(root), *args], input=stdin, capture_output=True, text=True)


def files(root):
    out = git(root, "ls-files", "-z", "--cached", "--others", "--exclude-standard").stdout
    for rel in sorted(set(out.split("\0")) - {""}):
        path = Path(root) / rel
        if rel.startswith(ALLOWED) or not path.is_file():
            continue
        data = path.read_bytes()
        if b"\0" in data[:8192]:
            continue  # binary
        yield rel, data.decode("utf-8", "replace")


def commits(root, tokens):
    """The tokens that name a commit of this repository."""
    tokens = sorted(tokens)
    if not tokens:
        return set()
    out = git(root, "cat-file", "--batch-check=%(objecttype)", stdin="".join(t + "\n" for t in tokens)).stdout
    answers = out.splitlines()
    return {t for t, a in zip(tokens, answers) if a == "commit"}


def scan(root):
    problems, hexes = [], {}
    for rel, text in files(root):
        generated = False
        for n, line in enumerate(text.splitlines(), 1):
            if line.startswith("<!-- generated: "):
                generated = True
            elif line.startswith("<!-- end generated: "):
                generated = False
            for pattern, why in WORDS:
                m = pattern.search(line)
                if m:
                    problems.append(f"{rel}:{n}: '{m.group(0)}' {why}; history goes in git log and CHANGELOG.md")
            for m in ([] if generated else HEX.finditer(line)):
                tok = m.group(0)
                if re.search(r"[0-9]", tok) and re.search(r"[a-f]", tok):
                    hexes.setdefault(tok, []).append(f"{rel}:{n}")
    for tok in sorted(commits(root, hexes)):
        for where in hexes[tok]:
            problems.append(f"{where}: '{tok}' is a commit of this repository used as a log; "
                            "history goes in git log and CHANGELOG.md")
    return problems


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        git(tmp, "init", "-q")
        git(tmp, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "--allow-empty", "-m", "x")
        head = git(tmp, "rev-parse", "--short=7", "HEAD").stdout.strip()
        session, issue = "Sess" + "ion 19", "iss" + "ue 12 (" + "#7)"  # not written whole: this file is scanned
        (Path(tmp) / "README.md").write_text(
            "Fine: a session's processes end; sha256 00ff00ff00ff00ff.\n"
            f"Measured in {session}.\nClosed by {issue}.\nTook 3086 s at {head}.\n"
            f"<!-- generated: x -->\nbuild {head}\n<!-- end generated: x -->\n")
        (Path(tmp) / "results/published").mkdir(parents=True)
        (Path(tmp) / "results/published/x.json").write_text(f'{{"commit": "{head}"}}\n')
        got = scan(tmp)
        want = ["README.md:2: '" + session[:9], "README.md:3: '" + issue[:8] + "'", "README.md:3: '(" + "#7)'",
                f"README.md:4: '{head}'"]
        missing = [w for w in want if not any(p.startswith(w) for p in got)]
        if missing or len(got) != len(want):
            print("self-test: expected", want, "got", got)
            return 1
    print("self-test: session numbers, issue numbers and a commit hash are found; allowed files are not")
    return 0


def main(argv):
    if "--self-test" in argv:
        return self_test()
    if len(argv) < 2:
        sys.exit(__doc__)
    problems = scan(Path(argv[1]))
    for p in problems:
        print(p)
    if not problems:
        print("no history in the tree")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
