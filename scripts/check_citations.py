#!/usr/bin/env python3
"""Fails when the tree cites a document that is not in it.

Checks every tracked text file (sources, scripts, build files, docs):
  - each `something.md` it names exists, relative to the file's folder or to the root;
  - each `§N` or `§N.M` written right after such a name is a numbered heading of that document
    (`## 3. Semantics`, `### 3.7 Plan`); ranges (`§3.8–3.9`) and lists (`§3.6 and §3.10`) count
    every number in them;
  - each Markdown link in a `.md` file ([text](target), with an optional #anchor) resolves
    relative to that file, and its anchor names a heading of the target;
  - none of the retired names of the first design notes (`DESIGN.md`, `STYLE.md`,
    `control-protocol`, `trace-format v1`, `failures-contract`) is left.
`scripts/fix_citations.py` rewrites the old citations. Exit 0 when all is well, 1 with one line
per problem (file:line: what) otherwise.

Usage: scripts/check_citations.py [ROOT]
       scripts/check_citations.py --self-test   (the checker and the rewrite on made-up input)
"""

import re
import subprocess
import sys
from pathlib import Path

# Documents that are cited before they land in the tree: accepted while absent, checked like any
# other once present.
PENDING = {"docs/trace-format.md"}

# These two spell the old names on purpose.
SKIP = {"scripts/fix_citations.py", "scripts/check_citations.py"}
TEXT_SUFFIXES = {".h", ".hpp", ".cpp", ".cc", ".c", ".py", ".sh", ".md", ".txt", ".cmake", ".in",
                 ".js", ".html", ".css", ".json", ".yml", ".yaml", ".tsv"}
TEXT_NAMES = {"CMakeLists.txt", "LABEL", "run"}

CITATION = re.compile(r"(?<![\w./-])((?:[\w.-]+/)*[\w-][\w.-]*\.md)\b")
NUMBER = r"(\d+(?:\.\d+)*)"
SECTION = re.compile(r"§\s?" + NUMBER + r"(?:\s*[–-]\s*§?\s?" + NUMBER + r")?")
# What may stand between a citation and its sections, or between two sections.
BETWEEN = re.compile(r"(?:[\s`*/#,)\]]|\band\b)*")
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$")
HEADING_NUMBER = re.compile(r"^§?\s?" + NUMBER + r"\.?(?:\s|$)")
RETIRED = [
    (re.compile(r"(?<![\w/.-])DESIGN\.md"), "DESIGN.md"),
    (re.compile(r"(?<![\w/.-])STYLE\.md"), "STYLE.md"),
    (re.compile(r"(?<![\w/.-])control-protocol\b"), "control-protocol"),
    (re.compile(r"(?<![\w/.-])trace-format\s+v1"), "trace-format v1"),
    (re.compile(r"(?<![\w/.-])failures-contract\b"), "failures-contract"),
]


def text_files(root):
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from fix_citations import repo_files
    names = repo_files(root)
    return sorted(n for n in names
                  if n not in SKIP and (root / n).is_file()
                  and (Path(n).suffix in TEXT_SUFFIXES or Path(n).name in TEXT_NAMES))


def slug(title):
    """The anchor GitHub gives a heading."""
    s = re.sub(r"[`*_]", "", title.strip().lower())
    s = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", s)
    s = re.sub(r"[^\w\- ]", "", s)
    return s.replace(" ", "-")


class Docs:
    """Headings of the Markdown documents, read once each."""

    def __init__(self, root):
        self.root = root
        self.cache = {}

    def headings(self, path):
        if path not in self.cache:
            numbers, anchors = set(), set()
            fence = False
            for line in path.read_text(encoding="utf-8").splitlines():
                if line.startswith("```"):
                    fence = not fence
                m = None if fence else HEADING.match(line)
                if not m:
                    continue
                anchors.add(slug(m.group(1)))
                n = HEADING_NUMBER.match(m.group(1))
                if n:
                    numbers.add(n.group(1))
            self.cache[path] = (numbers, anchors)
        return self.cache[path]


def resolve(root, name, target):
    """The cited file: relative to the citing file's folder, else to the root."""
    for base in ((root / name).parent, root):
        p = (base / target).resolve()
        if p.exists():
            return p
    return None


def pending(root, name, target):
    for base in ((root / name).parent, root):
        try:
            rel = (base / target).resolve().relative_to(root).as_posix()
        except ValueError:
            continue
        if rel in PENDING:
            return True
    return False


def sections_after(text, pos):
    """Section numbers written right after position `pos` (a citation's end)."""
    found = []
    while True:
        gap = BETWEEN.match(text, pos)
        m = SECTION.match(text, gap.end())
        if not m:
            return found
        found += [g for g in m.groups() if g]
        pos = m.end()


def line_of(text, pos):
    return text.count("\n", 0, pos) + 1


def check_file(root, docs, name, problems):
    text = (root / name).read_text(encoding="utf-8", errors="replace")
    is_md = name.endswith(".md")
    link_targets, reported = set(), set()
    if is_md:
        for m in LINK.finditer(text):
            target = m.group(1)
            if re.match(r"^[a-z][a-z0-9+.-]*:", target):  # a URL
                continue
            link_targets.add(m.start(1))
            file_part, _, anchor = target.partition("#")
            where = f"{name}:{line_of(text, m.start())}"
            if not file_part:
                path = root / name
            else:
                path = ((root / name).parent / file_part).resolve()
                if not path.exists():
                    try:
                        rel = path.relative_to(root).as_posix()
                    except ValueError:
                        rel = None
                    if rel not in PENDING:
                        problems.append(f"{where}: link to {target}, which does not exist")
                    continue
            if anchor and path.suffix == ".md" and anchor not in docs.headings(path)[1]:
                problems.append(f"{where}: link to {target}: no heading has the anchor #{anchor}")
    for m in CITATION.finditer(text):
        target = m.group(1)
        where = f"{name}:{line_of(text, m.start())}"
        if m.start(1) in link_targets:  # a link resolves relative to the file, checked above
            path = ((root / name).parent / target).resolve()
            path = path if path.exists() else None
            if path is None:
                continue
        else:
            path = resolve(root, name, target)
        if path is None:
            if not pending(root, name, target):
                problems.append(f"{where}: cites {target}, which is not in the tree")
                reported.add(m.start(1))
            continue
        for number in sections_after(text, m.end()):
            if number not in docs.headings(path)[0]:
                problems.append(f"{where}: cites {target} §{number}, which has no such section")
    for pattern, label in RETIRED:
        for m in pattern.finditer(text):
            if m.start() in reported:
                continue
            problems.append(f"{name}:{line_of(text, m.start())}: cites {label}, which is not in "
                            "the tree (scripts/fix_citations.py rewrites it)")


SELF_TEST_DOC = """# Doc
## 1. One
### 1.2 Two
## Plain heading
"""
SELF_TEST_BAD = {
    "a.h": "// docs/doc.md §1.3\n",                     # no such section
    "b.h": "// docs/doc.md §1–1.4\n",                   # the end of a range
    "c.h": "// docs/doc.md §1 and §7\n",                # the second of a list
    "d.h": "// docs/gone.md\n",                         # no such document
    "e.h": "// DESIGN.md Semantics 3\n",                # a retired name
    "f.h": "// (control-protocol v1)\n",                # a retired name without .md
    "docs/g.md": "[x](doc.md#nope)\n",                 # no such anchor
    "docs/h.md": "[x](../docs/none.md)\n",             # a link that does not resolve
    "docs/i.md": "[x](doc.md) §2\n",                    # a section after a link
}
SELF_TEST_GOOD = ("// docs/doc.md §1, docs/doc.md §1.2 and §1, docs/doc.md §1–1.2\n"
                  "// https://example.com/x/NOTES.md, docs/trace-format.md (pending)\n")
SELF_TEST_GOOD_MD = "[a](doc.md#1-one) [b](doc.md#plain-heading) [c](doc.md#doc) [d](trace-format.md)\n"


def self_test():
    """Runs the checker on a made-up tree: every bad form is caught, the good ones pass."""
    import tempfile
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp).resolve()
        (root / "docs").mkdir()
        (root / "docs/doc.md").write_text(SELF_TEST_DOC, encoding="utf-8")
        (root / "good.h").write_text(SELF_TEST_GOOD, encoding="utf-8")
        (root / "docs/good.md").write_text(SELF_TEST_GOOD_MD, encoding="utf-8")
        for name, text in SELF_TEST_BAD.items():
            (root / name).write_text(text, encoding="utf-8")
        docs = Docs(root)
        for name in ["good.h", "docs/good.md", "docs/doc.md", *SELF_TEST_BAD]:
            problems = []
            check_file(root, docs, name, problems)
            expected = 1 if name in SELF_TEST_BAD else 0
            if len(problems) != expected:
                failures.append(f"{name}: expected {expected} problem(s), got {problems}")
    # The rewrite turns every old form into one this checker accepts, and is idempotent.
    sys.dont_write_bytecode = True
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import fix_citations
    old = ("DESIGN.md Semantics 8–9; DESIGN.md, Firmware rules; STYLE.md, Networking without "
           "heap churn; control-protocol.md, kStats; (trace-format v1); failures-contract.md; "
           "notes/collaboration.md step 3; DESIGN.md Semantics 6 and 10")
    new = fix_citations.rewrite(old)
    want = ("docs/design.md §3.8–3.9; docs/firmware-rules.md; docs/style.md §4; "
            "docs/protocol.md §6.5; (docs/trace-format.md); docs/failures.md; "
            "docs/design.md §3.9, step 3; docs/design.md §3.6 and §3.10")
    if new != want:
        failures.append(f"fix_citations.rewrite gave {new!r}, expected {want!r}")
    if fix_citations.rewrite(new) != new:
        failures.append("fix_citations.rewrite is not idempotent")
    for f in failures:
        print(f"check_citations self-test: {f}")
    print(f"check_citations self-test: {'FAILED' if failures else 'ok'}")
    return 1 if failures else 0


def main(argv):
    if argv and argv[0] == "--self-test":
        return self_test()
    root = Path(argv[0] if argv else Path(__file__).resolve().parent.parent).resolve()
    docs = Docs(root)
    problems = []
    files = text_files(root)
    for name in files:
        check_file(root, docs, name, problems)
    for p in problems:
        print(p)
    if problems:
        print(f"check_citations: {len(problems)} problem(s) in {len(files)} files")
        return 1
    print(f"check_citations: {len(files)} files, every cited document and section exists")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
