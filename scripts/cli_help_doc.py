# SPDX-License-Identifier: GPL-3.0-or-later
"""Rewrites the "Options of every command" block of docs/cli.md from the
binary's --help output (tests/readme.sh checks the block against it), so
that a changed option table needs one command, not a hand edit:

    /usr/bin/python3 scripts/cli_help_doc.py [build/sqwell] [docs/cli.md]
"""
import re, subprocess, sys

exe = sys.argv[1] if len(sys.argv) > 1 else "build/sqwell"
path = sys.argv[2] if len(sys.argv) > 2 else "docs/cli.md"
text = open(path).read()
start = text.index("```console check\n$ sqwell --help\n")
end = text.index("```\n", start + 10)
out = ["```console check"]
for cmd in re.findall(r"^\$ sqwell (.*)$", text[start:end], re.M):
    r = subprocess.run([exe] + cmd.split(), capture_output=True, text=True)
    out += ["$ sqwell " + cmd, (r.stdout + r.stderr).rstrip("\n")]
new = text[:start] + "\n".join(out) + "\n" + text[end:]
if new != text:
    with open(path + ".tmp", "w") as f:
        f.write(new)
    import os
    os.replace(path + ".tmp", path)
    print("%s: options block rewritten" % path)
