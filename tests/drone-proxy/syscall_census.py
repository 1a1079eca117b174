#!/usr/bin/env python3
"""Every system call the static armel drone-proxy makes in a live relay, under
`qemu-arm -strace`, checked against Linux 2.6.27 (the oldest AR.Drone 1.0 firmware
kernel we target, docs/deployment.md).

Runs one end-to-end relay test (emulator + proxy + pty controller) with the proxy
under qemu-arm -strace, lists every call with its count and the kernel release that
introduced it, and fails on a call newer than 2.6.27 unless it is ENOSYS-tolerant
(glibc retries it with an older call when the kernel says ENOSYS; docs/deployment.md
says where that fallback is and how far it is proven), or on a call missing from the
table below (add it, with its release, after checking).
"""
import argparse
import collections
import os
import re
import subprocess
import sys
import tempfile

# Release that added each call (man 2 syscalls, "Kernel" column; the ARM socket calls
# socket/bind/connect/send/recv/getsockname are the EABI entries of the 2.6 series,
# all well before 2.6.27).
INTRODUCED = {
    "bind": "2.6.0",
    "_llseek": "1.2", "brk": "1.0", "clock_gettime": "2.6.0", "clock_nanosleep": "2.6.0",
    "close": "1.0", "connect": "2.6.0", "exit": "1.0", "exit_group": "2.6.0",
    "fcntl64": "2.4.0", "fstat64": "2.4.0", "fstatat64": "2.6.16", "futex": "2.6.0",
    "getpid": "1.0", "getrandom": "3.17", "getsockname": "2.6.0", "gettid": "2.4.11",
    "ioctl": "1.0", "kill": "1.0", "madvise": "2.4.0", "mmap2": "2.4.0", "mprotect": "1.0",
    "mremap": "2.0", "munmap": "1.0", "nanosleep": "2.0", "open": "1.0", "openat": "2.6.16",
    "poll": "2.2.0", "read": "1.0", "readlink": "1.0", "recv": "2.6.0", "recvfrom": "2.6.0",
    "rt_sigaction": "2.2.0", "rt_sigprocmask": "2.2.0", "rt_sigreturn": "2.2.0",
    "send": "2.6.0", "sendto": "2.6.0", "set_robust_list": "2.6.17", "set_tid_address": "2.6.0",
    "set_tls": "2.6.12", "sigreturn": "1.0", "socket": "2.6.0", "stat64": "2.4.0",
    "tgkill": "2.6.0", "ugetrlimit": "2.4.0", "uname": "1.0", "write": "1.0",
    "writev": "2.0", "clock_gettime64": "5.1", "statx": "4.11", "ppoll": "2.6.16",
    "ppoll_time64": "5.1", "prlimit64": "2.6.36", "rseq": "4.18", "pipe2": "2.6.27",
    "dup3": "2.6.27", "getuid32": "2.4.0", "geteuid32": "2.4.0", "getgid32": "2.4.0",
    "getegid32": "2.4.0", "sysinfo": "1.0", "lseek": "1.0", "getcwd": "2.2.0",
}
# Newer than 2.6.27, but glibc falls back on ENOSYS (docs/deployment.md).
ENOSYS_TOLERANT = {
    "clock_gettime64": "glibc's __clock_gettime64 retries with clock_gettime (32-bit time)",
    "getrandom": "malloc's tcache key falls back to a clock-based value",
}
LIMIT = "2.6.27"


def version(v):
    return tuple(int(x) for x in v.split("."))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--e2e", required=True, help="drone_proxy_e2e_tests binary")
    ap.add_argument("--proxy", required=True, help="the armel drone-proxy")
    ap.add_argument("--test", default="take-off move hover and land then serial silence hovers and lands")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="tandem-syscalls-") as tmp:
        log = os.path.join(tmp, "strace.log")
        env = dict(os.environ)
        env["TANDEM_PROXY_CMD"] = f"qemu-arm -cpu arm926 -strace -D {log} {args.proxy}"
        run = subprocess.run([args.e2e, "-w", "NoTests", args.test], env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                             timeout=300)
        if run.returncode != 0:
            print(run.stdout)
            print("syscall census: the relay test itself failed")
            return 1
        with open(log, errors="replace") as f:
            names = collections.Counter(m.group(1) for line in f
                                        if (m := re.match(r"^\d+ (\w+)\(", line)))
    if not names:
        print("syscall census: no system calls logged (is qemu-arm -strace working?)")
        return 1
    bad = []
    print(f"{'syscall':<20} {'calls':>8}  since   verdict")
    for name, count in sorted(names.items()):
        since = INTRODUCED.get(name)
        if since is None:
            verdict = "UNKNOWN: add it to INTRODUCED"
            bad.append(name)
        elif version(since) <= version(LIMIT):
            verdict = "ok"
        elif name in ENOSYS_TOLERANT:
            verdict = "ENOSYS-tolerant: " + ENOSYS_TOLERANT[name]
        else:
            verdict = f"NEWER THAN {LIMIT}"
            bad.append(name)
        print(f"{name:<20} {count:>8}  {since or '?':<7} {verdict}")
    print(f"{len(names)} distinct system calls, {sum(names.values())} calls")
    if bad:
        print("syscall census FAILED: " + ", ".join(bad))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
