#!/usr/bin/env python3
"""Measures the source tree (Python 3 standard library only).

  --check      list source files over 600 lines and C++ functions over 80 lines with no comment above them;
               exits 1 if there is any
  --json       per-module file and line counts, the largest files, and the commits touching each area
               (the input of the generated table in docs/contributing.md)
  --self-test  checks the function detector on small synthetic snippets
"""
import argparse
import bisect
import json
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CHECK_ROOTS = ("src", "envs", "tests", "bench")
JSON_ROOTS = CHECK_ROOTS + ("scripts", "examples")
EXTENSIONS = (".cpp", ".hpp", ".py", ".sh")
CPP_EXTENSIONS = (".cpp", ".hpp")
SKIPPED_DIRS = ("tests/fuzz/corpus",)
MAX_FILE_LINES = 600
MAX_FUNCTION_LINES = 80
LARGEST = 10
LARGEST_PER_MODULE = 3

IDENT = re.compile(r"[A-Za-z0-9_]")
NUMBER = re.compile(r"[A-Za-z0-9_.']")  # a number's characters: 1'000 has a digit separator, not a char
RAW_PREFIXES = ("R", "u8R", "uR", "UR", "LR")


# ---- the tree ------------------------------------------------------------------------------------------------

def skipped(rel):
    parts = rel.split("/")
    # data directories hold inputs, not code; __pycache__ is the interpreter's
    return "data" in parts[:-1] or "__pycache__" in parts or any(rel.startswith(d + "/") for d in SKIPPED_DIRS)


def source_files(root, tops):
    out = []
    for top in tops:
        base = root / top
        if not base.is_dir():
            continue
        for path in base.rglob("*"):
            rel = path.relative_to(root).as_posix()
            if path.is_file() and path.suffix in EXTENSIONS and not skipped(rel):
                out.append(rel)
    return sorted(out)


def read(root, rel):
    return (root / rel).read_text(encoding="utf-8", errors="replace")


def count_lines(text):
    return len(text.splitlines())


def module_of(rel):
    parts = rel.split("/")
    # src is a stack of modules; every other top-level directory is one
    return "/".join(parts[:2]) if parts[0] == "src" and len(parts) > 2 else parts[0]


# ---- the lexer: comments, strings and characters blanked out, lengths kept ------------------------------------

def token_before(text, i, chars=IDENT):
    j = i
    while j > 0 and chars.match(text[j - 1]):
        j -= 1
    return text[j:i]


def scan_quoted(text, i, quote):
    """the index just past the literal opening at i (or the end of its line if it is not closed there)"""
    j = i + 1
    while j < len(text):
        if text[j] == "\\":
            j += 2
        elif text[j] == quote:
            return j + 1
        elif text[j] == "\n":
            return j
        else:
            j += 1
    return len(text)


def scan_raw(text, i):
    open_paren = text.find("(", i)
    if open_paren < 0:
        return len(text)
    end = ")" + text[i + 1:open_paren] + '"'
    j = text.find(end, open_paren)
    return len(text) if j < 0 else j + len(end)


def preprocessor_end(text, i):
    j = i
    while True:
        j = text.find("\n", j)
        if j < 0:
            return len(text)
        if text[j - 1] != "\\":
            return j
        j += 1


class Masked:
    """the code with every comment, literal's content and preprocessor line replaced by spaces"""

    def __init__(self, text):
        self.text = text
        self.code = list(text)
        self.comment_lines = set()  # 1-based lines holding (part of) a comment
        self.strings = {}  # index of an opening quote -> the literal's text
        self.line_starts = [0] + [m.end() for m in re.finditer("\n", text)]
        self._lex()
        self.code = "".join(self.code)

    def line(self, i):
        return bisect.bisect_right(self.line_starts, i)

    def _blank(self, a, b):
        for k in range(a, b):
            if self.code[k] != "\n":
                self.code[k] = " "

    def _comment(self, a, b):
        self._blank(a, b)
        self.comment_lines.update(range(self.line(a), self.line(max(a, b - 1)) + 1))

    def _lex(self):
        text, i, at_line_start = self.text, 0, True
        while i < len(text):
            c = text[i]
            if c == "\n" or c.isspace():
                at_line_start = at_line_start or c == "\n"
                i += 1
                continue
            if at_line_start and c == "#":
                j = preprocessor_end(text, i)
                self._blank(i, j)
            elif text.startswith("//", i):
                j = text.find("\n", i)
                j = len(text) if j < 0 else j
                self._comment(i, j)
            elif text.startswith("/*", i):
                j = text.find("*/", i + 2)
                j = len(text) if j < 0 else j + 2
                self._comment(i, j)
            elif c == '"':
                raw = token_before(text, i) in RAW_PREFIXES
                j = scan_raw(text, i) if raw else scan_quoted(text, i, '"')
                self.strings[i] = text[i + 1:j - 1]
                self._blank(i + 1, j - 1)
            elif c == "'" and not token_before(text, i, NUMBER)[:1].isdigit():
                j = scan_quoted(text, i, "'")
                self._blank(i + 1, j - 1)
            else:
                j = i + 1
            at_line_start = False
            i = j


# ---- the function detector ------------------------------------------------------------------------------------

OPERATOR = re.compile(r"\boperator\s*(\(\s*\)|\[\s*\]|[-+*/%^&|~!=<>,]+|new\b|delete\b|\w+)")
NAMESPACE = re.compile(r"^(inline\s+)?namespace\b[\w:\s]*$|^extern\s*\"\s*\"\s*$")
ACCESS = re.compile(r"^(public|private|protected)\s*:(?!:)\s*")
CLASS = re.compile(r"^(typedef\s+)?(class|struct|union|enum)\b")
CTOR_INIT = re.compile(r"\)\s*(noexcept\s*)?:(?!:)")


def strip_prefixes(header):
    """the header without access labels, template parameter lists and attributes in front"""
    h = header.strip()
    while True:
        before = h
        h = ACCESS.sub("", h)
        if h.startswith("template"):
            h = h[len("template"):].lstrip()
            h = h[balanced_end(h, "<", ">"):].lstrip() if h.startswith("<") else h
        if h.startswith("[["):
            end = h.find("]]")
            h = h[end + 2:].lstrip() if end >= 0 else h
        if h == before:
            return h


def balanced_end(s, open_char, close_char):
    depth = 0
    for k, c in enumerate(s):
        depth += (c == open_char) - (c == close_char)
        if depth == 0:
            return k + 1
    return len(s)


def top_level(s):
    """s with everything inside parentheses and brackets blanked"""
    out, depth = [], 0
    for c in s:
        if c in "([":
            depth += 1
        out.append(c if depth == 0 else " ")
        if c in ")]":
            depth = max(0, depth - 1)
    return "".join(out)


def function_name(header):
    h = strip_prefixes(header)
    op = re.search(r"((?:[\w~]+::)*)operator\s*(\(\s*\)|\[\s*\]|[-+*/%^&|~!=<>,]+|\w+)", h)
    if op:
        return op.group(1) + "operator" + re.sub(r"\s+", "", op.group(2))
    paren = h.find("(")
    m = re.search(r"((?:[\w~]+\s*(?:<[^()]*?>)?\s*::\s*)*~?\w+)\s*(<[^()]*>)?\s*$", h[:paren] if paren >= 0 else h)
    return re.sub(r"\s+", "", m.group(1)) if m else "?"


def classify(header, before_brace):
    """the kind of block a '{' at namespace or class scope opens, from the text since the last ; { or }"""
    h = strip_prefixes(header)
    if NAMESPACE.match(h):
        return "namespace"
    if CLASS.match(h):
        return "class"
    if CTOR_INIT.search(h) and (IDENT.match(before_brace) or before_brace == ">"):
        return "init"  # a member's brace initialiser in a constructor's initialiser list
    plain = top_level(OPERATOR.sub("operator_", h))
    if ")" in h and "=" not in plain:
        return "function"
    return "other"


def find_functions(text):
    """(name, first line, last line, commented) of each function body at namespace or class scope"""
    m = Masked(text)
    code, found = m.code, []
    stack = []  # (kind, index of its '{', where its header began)
    header_start, parens = 0, 0
    for i, c in enumerate(code):
        if c in "([":
            parens += 1
        elif c in ")]":
            parens = max(0, parens - 1)
        elif c == ";":
            header_start, parens = i + 1, 0
        elif c == "{":
            outer = all(kind in ("namespace", "class") for kind, _, _ in stack)
            kind = "other"
            if outer and parens == 0:
                before = code[header_start:i].rstrip()
                kind = classify(code[header_start:i], before[-1:])
            stack.append((kind, i, header_start))
            if kind != "init":
                header_start, parens = i + 1, 0
        elif c == "}" and stack:
            kind, open_at, start = stack.pop()
            if kind == "function":
                found.append(describe(m, start, open_at, i))
            if kind != "init":
                header_start, parens = i + 1, 0
    return found


def comment_line(m, k):
    """is line k (1-based) a comment and nothing else?"""
    if k < 1 or k not in m.comment_lines:
        return False
    a, b = m.line_starts[k - 1], m.line_starts[k] if k < len(m.line_starts) else len(m.text)
    return not m.code[a:b].strip()


def describe(m, header_start, open_at, close):
    header = m.code[header_start:open_at]
    first = header_start + len(header) - len(header.lstrip())
    line, last = m.line(first), m.line(close)
    name = function_name(header)
    if name.isupper():  # a macro such as TEST_CASE: its first string names it
        quoted = [m.strings[k] for k in sorted(m.strings) if first <= k < open_at]
        name += '("%s")' % quoted[0] if quoted else ""
    return name, line, last, comment_line(m, line - 1) or comment_line(m, line - 2)


def long_functions(text):
    out = []
    for name, first, last, commented in find_functions(text):
        length = last - first + 1
        if length > MAX_FUNCTION_LINES and not commented:
            out.append((first, name, length))
    return out


# ---- the modes ------------------------------------------------------------------------------------------------

def check(root):
    problems = []
    for rel in source_files(root, CHECK_ROOTS):
        text = read(root, rel)
        n = count_lines(text)
        if n > MAX_FILE_LINES:
            problems.append(f"{rel}: file is {n} lines (over {MAX_FILE_LINES})")
        if rel.endswith(CPP_EXTENSIONS):
            for line, name, length in long_functions(text):
                problems.append(f"{rel}:{line}: function {name} is {length} lines (over {MAX_FUNCTION_LINES}) "
                                "with no comment saying why")
    for p in problems:
        print(p)
    return 1 if problems else 0


def commit_counts(root):
    out = subprocess.run(["git", "-C", str(root), "-c", "core.quotePath=false", "log", "--format=%x00", "--name-only"],
                         check=True, capture_output=True, text=True).stdout
    commits = [set(filter(None, block.splitlines())) for block in out.split("\0")[1:]]
    areas, modules = {}, {}
    for files in commits:
        for area in {f.split("/")[0] for f in files}:
            areas[area] = areas.get(area, 0) + 1
        for module in {module_of(f) for f in files if f.startswith("src/") and f.count("/") >= 2}:
            modules[module] = modules.get(module, 0) + 1
    readme = areas.get("README.md", 0)
    return {"total": len(commits), "by_area": dict(sorted(areas.items())),
            "by_src_module": dict(sorted(modules.items())), "touching_readme": readme,
            "readme_share": round(readme / len(commits), 4) if commits else 0.0}


def stats(root):
    sizes = {rel: count_lines(read(root, rel)) for rel in source_files(root, JSON_ROOTS)}
    by_size = sorted(sizes.items(), key=lambda kv: (-kv[1], kv[0]))
    modules = {}
    for rel, n in by_size:
        entry = modules.setdefault(module_of(rel), {"files": 0, "lines": 0, "largest": []})
        entry["files"] += 1
        entry["lines"] += n
        if len(entry["largest"]) < LARGEST_PER_MODULE:
            entry["largest"].append({"path": rel, "lines": n})
    return {
        "limits": {"file_lines": MAX_FILE_LINES, "function_lines": MAX_FUNCTION_LINES},
        "roots": list(JSON_ROOTS),
        "extensions": list(EXTENSIONS),
        "modules": dict(sorted(modules.items())),
        "totals": {"files": len(sizes), "lines": sum(sizes.values())},
        "largest_files": [{"path": rel, "lines": n} for rel, n in by_size[:LARGEST]],
        "commits": commit_counts(root),
    }


# ---- the self-test --------------------------------------------------------------------------------------------

def body(n, filler="  x += 1;"):
    """the lines of a function body (the braces included) that is n lines long with its one-line signature"""
    return "\n".join([filler] * (n - 2)) + "\n}\n"


def self_test_cases():
    long_body = body(90)
    braces = '  s += "{"; c = \'}\'; // {\n  /* } { */ t = R"x(})" {)x";\n  n = 1\'000;\n' + body(87)
    return [
        ("a long function with no comment", "int f(int x) {\n" + long_body, [(1, "f", 90)]),
        ("a long function with a comment above", "// one piece: why\nint f(int x) {\n" + long_body, []),
        ("a comment two lines above", "// why\n[[nodiscard]]\nint f() {\n" + long_body, []),
        ("a comment three lines above", "// why\n\n\nint f() {\n" + long_body, [(4, "f", 90)]),
        ("a trailing comment is not a comment line", "int a; // note\nint f() {\n" + long_body, [(2, "f", 90)]),
        ("a short function", "int f() {\n" + body(80), []),
        ("a lambda at namespace scope", "const auto f = [](int x) {\n" + long_body.replace("}\n", "};\n"), []),
        ("a long struct", "struct S {\n" + body(90, "  int x;").replace("}\n", "};\n"), []),
        ("a member function inside a struct",
         "struct S {\n  int y;\n  void g() const {\n" + body(90) + "};\n", [(3, "g", 90)]),
        ("braces in strings, chars and comments", "void f() {\n" + braces, [(1, "f", 90)]),
        ("nested namespaces", "namespace a {\nnamespace {\n\nvoid f() {\n" + long_body + "}\n}\n",
         [(4, "f", 90)]),
        ("a qualified name and a template", "template <typename T = int>\nT S<T>::get() const {\n" + body(89),
         [(1, "S<T>::get", 90)]),
        ("a constructor's brace initialisers", "S::S() : a_{1}, b_(2) {\n" + long_body, [(1, "S::S", 90)]),
        ("an operator", "bool operator==(const S& a, const S& b) {\n" + long_body, [(1, "operator==", 90)]),
        ("a test case", '#include <x>\n#define B(x) { x }\nTEST_CASE("it works") {\n' + long_body,
         [(3, 'TEST_CASE("it works")', 90)]),
        ("a lambda inside a short function", "int f() {\n  auto g = [](int x) {\n" + "    x += 1;\n" * 88
         + "  };\n  return 0;\n}\n", [(1, "f", 93)]),
        ("a struct in a namespace with a long member", "namespace a {\nstruct S : B {\n  S() : x_{0} {\n"
         + body(90) + "  int x_;\n};\n}\n", [(3, "S", 90)]),
        ("an initialiser table is no function", "const std::vector<S> t = {\n" + body(90, "  {f(1), 2},"), []),
        ("two functions", "void f() {\n" + long_body + "\n// why\nvoid g() {\n" + long_body + "int h() {\n"
         + long_body, [(1, "f", 90), (183, "h", 90)]),
    ]


def self_test():
    failures = 0
    for title, snippet, expected in self_test_cases():
        got = [(line, name, n) for line, name, n in long_functions(snippet)]
        if got != expected:
            failures += 1
            print(f"FAIL {title}: expected {expected}, got {got}")
    for title, text, expected in [("file lines", "a\nb\nc\n", 3), ("no final newline", "a\nb", 2)]:
        if count_lines(text) != expected:
            failures += 1
            print(f"FAIL {title}: expected {expected}, got {count_lines(text)}")
    print(f"{len(self_test_cases()) + 2 - failures} passed, {failures} failed")
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", action="store_true")
    mode.add_argument("--json", action="store_true")
    mode.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.check:
        return check(ROOT)
    if args.json:
        print(json.dumps(stats(ROOT), indent=2))
        return 0
    return self_test()


if __name__ == "__main__":
    sys.exit(main())
