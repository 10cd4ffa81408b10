#!/usr/bin/env python3
"""Lists functions over 250 lines and source files over 800 lines in src/,
brep/, rays/ and mesh/ (the style rule of docs/architecture.md); exits 1 when
there is one. Functions are found by brace matching: a '{' that closes a line
ending a signature ')' (or ') const', ') override', '-> T') at namespace or class
depth opens a function body; comments, strings and character literals are
skipped. Lambdas count within the function that holds them.

  scripts/check-sizes.py [--max-function N] [--max-file N] [ROOT]
"""
import argparse
import os
import re
import sys

FOLDERS = ("src", "brep", "rays", "mesh")
EXTENSIONS = (".cpp", ".hpp", ".h", ".cc")


def strip_code(text):
    """The text with comments, strings and char literals blanked (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = ")" + m.group(1) + '"'
            j = text.find(end, i + m.end())
            j = n if j < 0 else j + len(end)
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(" " * (j - i))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


SIGNATURE_END = re.compile(
    r"\)\s*(const\s*)?(noexcept\s*)?(override\s*)?(final\s*)?(->\s*[\w:<>,\s&*]+)?"
    r"(:\s*[^;{}]*)?$", re.S)
NOT_FUNCTION = re.compile(r"\b(if|for|while|switch|catch|do|else)\s*\($|=\s*\[")


def functions(code):
    """(name, first line, line count) of every function body outside another one."""
    found = []
    depth = 0
    body_depth = None  # brace depth inside the current function body
    start_line = 0
    name = ""
    line = 1
    last = 0  # index after the last '{', '}' or ';'
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c in "{};":
            if c == "{" and body_depth is None:
                head = code[last:i].strip()
                paren = head.rfind(")")
                if head and paren >= 0 and SIGNATURE_END.search(head[: len(head)]) \
                        and not re.search(r"=\s*$", head) \
                        and not re.match(r"(namespace|struct|class|enum|union)\b", head.split("\n")[-1].strip()):
                    opening = head.find("(")
                    m = re.search(r"([~\w:]+)\s*$", head[:opening]) if opening >= 0 else None
                    if m and m.group(1) not in ("if", "for", "while", "switch", "catch"):
                        name = m.group(1)
                        body_depth = depth + 1
                        start_line = code.count("\n", 0, i) + 1
            if c == "{":
                depth += 1
            elif c == "}":
                if body_depth is not None and depth == body_depth:
                    found.append((name, start_line, line - start_line + 1))
                    body_depth = None
                depth -= 1
            last = i + 1
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--max-function", type=int, default=250)
    ap.add_argument("--max-file", type=int, default=800)
    ap.add_argument("root", nargs="?",
                    default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    args = ap.parse_args()
    violations = []
    for folder in FOLDERS:
        for dirpath, _, files in os.walk(os.path.join(args.root, folder)):
            for f in sorted(files):
                if not f.endswith(EXTENSIONS):
                    continue
                path = os.path.join(dirpath, f)
                rel = os.path.relpath(path, args.root)
                text = open(path, encoding="utf-8", errors="replace").read()
                lines = text.count("\n")
                if lines > args.max_file:
                    violations.append(f"{rel}: {lines} lines (file, over {args.max_file})")
                for fn, first, count in functions(strip_code(text)):
                    if count > args.max_function:
                        violations.append(
                            f"{rel}:{first}: {fn} {count} lines (function, over {args.max_function})")
    for v in violations:
        print(v)
    if violations:
        print(f"check-sizes: {len(violations)} over the limits", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
