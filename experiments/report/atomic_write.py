"""Writing a report's text: atomically, so a reader never sees half a file and a killed script
leaves the old one in place."""

import os
import sys


def write(path, text):
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def write_or_print(path, text):
    """To `path` when one is given, else to standard output."""
    if path:
        write(path, text)
    else:
        sys.stdout.write(text)
