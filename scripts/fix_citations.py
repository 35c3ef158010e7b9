#!/usr/bin/env python3
"""Rewrites citations of the first design notes to the documents in docs/.

Comments written against those notes cite them as `DESIGN.md Semantics 7`, `DESIGN.md, Firmware
rules`, `STYLE.md`, `control-protocol.md`, `trace-format v1` or `failures-contract.md`. This
script points each at the page that now holds it (docs/design.md §7 has the table). It is
idempotent: run it again after merging, and it changes only what still needs changing.

Usage: scripts/fix_citations.py [--check] [--clang-format] [ROOT]
  --check         change nothing; list what would change and exit 1 if anything would.
  --clang-format  run clang-format -i on the C++ files it rewrote (a longer citation can push
                  a comment past the column limit; clang-format reflows it).
"""

import re
import subprocess
import sys
from pathlib import Path

SEM = r"DESIGN\.md,?\s+Semantics\s+"


def sem_pair(m):
    sep = " and " if m.group(2).strip() == "and" else "–"
    second = ("§3." if sep == " and " else "3.") + m.group(3)
    return f"docs/design.md §3.{m.group(1)}{sep}{second}"


# (pattern, replacement), applied in order; the most specific forms come first. No replacement
# produces text that a pattern matches again, which keeps the rewrite idempotent.
RULES = [
    (re.compile(SEM + r"(\d+)(\s*[–-]\s*|\s+and\s+)(\d+)"), sem_pair),
    (re.compile(SEM + r"(\d+)"), r"docs/design.md §3.\1"),
    (re.compile(r"DESIGN\.md,\s+The parts"), "docs/design.md §1"),
    (re.compile(r"DESIGN\.md,\s+Data flow"), "docs/design.md §2"),
    (re.compile(r"DESIGN\.md,\s+Time in a run"), "docs/design.md §4"),
    (re.compile(r"DESIGN\.md,\s+CLI surface"), "docs/design.md §6"),
    # A comment may break the line between "Firmware" and "rules".
    (re.compile(r"DESIGN\.md,\s+Firmware\n(\s*)(//|#)\s*rules\)(\.?)[ \t]*"),
     r"docs/firmware-rules.md)\3\n\1\2 "),
    (re.compile(r"DESIGN\.md,\s+Firmware\s+rules"), "docs/firmware-rules.md"),
    (re.compile(r"DESIGN\.md,\s+Wire protocol"), "docs/protocol.md"),
    (re.compile(r"(?<![\w/.-])DESIGN\.md"), "docs/design.md"),
    (re.compile(r"STYLE\.md,\s+Networking without heap churn"), "docs/style.md §4"),
    (re.compile(r"(?<![\w/.-])STYLE\.md"), "docs/style.md"),
    (re.compile(r"control-protocol\.md,\s+\"Trace conversion\";\s+trace-format\.md"),
     "docs/trace-format.md"),
    (re.compile(r"control-protocol\.md,\s+kStats"), "docs/protocol.md §6.5"),
    (re.compile(r"(?<![\w/.-])control-protocol(\.md|\s+v1)"), "docs/protocol.md"),
    (re.compile(r"docs:\s+trace-format\s+v1"), "docs/trace-format.md"),
    (re.compile(r"trace-format\s+v1\s+with the failure events of issue 6"),
     "docs/trace-format.md, with the failure events"),
    # Inside docs/, `trace-format.md` is already the right relative name.
    (re.compile(r"(?<![\w/.\[(-])trace-format(\.md|\s+v1)"), "docs/trace-format.md"),
    (re.compile(r"(?<![\w/.-])trace-format\s+v1"), "docs/trace-format.md"),
    (re.compile(r"(?<=[\[(])trace-format\.md(?![)\]])"), "docs/trace-format.md"),
    (re.compile(r"(?<![\w/.-])trace-format's"), "docs/trace-format.md's"),
    (re.compile(r"issue 6,\s+failures-contract\.md"), "docs/failures.md"),
    (re.compile(r"(?<![\w/.-])failures-contract\.md"), "docs/failures.md"),
    (re.compile(r"(?<![\w/.-])notes/collaboration\.md,?\s+step\s+(\d+)"),
     r"docs/design.md §3.9, step \1"),
    (re.compile(r"(?<![\w/.-])notes/collaboration\.md"), "docs/design.md §3.9"),
]

# These two hold the old spellings on purpose.
SKIP = {"scripts/fix_citations.py", "scripts/check_citations.py"}
TEXT_SUFFIXES = {".h", ".hpp", ".cpp", ".cc", ".c", ".py", ".sh", ".md", ".txt", ".cmake", ".in",
                 ".js", ".html", ".css", ".json", ".yml", ".yaml", ".tsv"}


def repo_files(root):
    """Every file git tracks or would track below root (all files, outside a checkout)."""
    try:
        out = subprocess.run(["git", "-C", str(root), "ls-files", "-co", "--exclude-standard"],
                             check=True, capture_output=True, text=True).stdout
        return [n for n in out.splitlines() if n]
    except (OSError, subprocess.CalledProcessError):
        return [str(p.relative_to(root)) for p in root.rglob("*")
                if p.is_file() and not any(part.startswith((".git", "build", "runs"))
                                           for part in p.relative_to(root).parts)]


def tracked_files(root):
    return sorted(n for n in repo_files(root)
                  if n not in SKIP and (Path(n).suffix in TEXT_SUFFIXES
                                        or Path(n).name in ("CMakeLists.txt", "LABEL", "run")))


def rewrite(text):
    for pattern, repl in RULES:
        text = pattern.sub(repl, text)
    return text


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if not a.startswith("--")]
    root = Path(args[0] if args else Path(__file__).resolve().parent.parent).resolve()
    changed = []
    for name in tracked_files(root):
        path = root / name
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError):
            continue
        new = rewrite(text)
        if new != text:
            changed.append(name)
            if not check:
                path.write_text(new, encoding="utf-8")
    cxx = [root / n for n in changed if Path(n).suffix in (".h", ".hpp", ".cpp", ".cc", ".c")]
    if not check and "--clang-format" in argv and cxx:
        subprocess.run(["clang-format", "-i", *map(str, cxx)], check=True)
    verb = "would rewrite" if check else "rewrote"
    for name in changed:
        print(f"fix_citations: {verb} {name}")
    return 1 if check and changed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
