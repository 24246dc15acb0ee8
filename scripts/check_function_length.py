#!/usr/bin/python3
"""Lists production functions longer than a limit (60 lines) in C++ sources.

A careful brace matcher, not a compiler: comments, string and character literals (raw strings
included) and preprocessor lines are blanked first, then every `{` at namespace or class scope is
classified from the text before it (its "head"): a namespace, a class / struct / union / enum, a
function body (a parenthesised parameter list and no `=` at top level), a constructor's member
brace-initializer (skipped, the head goes on), or any other block (an initializer). A function's
length runs from the first line of its head to its closing brace, lambdas and local classes
included.

  check_function_length.py [--max N] [--allow FILE] PATH...    exit 1 when any is over
  check_function_length.py --self-test

The allow-list names functions still waiting for their owners' split, one `path name` a line
(`#` comments); an entry that no longer matches a long function is reported, so the list only
shrinks.
"""
import argparse
import os
import re
import sys

SOURCE_EXTENSIONS = (".cpp", ".hpp", ".h", ".cc")
TRAILERS = {"const", "override", "final", "noexcept", "mutable", "volatile", "try", "&", "&&"}


def blank(text):
    """The text with comments, literals and preprocessor lines replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            j = i
            while j < n and (text[j] != "\n" or text[j - 1] == "\\"):
                j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        if c == "\n":
            line_start = True
            out.append(c)
            i += 1
            continue
        if not c.isspace():
            line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "R" and i + 1 < n and text[i + 1] == '"' and not (i and (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2:j]))
            i = j
        elif c in "\"'":
            if c == "'" and i and text[i - 1].isalnum():  # a digit separator: 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (min(j, n) - i - 1) + (c if j < n else ""))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def matching_brace(text, i):
    """Index of the `}` matching the `{` at i."""
    depth = 0
    for j in range(i, len(text)):
        if text[j] == "{":
            depth += 1
        elif text[j] == "}":
            depth -= 1
            if depth == 0:
                return j
    return len(text) - 1


def top_level(head):
    """The head with everything inside (), <> of templates and [] removed."""
    out, depth = [], 0
    for c in head:
        if c in "([":
            depth += 1
            out.append(c if depth == 1 else "")
        elif c in ")]":
            depth -= 1
            out.append(c if depth == 0 else "")
        elif depth == 0:
            out.append(c)
    return "".join(out)


def classify(head):
    h = head.strip()
    flat = top_level(h)
    if re.match(r"^(inline\s+)?namespace\b", h) or re.match(r'^extern\s+"', h):
        return "namespace"
    if re.match(r"^(template\s*<.*>\s*)?(class|struct|union|enum)\b", h, re.S) and "(" not in flat.split(":")[0]:
        return "class"
    if "(" not in flat:
        return "block"
    before_params = flat[: flat.index("(")]
    if re.search(r"(?<![=!<>])=(?!=)", before_params) and "operator" not in before_params:
        return "block"  # a variable's initializer: x = f(…) {…} is not a definition
    close = flat.rfind(")")
    tail = flat[close + 1:].strip()
    if tail.startswith(":"):  # constructor: ") : a_(x), b_{" — is the brace the body or a member's?
        words = re.findall(r"[A-Za-z_]\w*|&&|&|\S", tail)
        if words and re.match(r"[A-Za-z_]\w*$", words[-1]) and words[-1] not in TRAILERS:
            return "member-init"
        return "function"
    tail = re.sub(r"->.*$", "", tail, flags=re.S)  # a trailing return type
    if all(w in TRAILERS for w in re.findall(r"[A-Za-z_]\w*|&&|&", tail)) and not re.search(r"[^\w\s&]", tail):
        return "function"
    return "block"


def function_name(head):
    flat = top_level(head)
    before = flat[: flat.index("(")]
    m = re.search(r"((?:[A-Za-z_~]\w*\s*::\s*)*(?:operator\s*\S+|~?[A-Za-z_]\w*))\s*$", before)
    return re.sub(r"\s+", "", m.group(1)) if m else before.strip()


def long_functions(text, limit):
    """(line, name, lines) of every function definition longer than `limit` lines."""
    code = blank(text)
    found = []

    def scan(start, end, head_start):
        i = start
        head_from = head_start
        while i < end:
            c = code[i]
            if c in ";}":
                head_from = i + 1
            elif c == "{":
                head = code[head_from:i]
                kind = classify(head)
                close = matching_brace(code, i)
                if kind == "member-init":
                    i = close + 1
                    continue
                if kind in ("namespace", "class"):
                    scan(i + 1, close, i + 1)
                elif kind == "function":
                    first = head_from + len(head) - len(head.lstrip())
                    line = code.count("\n", 0, first) + 1
                    lines = code.count("\n", first, close) + 1
                    if lines > limit:
                        found.append((line, function_name(head), lines))
                i = close + 1
                head_from = i
                continue
            i += 1

    scan(0, len(code), 0)
    return found


def sources(paths):
    for p in paths:
        if os.path.isfile(p):
            yield p
        for root, dirs, files in os.walk(p):
            dirs[:] = sorted(d for d in dirs if d not in ("build", ".git"))
            for f in sorted(files):
                if f.endswith(SOURCE_EXTENSIONS):
                    yield os.path.join(root, f)


def read_allow_list(path):
    allowed = set()
    if not path:
        return allowed
    with open(path, encoding="utf-8") as f:
        for raw in f:
            line = raw.split("#", 1)[0].strip()
            if line:
                file, name = line.split(None, 1)
                allowed.add((os.path.normpath(file), name.strip()))
    return allowed


def self_test():
    body = "\n".join("  x += %d;" % k for k in range(5))
    sample = """// a comment with a { brace
#define M(x) { x }
namespace a::b {
struct S {
  int f() const { return 1; }
  S() : v_{1}, w_(2) {
%s
  }
  int v_, w_;
};
const std::vector<int> table = {1, 2, 3};
auto lambda = [](int x) {
%s
};
int S::g(int y) {
  const char* s = "}{";
  char c = '{';
  auto r = R"x(})x";
%s
  return [&] { return y; }();
}
std::optional<int> h(std::function<void(int)> k) noexcept {
%s
}
auto t() -> std::vector<int> {
%s
}
}  // namespace a::b
""" % (body, body, body, body, body)
    got = {name: lines for _, name, lines in long_functions(sample, 3)}
    want = {"S": 7, "S::g": 11, "h": 7, "t": 7}
    if got != want:
        print("self-test failed: got %r, want %r" % (got, want))
        return 1
    print("self-test passed")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("paths", nargs="*")
    ap.add_argument("--max", type=int, default=60)
    ap.add_argument("--allow", help="allow-list file: `path name` per line")
    ap.add_argument("--root", default=".", help="paths in the report are relative to this")
    ap.add_argument("--self-test", action="store_true")
    args = ap.parse_args()
    if args.self_test:
        return self_test()
    allowed = read_allow_list(args.allow)
    over, used = [], set()
    for path in sources(args.paths):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        rel = os.path.normpath(os.path.relpath(path, args.root))
        for line, name, lines in long_functions(text, args.max):
            if (rel, name) in allowed:
                used.add((rel, name))
                print("allowed: %s:%d: %s is %d lines" % (rel, line, name, lines))
            else:
                over.append("%s:%d: %s is %d lines (over %d)" % (rel, line, name, lines, args.max))
    for entry in sorted(allowed - used):
        print("stale allow-list entry (no longer long; remove it): %s %s" % entry)
    for o in over:
        print(o)
    return 1 if over or (allowed - used) else 0


if __name__ == "__main__":
    sys.exit(main())
