#!/usr/bin/env python3
"""Run a command and check how it ends: its exit status (zero or non-zero) and a regular
expression that its output (stdout + stderr) must contain. For tests of error handling:
    expect.py --fail --regex 'left the domain' -- mpiexec -n 2 sph ...
"""
import argparse
import re
import subprocess
import sys

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--fail", action="store_true", help="the command must exit non-zero (default: zero)")
ap.add_argument("--regex", action="append", default=[], help="must occur in the output (repeatable)")
ap.add_argument("cmd", nargs=argparse.REMAINDER, help="-- command and arguments")
a = ap.parse_args()
cmd = a.cmd[1:] if a.cmd[:1] == ["--"] else a.cmd
if not cmd:
    ap.error("no command given")
p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
sys.stdout.write(p.stdout)
ok = True
if (p.returncode != 0) != a.fail:
    print(f"expect.py: exit status {p.returncode}, expected {'non-zero' if a.fail else 'zero'}  FAIL")
    ok = False
for r in a.regex:
    if not re.search(r, p.stdout):
        print(f"expect.py: output lacks /{r}/  FAIL")
        ok = False
print(f"expect.py: {'ok' if ok else 'FAIL'}")
sys.exit(0 if ok else 1)
