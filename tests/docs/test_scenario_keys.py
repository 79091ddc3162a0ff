#!/usr/bin/env python3
"""Every key a scenario file may hold is documented in docs/scenario-format.md.

    python3 tests/docs/test_scenario_keys.py SOURCE_DIR
    python3 tests/docs/test_scenario_keys.py --self-test SOURCE_DIR

The keys are read from the scenario loader's sources (LOADER_FILES): every string literal of every
`expect_keys({...})` call, and every key of a field list (`void visit(Section&, V&& v) { v("key", ...); }`),
which `load_fields` turns into the `expect_keys` list of the counts, jitter, success and settings blocks.
A key is documented when a table row of the doc, outside code blocks, has the key in backticks as its first
cell: | `key` | ... |  (the convention stated at the top of the doc).

Exit 0 when every key is documented; exit 1 printing one line per missing key, or a message when the
sources cannot be read as expected (no expect_keys call at all, a call whose keys are not literals), so
that the check cannot pass vacuously when the loader changes shape. Python 3 standard library only.
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile

DOC = "docs/scenario-format.md"
# The files Scenario::load runs: scenario.cpp (the file, its contexts, objects, relevant blocks, counts,
# jitter and success), settings.cpp (apply_settings: the settings block) and range.cpp (the bounds of the
# fields; it reads no keys itself, and is scanned so that a key added there is caught too). catalog.cpp and
# participants.cpp read other files (assets/catalog.yaml, assets/participants/); fields.hpp passes the
# visitor's keys on (expect_keys(field_keys(section))), which the visitor scan covers.
LOADER_FILES = ["src/config/scenario.cpp", "src/config/settings.cpp", "src/config/range.cpp"]


class SourceError(Exception):
    """The sources are not shaped as this checker expects."""


# --- a small C++ lexer: comments blanked, string literals kept and listed ---------------------------------

_RAW_START = re.compile(r'(?:u8|u|U|L)?R"([^()\\\s]{0,16})\(')


def lex(code):
    """Return (masked, literals): `masked` is `code` with comments replaced by spaces (newlines kept) and the
    contents of string and character literals replaced by 'x'; `literals` maps the offset of each string
    literal's opening quote to its value."""
    out = []
    literals = {}
    i, n = 0, len(code)
    while i < n:
        c = code[i]
        if code.startswith("//", i):
            j = code.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif code.startswith("/*", i):
            j = code.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in code[i:j]))
            i = j
        elif c in "RuUL" and _RAW_START.match(code, i) and not (i and (code[i - 1].isalnum() or code[i - 1] == "_")):
            m = _RAW_START.match(code, i)
            end = code.find(")" + m.group(1) + '"', m.end())
            if end < 0:
                raise SourceError("unterminated raw string literal")
            quote = code.index('"', i)
            literals[quote] = code[m.end():end]
            stop = end + len(m.group(1)) + 2
            out.append(code[i:quote + 1] + "".join(ch if ch == "\n" else "x" for ch in code[quote + 1:stop - 1]) + '"')
            i = stop
        elif c == '"' or c == "'":
            j = i + 1
            value = []
            while j < n and code[j] != c:
                if code[j] == "\\" and j + 1 < n:
                    value.append(code[j:j + 2])
                    j += 2
                    continue
                if code[j] == "\n":
                    raise SourceError("a literal runs past the end of its line")
                value.append(code[j])
                j += 1
            if c == '"':
                literals[i] = "".join(value)
            out.append(c + "x" * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out), literals


def _closing(masked, start, open_ch, close_ch):
    """Offset of the bracket closing the one at `start`."""
    depth = 0
    for k in range(start, len(masked)):
        if masked[k] == open_ch:
            depth += 1
        elif masked[k] == close_ch:
            depth -= 1
            if depth == 0:
                return k
    raise SourceError("unbalanced '%s'" % open_ch)


def _line(code, offset):
    return code.count("\n", 0, offset) + 1


def loader_keys(source_dir, files=LOADER_FILES):
    """[(key, "file:line")] in source order, and the numbers of expect_keys lists and visitor fields."""
    keys, n_lists, n_fields, loads_fields = [], 0, 0, False
    for rel in files:
        path = os.path.join(source_dir, rel)
        if not os.path.isfile(path):
            raise SourceError("%s: missing; it is one of the scenario loader's files (LOADER_FILES)" % rel)
        with open(path, encoding="utf-8") as f:
            code = f.read()
        try:
            masked, literals = lex(code)
        except SourceError as e:
            raise SourceError("%s: %s" % (rel, e))
        loads_fields = loads_fields or re.search(r"\bload_fields\s*\(", masked) is not None

        for m in re.finditer(r"\bexpect_keys\s*\(", masked):
            where = "%s:%d" % (rel, _line(code, m.start()))
            open_paren = m.end() - 1
            close_paren = _closing(masked, open_paren, "(", ")")
            inside = masked[open_paren + 1:close_paren]
            body = inside.strip()
            if not (body.startswith("{") and body.endswith("}")):
                raise SourceError("%s: expect_keys(%s) takes no braced list of string literals; this checker "
                                  "cannot read its keys (tests/docs/test_scenario_keys.py)" % (where, body))
            found = []
            for k in range(open_paren + 1, close_paren):
                if k in literals:
                    found.append((literals[k], "%s:%d" % (rel, _line(code, k))))
            rest = re.sub(r'"x*"', "", inside).replace("{", "").replace("}", "").replace(",", "")
            if rest.strip() or not found:
                raise SourceError("%s: expect_keys({...}) holds something other than string literals; this "
                                  "checker cannot read its keys (tests/docs/test_scenario_keys.py)" % where)
            keys.extend(found)
            n_lists += 1

        for m in re.finditer(r"\bvoid\s+visit\s*\(", masked):
            open_paren = m.end() - 1
            close_paren = _closing(masked, open_paren, "(", ")")
            params = masked[open_paren + 1:close_paren]
            name = re.search(r"(\w+)\s*$", params)
            brace = masked.find("{", close_paren)
            if not name or brace < 0 or masked[close_paren + 1:brace].strip() not in ("", "const"):
                continue  # a declaration, not a field list
            body_end = _closing(masked, brace, "{", "}")
            for f in re.finditer(r"\b%s\s*\(\s*\"" % re.escape(name.group(1)), masked[brace:body_end]):
                quote = brace + f.end() - 1
                keys.append((literals[quote], "%s:%d" % (rel, _line(code, quote))))
                n_fields += 1

    if n_lists == 0:
        raise SourceError("no expect_keys({...}) call found in %s: the scenario loader has changed shape; "
                          "update LOADER_FILES or the parser of tests/docs/test_scenario_keys.py"
                          % ", ".join(files))
    if loads_fields and n_fields == 0:
        raise SourceError("load_fields is called but no field list (void visit(Section&, V&& v) { v(\"key\", ...); }) "
                          "was found in %s: update tests/docs/test_scenario_keys.py" % ", ".join(files))
    return keys, n_lists, n_fields


# --- the doc ------------------------------------------------------------------------------------------------

_ROW = re.compile(r"^\s*\|\s*`([^`|]+)`\s*\|")
_FENCE = re.compile(r"^\s*(```|~~~)")


def documented_keys(doc_text):
    """Keys that are the first cell, in backticks, of a table row outside fenced code blocks."""
    out, fenced = set(), False
    for line in doc_text.splitlines():
        if _FENCE.match(line):
            fenced = not fenced
            continue
        if not fenced:
            m = _ROW.match(line)
            if m:
                out.add(m.group(1).strip())
    return out


def missing_lines(keys, doc_text):
    have = documented_keys(doc_text)
    lines, reported = [], set()
    for key, where in keys:
        if key not in have and key not in reported:
            reported.add(key)
            lines.append("%s: key '%s' (accepted at %s) is not documented" % (DOC, key, where))
    return lines


def check(source_dir):
    try:
        keys, n_lists, n_fields = loader_keys(source_dir)
    except SourceError as e:
        print("%s: %s" % (os.path.basename(__file__), e))
        return 1
    doc = os.path.join(source_dir, DOC)
    if not os.path.isfile(doc):
        print("%s: missing; it must document the %d keys the scenario loader accepts"
              % (DOC, len(set(k for k, _ in keys))))
        return 1
    with open(doc, encoding="utf-8") as f:
        lines = missing_lines(keys, f.read())
    for line in lines:
        print(line)
    if lines:
        return 1
    print("%s documents every key the scenario loader accepts: %d keys from %d expect_keys lists and %d fields"
          % (DOC, len(set(k for k, _ in keys)), n_lists, n_fields))
    return 0


# --- the self-test ------------------------------------------------------------------------------------------


def without_key(doc_text, key):
    """The doc with every table row that documents `key` removed."""
    out, fenced = [], False
    for line in doc_text.splitlines(keepends=True):
        if _FENCE.match(line):
            fenced = not fenced
        elif not fenced:
            m = _ROW.match(line)
            if m and m.group(1).strip() == key:
                continue
        out.append(line)
    return "".join(out)


def _copy_tree(source_dir, tmp, doc_text):
    for rel in LOADER_FILES:
        os.makedirs(os.path.dirname(os.path.join(tmp, rel)), exist_ok=True)
        shutil.copyfile(os.path.join(source_dir, rel), os.path.join(tmp, rel))
    os.makedirs(os.path.join(tmp, "docs"), exist_ok=True)
    with open(os.path.join(tmp, DOC), "w", encoding="utf-8") as f:
        f.write(doc_text)


def _run(tmp):
    p = subprocess.run([sys.executable, os.path.abspath(__file__), tmp], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def self_test(source_dir):
    failures = []

    def expect(ok, what):
        if not ok:
            failures.append(what)

    keys, _, _ = loader_keys(source_dir)
    with open(os.path.join(source_dir, DOC), encoding="utf-8") as f:
        doc_text = f.read()
    unique = []
    for key, where in keys:
        if key not in [k for k, _ in unique]:
            unique.append((key, where))
    documented = documented_keys(doc_text)
    expect(documented, "the doc has no key rows at all")

    # in process: removing any documented key's rows makes exactly that key reported
    before = missing_lines(keys, doc_text)
    tried = 0
    for key, where in unique:
        if key not in documented:
            continue
        tried += 1
        after = missing_lines(keys, without_key(doc_text, key))
        line = "%s: key '%s' (accepted at %s) is not documented" % (DOC, key, where)
        expect(line in after and line not in before, "removing the rows of '%s' is not reported as %r" % (key, line))
        expect(len(after) == len(before) + 1, "removing the rows of '%s' reports other keys too" % key)
    expect(tried > 0, "no documented key to remove")

    # end to end, as ctest runs it: a copy of the doc without one key's rows fails, naming that key
    chosen = next(((k, w) for k, w in unique if k == "between"), None)
    chosen = chosen or next((k, w) for k, w in unique if k in documented)
    with tempfile.TemporaryDirectory() as tmp:
        _copy_tree(source_dir, tmp, without_key(doc_text, chosen[0]))
        rc, out = _run(tmp)
        line = "%s: key '%s' (accepted at %s) is not documented" % (DOC, chosen[0], chosen[1])
        expect(rc == 1 and line in out.splitlines(), "without '%s' the check gave %d:\n%s" % (chosen[0], rc, out))

    # the check cannot pass vacuously: sources without any expect_keys call fail
    with tempfile.TemporaryDirectory() as tmp:
        _copy_tree(source_dir, tmp, doc_text)
        for rel in LOADER_FILES:
            path = os.path.join(tmp, rel)
            with open(path, encoding="utf-8") as f:
                code = f.read()
            with open(path, "w", encoding="utf-8") as f:
                f.write(code.replace("expect_keys", "accept_keys"))
        rc, out = _run(tmp)
        expect(rc == 1 and "no expect_keys({...}) call found" in out,
               "sources without expect_keys gave %d:\n%s" % (rc, out))

    # keys it cannot read are an error, not a skip; keys in comments and other strings are not keys
    with tempfile.TemporaryDirectory() as tmp:
        _copy_tree(source_dir, tmp, doc_text)
        path = os.path.join(tmp, LOADER_FILES[0])
        with open(path, "a", encoding="utf-8") as f:
            f.write('\nvoid f(const YamlView& v) { v.expect_keys(kSomeKeys); }\n')
        rc, out = _run(tmp)
        expect(rc == 1 and "cannot read its keys" in out, "expect_keys(kSomeKeys) gave %d:\n%s" % (rc, out))
    sample = ('// v.expect_keys({"ghost"});\n/* expect_keys({"ghost2"}) */\n'
              'const char* s = "expect_keys({\\"ghost3\\"})";\n'
              'const char* r = R"x(expect_keys({"ghost4"}) ")x";\n'
              'void g(const YamlView& v) {\n  v.expect_keys({"alpha",\n                 "beta"});\n}\n'
              'template <class V>\nvoid visit(S& s, V&& f) {\n  f("gamma", s.g, {0, 1});\n}\n'
              'void h(S& s) { load_fields(s, b); }\n')
    with tempfile.TemporaryDirectory() as tmp:
        os.makedirs(os.path.join(tmp, "src"))
        with open(os.path.join(tmp, "src", "a.cpp"), "w", encoding="utf-8") as f:
            f.write(sample)
        got = loader_keys(tmp, ["src/a.cpp"])
        expect(got == ([("alpha", "src/a.cpp:6"), ("beta", "src/a.cpp:7"), ("gamma", "src/a.cpp:11")], 1, 1),
               "the synthetic source read as %r" % (got,))

    if failures:
        for f in failures:
            print("self-test failed: " + f)
        return 1
    print("self-test passed: %d documented keys each reported when removed; '%s' end to end; no expect_keys call, "
          "an unreadable call and a synthetic source behave" % (tried, chosen[0]))
    return 0


def main(argv):
    args = argv[1:]
    selftest = "--self-test" in args
    args = [a for a in args if a != "--self-test"]
    if len(args) > 1 or any(a.startswith("-") for a in args):
        print("usage: test_scenario_keys.py [--self-test] [SOURCE_DIR]")
        return 1
    source_dir = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    if selftest:
        try:
            return self_test(source_dir)
        except (SourceError, OSError, StopIteration) as e:
            print("self-test failed: %s" % (e or type(e).__name__))
            return 1
    return check(source_dir)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
