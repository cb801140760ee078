#!/usr/bin/env python3
"""The SIL executables as a new user meets them: `--help` prints the usage on
stdout and exits 0; a cell started with no firmware says what it waits for
within a second instead of staying silent.

usage: cli_test.py help CELL FIRMWARE MONITOR | waiting CELL LAYOUT DOMAIN
"""
import select
import subprocess
import sys
import time


def check_help(binaries):
    for binary in binaries:
        run = subprocess.run([binary, '--help'], capture_output=True, text=True, timeout=30)
        if run.returncode != 0 or not run.stdout.startswith('usage: '):
            print(f'FAIL {binary} --help: exit {run.returncode}, stdout {run.stdout[:80]!r}')
            return 1
        print(f'ok   {binary} --help: {run.stdout.splitlines()[0]}')
    return 0


def check_waiting(cell, layout, domain):
    process = subprocess.Popen([cell, '--layout', layout, '--domain', domain, '--quiet'],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        start = time.monotonic()
        ready, _, _ = select.select([process.stderr], [], [], 1.0)
        line = process.stderr.readline() if ready else ''
        elapsed = time.monotonic() - start
    finally:
        process.kill()
        process.wait()
    expected = f'waiting for firmware on DDS domain {domain}'
    if expected not in line:
        print(f'FAIL no "{expected}" within 1 s (got {line!r})')
        return 1
    print(f'ok   "{line.strip()}" after {elapsed:.2f} s')
    return 0


def main():
    if len(sys.argv) == 5 and sys.argv[1] == 'help':
        return check_help(sys.argv[2:])
    if len(sys.argv) == 5 and sys.argv[1] == 'waiting':
        return check_waiting(*sys.argv[2:])
    print(__doc__)
    return 2


if __name__ == '__main__':
    sys.exit(main())
