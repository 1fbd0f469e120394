#!/usr/bin/env python3
"""Checks the project's Markdown pages: README.md, docs/*.md, Testing/Benchmarks/RESULTS.md.

- every local link and image ([text](path), ![alt](path), [ref]: path, <a href>, <img src>)
  resolves to a file or directory of the repository;
- every #anchor (on the same page or on another .md page) names a heading of that page,
  by GitHub's slugs (lower case, punctuation dropped, spaces to '-', '-1', '-2' for
  repeated headings) or an explicit <a name/id>;
- links are relative (no leading '/', no file://) and no absolute path of a build machine
  (/work/, /home/, /tmp/, /root/, ..., or the --build-dir given) appears anywhere in the
  text, code blocks included.

Code blocks and inline code are not searched for links. Only the standard library.

usage: check-docs.py [ROOT] [--build-dir DIR]     (ctest: PreIntegration-DocsLinks)
Prints every problem as FILE:LINE: message; exit status 1 if there is any.
"""
import argparse
import glob
import os
import re
import sys
import urllib.parse

PAGES = ("README.md", "docs/*.md", "Testing/Benchmarks/RESULTS.md")
MACHINE_PATHS = re.compile(
    r"(?<![\w.~-])(/(?:work|home|tmp|root|farm|var/tmp|usr/src|builds?)/|file://)")
EXTERNAL = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*:")  # http:, https:, mailto:, ...
FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
ATX = re.compile(r"^ {0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
SETEXT = re.compile(r"^ {0,3}(=+|-+)\s*$")
INLINE_LINK = re.compile(
    r"(!?)\[((?:[^\[\]\\]|\\.|\[[^\[\]]*\])*)\]\(\s*(<[^>]*>|[^\s()]*(?:\([^\s()]*\)[^\s()]*)*)"
    r"(?:\s+(?:\"[^\"]*\"|'[^']*'|\([^)]*\)))?\s*\)")
REF_DEF = re.compile(r"^ {0,3}\[([^\]]+)\]:\s*(<[^>]*>|\S+)")
HTML_ATTR = re.compile(r"<(?:a|img|source)\b[^>]*?\b(href|src)\s*=\s*[\"']([^\"']*)[\"']", re.I)
HTML_ANCHOR = re.compile(r"<[a-z]+\b[^>]*?\b(?:name|id)\s*=\s*[\"']([^\"']+)[\"']", re.I)


def split_code(lines):
    """Yields (line number, text, in_code) for each line; fenced blocks are code."""
    fence = None
    for number, line in enumerate(lines, 1):
        m = FENCE.match(line)
        if fence is None and m:
            fence = m.group(1)
            yield number, line, True
        elif fence is not None:
            if m and m.group(1)[0] == fence[0] and len(m.group(1)) >= len(fence) \
                    and not line.strip()[len(m.group(1)):].strip():
                fence = None
            yield number, line, True
        else:
            yield number, line, False


def strip_inline(text):
    """Removes inline code spans and HTML comments (neither holds links)."""
    text = re.sub(r"(`+)(.+?)\1", lambda m: " " * len(m.group(0)), text)
    return text


def heading_text(raw):
    """A heading's visible text: links to their text, images to their alt, no markup."""
    t = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", raw)
    t = re.sub(r"<[^>]+>", "", t)
    return t


def slug(text):
    """GitHub's anchor for a heading text (before de-duplication)."""
    text = heading_text(text).strip().lower()
    return "".join(c for c in text if c.isalnum() or c in " -_").replace(" ", "-")


def anchors_of(path, cache={}):
    if path in cache:
        return cache[path]
    with open(path, encoding="utf-8") as fh:
        lines = fh.read().split("\n")
    seen, anchors = {}, set()
    previous = ""
    for _, line, in_code in split_code(lines):
        if in_code:
            previous = ""
            continue
        text = None
        m = ATX.match(line)
        if m:
            text = m.group(2)
        elif previous.strip() and SETEXT.match(line) and not previous.lstrip().startswith("|"):
            text = previous.strip()
        for a in HTML_ANCHOR.findall(line):
            anchors.add(a)
        if text is not None:
            base = slug(text)
            n = seen.get(base, 0)
            anchors.add(base if n == 0 else "%s-%d" % (base, n))
            seen[base] = n + 1
            previous = ""
        else:
            previous = line
    cache[path] = anchors
    return anchors


def links_of(lines):
    """Yields (line number, target, is_image) of every link outside code and comments."""
    in_comment = False
    for number, line, in_code in split_code(lines):
        if in_code:
            continue
        text = line
        # HTML comments (possibly over several lines) are not rendered.
        out = ""
        while text:
            if in_comment:
                end = text.find("-->")
                if end < 0:
                    text = ""
                else:
                    text, in_comment = text[end + 3:], False
            else:
                start = text.find("<!--")
                if start < 0:
                    out, text = out + text, ""
                else:
                    out, text, in_comment = out + text[:start], text[start + 4:], True
        text = strip_inline(out)
        for m in INLINE_LINK.finditer(text):
            yield number, m.group(3).strip("<>"), m.group(1) == "!"
        m = REF_DEF.match(text)
        if m:
            yield number, m.group(2).strip("<>"), False
        for kind, target in HTML_ATTR.findall(text):
            yield number, target, kind.lower() == "src"


def check_page(root, page, build_dir):
    problems = []
    path = os.path.join(root, page)
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    lines = text.split("\n")
    for number, line in enumerate(lines, 1):
        for m in MACHINE_PATHS.finditer(line):
            problems.append("%s:%d: absolute machine path %r" % (page, number, m.group(1)))
        if build_dir and build_dir in line:
            problems.append("%s:%d: the build directory %s" % (page, number, build_dir))
    for number, target, is_image in links_of(lines):
        what = "image" if is_image else "link"
        where = "%s:%d: %s %r" % (page, number, what, target)
        if not target:
            problems.append("%s: empty target" % where)
            continue
        if target.lower().startswith("file:"):
            problems.append("%s: file:// link (use a relative path)" % where)
            continue
        if EXTERNAL.match(target):
            continue
        if target.startswith("/"):
            problems.append("%s: absolute path (use a path relative to %s)" % (where, page))
            continue
        file_part, _, anchor = target.partition("#")
        file_part = urllib.parse.unquote(file_part.split("?", 1)[0])
        resolved = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) \
            if file_part else path
        if os.path.relpath(resolved, root).startswith(".."):
            problems.append("%s: points outside the repository" % where)
            continue
        if not os.path.exists(resolved):
            problems.append("%s: no such file %s" % (where, os.path.relpath(resolved, root)))
            continue
        if anchor:
            if not resolved.endswith(".md") or os.path.isdir(resolved):
                problems.append("%s: #anchor on a file that is not a Markdown page" % where)
            elif urllib.parse.unquote(anchor) not in anchors_of(resolved):
                problems.append("%s: no heading #%s in %s" % (
                    where, anchor, os.path.relpath(resolved, root)))
    return problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root", nargs="?", default=os.path.join(os.path.dirname(__file__), ".."))
    ap.add_argument("--build-dir", help="a build directory whose path must not appear")
    args = ap.parse_args(argv)
    root = os.path.abspath(args.root)
    build_dir = os.path.abspath(args.build_dir) if args.build_dir else None
    pages = []
    for pattern in PAGES:
        found = sorted(glob.glob(os.path.join(root, pattern)))
        if not found:
            print("missing: %s" % pattern)
            return 1
        pages += [os.path.relpath(p, root) for p in found]
    problems = []
    for page in pages:
        problems += check_page(root, page, build_dir)
    for p in problems:
        print(p)
    print("checked %d pages: %d problem(s)" % (len(pages), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
