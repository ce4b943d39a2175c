#!/usr/bin/env python3
"""usage: readme_flags.py MJNAV README

The README's command table lists every command and every flag: each subcommand that `mjnav --help`
names (and the subcommands of those that group them) has a row starting with its name, and its
rows together name every flag its --help shows."""
import re
import subprocess
import sys

mjnav, readme = sys.argv[1:3]
text = open(readme, encoding="utf-8").read()
rows = [l for l in text.splitlines() if l.startswith("| `mjnav ")]


def help_of(words):
    p = subprocess.run([mjnav, *words, "--help"], capture_output=True, text=True)
    assert p.returncode == 0, (words, p.stderr)
    return p.stdout


def subcommands(help_text):
    part = help_text.split("Subcommands:", 1)
    if len(part) < 2:
        return []
    return re.findall(r"^  ([a-z][a-z0-9-]*)\s", part[1], re.M)


missing = []
commands = []
for name in subcommands(help_of([])):
    nested = subcommands(help_of([name]))
    commands += [[name, n] for n in nested] if nested else [[name]]
    # A command with subcommands and flags of its own (bench, bench merge) needs both rows.
    if nested and set(re.findall(r"^\s+(?:-\w,)?(--[a-z][a-z0-9-]*)", help_of([name]), re.M)) - {"--help"}:
        commands.append([name])
for words in commands:
    prefix = "| `mjnav " + " ".join(words)
    mine = [r for r in rows if r.startswith(prefix + " ") or r.startswith(prefix + "`")]
    if not mine:
        missing.append("no row for mjnav " + " ".join(words))
        continue
    flags = set(re.findall(r"^\s+(?:-\w,)?(--[a-z][a-z0-9-]*)", help_of(words), re.M)) - {"--help"}
    for flag in sorted(flags):
        if not any(re.search(re.escape(flag) + r"(?![a-z0-9-])", r) for r in mine):
            missing.append("mjnav %s: %s not in its README row" % (" ".join(words), flag))
assert not missing, "\n".join(missing)
print("ok: the README lists all %d commands and every flag of each" % len(commands))
