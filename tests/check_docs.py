#!/usr/bin/env python3
"""The README and docs/ as a user meets them: every relative link resolves (the file, and the
heading an anchor names), and every command in the README's tables runs.

A command is a table cell's `erp ...`, `ctest ...` or `bash scripts/...` in backticks. Each runs
(erp as the built binary, in a scratch folder; ctest in the repository) and must exit 0. A row
that says it takes minutes ("min" in a cell, as a synthesis or a bench does) is given 20 s: it
passes if it is still working then with no error on stderr, which is as far as a mistyped
option or a renamed script gets.

usage: check_docs.py REPO ERP_BINARY
"""
import os
import re
import shlex
import signal
import subprocess
import sys
import tempfile

LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
HEADING = re.compile(r"^(#+)\s+(.*)$")
COMMAND = re.compile(r"`((?:erp |bash scripts/|ctest )[^`]*)`")


def slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces as hyphens."""
    text = re.sub(r"[`*_]", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    found = set()
    in_code = False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("```"):
                in_code = not in_code
            m = HEADING.match(line)
            if m and not in_code:
                found.add(slug(m.group(2)))
    return found


def check_links(repo, files):
    failures = []
    count = 0
    for path in files:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for target in LINK.findall(text):
            count += 1
            if re.match(r"^[a-z]+:", target):
                continue  # a web address: not ours to check offline
            file_part, _, anchor = target.partition("#")
            resolved = path if not file_part else os.path.normpath(
                os.path.join(os.path.dirname(path), file_part))
            where = os.path.relpath(path, repo)
            if not os.path.exists(resolved):
                failures.append(f"{where}: link '{target}' names a missing file")
            elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
                failures.append(f"{where}: link '{target}' names a missing heading")
    return count, failures


def table_commands(readme):
    rows = []
    with open(readme, encoding="utf-8") as f:
        for line in f:
            if not line.startswith("|"):
                continue
            long_running = re.search(r"\bmin\b", line) is not None
            for command in COMMAND.findall(line):
                words = command.split()
                if words[0] != "bash" and len(words) < 3:
                    continue  # `erp sim` names a command; a command line gives its options
                if (command, long_running) not in rows:
                    rows.append((command, long_running))
    return rows


def run(command, long_running, repo, erp, scratch):
    """None if the command ran (or, long running, is still at work with no error); else why not.
    It runs in a session of its own, so a timeout stops it and everything it started."""
    words = shlex.split(command)
    cwd = scratch
    if words[0] == "erp":
        words[0] = erp
    elif words[0] == "ctest":
        cwd = repo  # its --test-dir is the repository's build tree
    else:
        words = ["bash", os.path.join(repo, words[1])] + words[2:]
    with tempfile.TemporaryFile() as err:
        process = subprocess.Popen(words, cwd=cwd, stdout=subprocess.DEVNULL, stderr=err,
                                   start_new_session=True)
        try:
            status = process.wait(timeout=20 if long_running else 600)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
            status = None
        err.seek(0)
        stderr = err.read().decode(errors="replace")
    last = (stderr.strip().splitlines() or ["(no output)"])[-1]
    if status is None:
        if long_running and "error" not in stderr.lower():
            return None
        return "timed out: " + last
    if status != 0:
        return f"exit status {status}: {last}"
    return None


def main():
    repo, erp = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    readme = os.path.join(repo, "README.md")
    docs = os.path.join(repo, "docs")
    files = [readme] + sorted(os.path.join(docs, f) for f in os.listdir(docs) if f.endswith(".md"))
    links, failures = check_links(repo, files)
    print(f"{links} links in {len(files)} pages")
    commands = table_commands(readme)
    if not commands:
        failures.append("README.md: no command in its tables")
    with tempfile.TemporaryDirectory() as scratch:
        for command, long_running in commands:
            problem = run(command, long_running, repo, erp, scratch)
            label = "started" if long_running else "ran"
            if problem:
                failures.append(f"README.md: `{command}`: {problem}")
                print(f"FAIL {command}: {problem}")
            else:
                print(f"ok   {label} {command}")
    for f in failures:
        print("FAIL " + f)
    print(f"{len(commands)} commands, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
