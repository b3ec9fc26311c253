#!/usr/bin/env python3
"""Runs a command and writes its CPU time (user + system, microsecond
resolution from getrusage, where /usr/bin/time rounds to 10 ms) and its peak
RSS in KB (from /usr/bin/time, which measures the command alone) to OUT:
cpu_time.py OUT COMMAND...  Exits with the command's status."""
import os
import resource
import subprocess
import sys

out, command = sys.argv[1], sys.argv[2:]
rss_file = out + ".rss"
# The children already reaped before this script ran count too: a python3
# launcher (a version manager's shim) runs processes of its own and then
# execs Python, whose RUSAGE_CHILDREN keeps them. Only the command's part is
# wanted.
before = resource.getrusage(resource.RUSAGE_CHILDREN)
status = subprocess.call(["/usr/bin/time", "-f", "%M", "-o", rss_file] + command,
                         stdout=open(os.environ.get("CPU_TIME_STDOUT", os.devnull), "w"),
                         stderr=open(os.environ.get("CPU_TIME_STDERR", os.devnull), "w"))
usage = resource.getrusage(resource.RUSAGE_CHILDREN)
rss = open(rss_file).read().split()[-1] if os.path.exists(rss_file) else "0"
with open(out, "w") as f:
    cpu = (usage.ru_utime - before.ru_utime) + (usage.ru_stime - before.ru_stime)
    f.write(f"{cpu:.6f} {rss}\n")
sys.exit(status)
