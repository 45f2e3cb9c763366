"""What the table was measured on: CPU model, cores, Python, numpy, peers' versions."""

import datetime
import os
import platform
import subprocess
from importlib import metadata

PEER_DISTRIBUTIONS = ("ferrifuzz", "pyfuzzylite", "simpful", "scikit-fuzzy", "pin", "numpy")


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def cores():
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:
        usable = os.cpu_count()
    return usable, os.cpu_count()


def version(dist):
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return "not installed"


def git_commit(repo):
    try:
        out = subprocess.run(["git", "-C", repo, "rev-parse", "--short", "HEAD"],
                             capture_output=True, text=True, timeout=10)
        return out.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def describe(repo):
    usable, total = cores()
    return {
        "cpu": cpu_model(),
        "cores": f"{usable} usable of {total} logical",
        "python": f"{platform.python_implementation()} {platform.python_version()}",
        "platform": platform.platform(),
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "pyfuzzy": version("pyfuzzy"),
        "commit": git_commit(repo),
        "peers": {d: version(d) for d in PEER_DISTRIBUTIONS},
    }
