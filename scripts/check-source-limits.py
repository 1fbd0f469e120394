#!/usr/bin/env python3
"""Checks the size rules of the contributor's guide (docs/contributing.md):
no source file over MAX_FILE lines and no function over MAX_FUNCTION lines in the
module's code (Filters/, Rendering/, Module/, Examples/, ParaView/), and a header
comment at the top of every such file saying what it owns.

usage: check-source-limits.py [ROOT] [--max-file 800] [--max-function 150]

C, C++ and GLSL functions are found by brace matching on the text with comments and
string literals blanked: a body is a '{' whose preceding code ends in ')' (possibly
followed by const/override/noexcept/a trailing return type or a constructor's
initialiser list) and does not belong to if/for/while/switch/catch. Python functions
come from the ast (decorators excluded). Prints every violation; exit status 1 if any.
"""
import argparse
import ast
import os
import re
import sys

DIRS = ("Filters", "Rendering", "Module", "Examples", "ParaView")
C_LIKE = (".h", ".cxx", ".cpp", ".cc", ".c", ".glsl", ".in.h")
PYTHON = (".py",)
CONTROL = {"if", "for", "while", "switch", "catch", "return", "sizeof", "decltype", "alignof"}
# A first comment line, a docstring or a shebang followed by one of those.
HEADER_C = re.compile(r"\A\s*(//|/\*)")
HEADER_PY = re.compile(r"\A(#![^\n]*\n)?(\s*#[^\n]*\n)*\s*(\"\"\"|'''|#)")


def blank_comments_and_strings(text):
    """Returns text of the same length and line structure, comments and literals as spaces."""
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
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]{0,16})\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = ")" + m.group(1) + '"'
            j = text.find(end, i + m.end())
            j = n if j < 0 else j + len(end)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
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


def c_functions(text):
    """Yields (name, line of the name, line of the closing brace) of every function."""
    code = blank_comments_and_strings(text)
    # Preprocessor lines are not code (a '#define X() {' would confuse the matcher).
    code = re.sub(r"(?m)^[ \t]*#.*$", lambda m: " " * len(m.group(0)), code)
    stack = []  # (is_function, name, start offset)
    for m in re.finditer(r"[{}]", code):
        pos = m.start()
        if m.group(0) == "{":
            stack.append(_classify_brace(code, pos))
        elif stack:
            is_function, name, start = stack.pop()
            # Only outermost function bodies: a lambda or local class inside is part of it.
            if is_function and not any(f for f, _, _ in stack):
                first = code.count("\n", 0, start) + 1
                last = code.count("\n", 0, pos) + 1
                yield name, first, last


def _classify_brace(code, pos):
    before = code[max(0, pos - 2000):pos]
    stripped = before.rstrip()
    # Trailing specifiers between ')' and '{'.
    stripped = re.sub(r"(\b(const|override|final|noexcept|volatile|mutable)\b\s*)+$", "", stripped).rstrip()
    stripped = re.sub(r"->\s*[\w:<>,\s\*&]+$", "", stripped).rstrip()
    # A constructor's initialiser list: ') : a(x), b{y}' -- walk back to the parameter list.
    init = re.search(r"\)\s*:\s*[\w:]+\s*[({][^;{}]*[)}]$", stripped, re.S)
    if init:
        stripped = stripped[: init.start() + 1]
    if not stripped.endswith(")"):
        return (False, "", pos)
    # Find the matching '(' and the word before it.
    depth, j = 0, len(stripped) - 1
    while j >= 0:
        if stripped[j] == ")":
            depth += 1
        elif stripped[j] == "(":
            depth -= 1
            if depth == 0:
                break
        j -= 1
    head = stripped[:j].rstrip()
    word = re.search(r"([~\w:]+|operator\s*\S+|\])\s*$", head)
    if not word:
        return (False, "", pos)
    name = word.group(1)
    if name == "]" or name.split("::")[-1] in CONTROL:
        return (False, "", pos)
    # The function starts at its name (the signature's line), not at its brace.
    return (True, name, pos - len(before) + word.start(1))


def python_functions(text, path):
    try:
        tree = ast.parse(text, filename=path)
    except SyntaxError:
        return  # a template such as preint-render.in is not Python yet
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            yield node.name, node.lineno, node.end_lineno


def source_files(root):
    for d in DIRS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, d)):
            dirnames[:] = sorted(x for x in dirnames if x != "__pycache__")
            for f in sorted(filenames):
                if f.endswith(C_LIKE + PYTHON) or f.endswith(".py.in"):
                    yield os.path.join(dirpath, f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root", nargs="?", default=os.path.join(os.path.dirname(__file__), ".."))
    ap.add_argument("--max-file", type=int, default=800)
    ap.add_argument("--max-function", type=int, default=150)
    args = ap.parse_args()
    root = os.path.abspath(args.root)
    problems, files, functions = [], 0, 0
    for path in source_files(root):
        rel = os.path.relpath(path, root)
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
        files += 1
        lines = text.count("\n") + (0 if text.endswith("\n") else 1)
        if lines > args.max_file:
            problems.append("%s: %d lines (limit %d)" % (rel, lines, args.max_file))
        is_python = path.endswith(PYTHON) or path.endswith(".py.in")
        header = HEADER_PY if is_python else HEADER_C
        if not header.match(text):
            problems.append("%s: no header comment saying what the file owns" % rel)
        found = python_functions(text, path) if is_python else c_functions(text)
        for name, first, last in found:
            functions += 1
            length = last - first + 1
            if length > args.max_function:
                problems.append("%s:%d: %s is %d lines (limit %d)" % (
                    rel, first, name, length, args.max_function))
    for p in problems:
        print(p)
    print("checked %d files, %d functions: %d problem(s)" % (files, functions, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
