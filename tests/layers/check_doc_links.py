#!/usr/bin/python3
"""Fails when a documentation link or a citation of the docs points nowhere.

Checked:
  (a) every relative link [text](target) or reference definition
      [label]: target in README.md and docs/**/*.md: the target file (or
      folder) must exist, and an anchor #slug on a Markdown target must be
      produced by one of that file's headings;
  (b) every citation docs/<path>.md or docs/<path>.md#<anchor> in the
      repository's .cpp, .hpp, .yaml, .py and CMakeLists.txt files: the file
      must exist and the anchor must be one of its headings' slugs.

Anchors follow GitHub's heading slugs: the heading's text (inline markup
removed) lowercased, every character that is not a letter, a digit, a space,
'-' or '_' dropped, spaces turned into '-'; a repeated slug gets -1, -2, ...
Explicit <a name="..."> / <a id="..."> anchors count too. Links with a scheme
(https:, mailto:, ...) are not followed. Every problem is printed as
file:line: message; the exit status is 1 when there is any.

usage: check_doc_links.py [SOURCE_DIR]   (default: the repository holding this script)
"""
import os
import pathlib
import re
import subprocess
import sys
import urllib.parse

FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
ATX = re.compile(r"^ {0,3}(#{1,6})(?:[ \t]+(.*?))?(?:[ \t]+#+)?[ \t]*$")
SETEXT = re.compile(r"^ {0,3}(=+|-+)[ \t]*$")
HTML_ANCHOR = re.compile(r"""<a\s[^>]*\b(?:name|id)\s*=\s*["']([^"']+)["']""", re.I)
CODE_SPAN = re.compile(r"(`+)(.+?)\1")
INLINE_LINK = re.compile(r"!?\[((?:[^\[\]]|\[[^\]]*\])*)\]\(\s*(<[^>]*>|[^)\s]*)(?:\s+(?:\"[^\"]*\"|'[^']*'|\([^)]*\)))?\s*\)")
REFERENCE_DEF = re.compile(r"^ {0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)")
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")
LINE_ANCHOR = re.compile(r"^L\d+(?:C\d+)?(?:-L\d+(?:C\d+)?)?$")
CITATION = re.compile(r"(?<![\w./-])(docs/(?:[\w.-]+/)*[\w.-]+\.md)(?:#([\w-]*))?")

CITING_SUFFIXES = (".cpp", ".hpp", ".yaml", ".py")
SKIPPED_DIRS = {"build", "results"}


def repository_files(root):
    """Tracked and untracked-but-not-ignored files, relative to root."""
    try:
        out = subprocess.run(["git", "-C", str(root), "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], check=True, capture_output=True).stdout
        files = [f for f in out.decode().split("\0") if f]
        return sorted({f for f in files if (root / f).is_file()})
    except (OSError, subprocess.CalledProcessError):
        pass
    files = []
    for folder, dirs, names in os.walk(root):
        rel = pathlib.Path(folder).relative_to(root)
        dirs[:] = [d for d in dirs if not d.startswith(".") and not (rel == pathlib.Path(".") and d in SKIPPED_DIRS)]
        files += [str(rel / n) if str(rel) != "." else n for n in names]
    return sorted(files)


def markdown_lines(text):
    """(line number, line) of the lines outside fenced code blocks."""
    fence = None
    for number, line in enumerate(text.splitlines(), 1):
        m = FENCE.match(line)
        if fence is None and m:
            fence = m.group(1)
            continue
        if fence is not None:
            if m and m.group(1)[0] == fence[0] and len(m.group(1)) >= len(fence) and not line.strip()[len(m.group(1)):].strip():
                fence = None
            continue
        yield number, line


def heading_text(raw):
    """A heading's rendered text: inline code kept verbatim, markup dropped."""
    parts = []
    pos = 0
    for m in CODE_SPAN.finditer(raw):
        parts.append(("text", raw[pos:m.start()]))
        parts.append(("code", m.group(2).strip()))
        pos = m.end()
    parts.append(("text", raw[pos:]))
    out = []
    for kind, s in parts:
        if kind == "text":
            s = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", s)   # links and images: their text
            s = re.sub(r"<[^>]+>", "", s)                      # HTML tags
            s = re.sub(r"(?<![\w\\])_+([^_]+?)_+(?!\w)", r"\1", s)  # _emphasis_
            s = s.replace("*", "")
        out.append(s)
    return "".join(out)


def slug(text):
    return "".join(c for c in text.strip().lower() if c.isalnum() or c in " -_").replace(" ", "-")


def anchors_of(path, cache):
    """Every anchor a Markdown file's headings (and <a name/id>) produce."""
    if path in cache:
        return cache[path]
    anchors = set()
    seen = {}

    def add(text):
        base = slug(heading_text(text))
        n = seen.get(base, 0)
        seen[base] = n + 1
        anchors.add(base if n == 0 else f"{base}-{n}")

    previous = ""
    for _, line in markdown_lines(path.read_text(encoding="utf-8")):
        for m in HTML_ANCHOR.finditer(line):
            anchors.add(m.group(1))
        m = ATX.match(line)
        if m:
            add(m.group(2) or "")
            previous = ""
            continue
        if SETEXT.match(line) and previous.strip() and not previous.lstrip().startswith(("-", "*", "+", ">", "|")):
            add(previous.strip())
            previous = ""
            continue
        previous = line
    cache[path] = anchors
    return anchors


CHECKED = {"link": 0, "citation": 0}


def check_target(root, source, path_part, anchor, cache, where, problems, what):
    """Checks path_part#anchor: a link is relative to its file's folder (to the repository if it
    starts with '/'), an empty path is the file itself; a citation is relative to the repository."""
    CHECKED[what] += 1
    if what == "citation":
        target = (root / path_part).resolve()
    elif path_part:
        base = root if path_part.startswith("/") else source.parent
        target = (base / path_part.lstrip("/")).resolve()
    else:
        target = source
    shown = os.path.relpath(target, root)
    if not target.exists():
        problems.append(f"{where}: {what} '{path_part}': no file {shown}")
        return
    if anchor is None:
        return
    if target.is_dir():
        problems.append(f"{where}: {what} '{path_part}#{anchor}': {shown} is a folder, it has no anchors")
    elif target.suffix.lower() == ".md":
        if anchor not in anchors_of(target, cache):
            problems.append(f"{where}: {what} '{path_part}#{anchor}': no heading of {shown} has the anchor "
                            f"#{anchor}")
    elif not LINE_ANCHOR.match(anchor):
        problems.append(f"{where}: {what} '{path_part}#{anchor}': {shown} is not Markdown; only line anchors "
                        f"(#L10, #L10-L20) can point into it")


def check_markdown(root, rel, cache, problems):
    source = (root / rel).resolve()
    for number, line in markdown_lines(source.read_text(encoding="utf-8")):
        targets = []
        m = REFERENCE_DEF.match(line)
        if m:
            targets.append(m.group(1))
        scan = CODE_SPAN.sub(lambda c: " " * len(c.group(0)), line)
        targets += [t.group(2) for t in INLINE_LINK.finditer(scan)]
        for target in targets:
            if target.startswith("<") and target.endswith(">"):
                target = target[1:-1]
            if not target or SCHEME.match(target) or target.startswith("//"):
                continue
            path_part, hash_, anchor = target.partition("#")
            check_target(root, source, urllib.parse.unquote(path_part), urllib.parse.unquote(anchor) if hash_ else None,
                         cache, f"{rel}:{number}", problems, "link")


def check_citations(root, rel, cache, problems):
    source = root / rel
    try:
        text = source.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        return
    for number, line in enumerate(text.splitlines(), 1):
        for m in CITATION.finditer(line):
            path_part, anchor = m.group(1), m.group(2)
            check_target(root, source, path_part, anchor, cache, f"{rel}:{number}", problems, "citation")


def main(argv):
    root = pathlib.Path(argv[1] if len(argv) > 1 else pathlib.Path(__file__).resolve().parents[2]).resolve()
    if not (root / "docs").is_dir():
        print(f"check_doc_links: {root} has no docs/ folder", file=sys.stderr)
        return 2
    files = repository_files(root)
    markdown = [f for f in files if f == "README.md" or (f.startswith("docs/") and f.endswith(".md"))]
    citing = [f for f in files if f.endswith(CITING_SUFFIXES) or pathlib.PurePath(f).name == "CMakeLists.txt"]
    cache = {}
    problems = []
    for rel in markdown:
        check_markdown(root, rel, cache, problems)
    for rel in citing:
        check_citations(root, rel, cache, problems)
    for p in problems:
        print(p)
    print(f"check_doc_links: {CHECKED['link']} links in {len(markdown)} Markdown files, {CHECKED['citation']} "
          f"citations in {len(citing)} files, {len(problems)} problem(s)",
          file=sys.stderr if problems else sys.stdout)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
