#!/usr/bin/python3
"""Test stand-in for the AR.Drone's telnetd (BusyBox, root shell without password):
127.0.0.1 on a free port (printed as "listening PORT"). Each connection gets /bin/sh.
Like a real telnetd it negotiates options (IAC WILL ECHO/SGA, DO TTYPE), echoes what
the client types, maps CR LF to LF and prints a banner and prompts, so the client's
option refusal, echo filtering and markers are exercised.
Usage: telnet_standin.py"""
import os
import select
import socket
import subprocess
import sys
import threading

IAC, DONT, DO, WONT, WILL, SB, SE = 255, 254, 253, 252, 251, 250, 240
ECHO, SGA, TTYPE = 1, 3, 24


def strip_telnet(data, state):
    """Removes IAC sequences from client bytes; `state` carries partial sequences."""
    out = bytearray()
    buf = state + data
    i = 0
    while i < len(buf):
        c = buf[i]
        if c != IAC:
            out.append(c)
            i += 1
            continue
        if i + 1 >= len(buf):
            break
        cmd = buf[i + 1]
        if cmd in (DO, DONT, WILL, WONT):
            if i + 2 >= len(buf):
                break
            i += 3
        elif cmd == SB:
            end = buf.find(bytes([IAC, SE]), i)
            if end < 0:
                break
            i = end + 2
        elif cmd == IAC:
            out.append(IAC)
            i += 2
        else:
            i += 2
    return bytes(out), bytes(buf[i:])


def serve(conn):
    conn.sendall(bytes([IAC, WILL, ECHO, IAC, WILL, SGA, IAC, DO, TTYPE]))
    conn.sendall(b"\r\n\r\nBusyBox v1.x (stand-in) built-in shell (ash)\r\n\r\n# ")
    sh = subprocess.Popen(["/bin/sh"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, bufsize=0)
    state = b""
    try:
        while True:
            r, _, _ = select.select([conn, sh.stdout], [], [], 30)
            if not r:
                break
            if conn in r:
                data = conn.recv(4096)
                if not data:
                    break
                text, state = strip_telnet(data, state)
                text = text.replace(b"\r\n", b"\n").replace(b"\r\0", b"\n")
                conn.sendall(text.replace(b"\n", b"\r\n"))  # echo, as the pty would
                sh.stdin.write(text)
                if b"\n" in text:
                    sh.stdin.write(b"printf '# '\n")  # the prompt after each line
            if sh.stdout in r:
                out = os.read(sh.stdout.fileno(), 4096)
                if not out:
                    break
                conn.sendall(out.replace(b"\n", b"\r\n"))
    finally:
        try:
            sh.stdin.close()
        except OSError:
            pass
        sh.wait(timeout=5)
        conn.close()


def main():
    srv = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    srv.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    srv.bind(("127.0.0.1", 0))
    srv.listen(4)
    print("listening", srv.getsockname()[1], flush=True)
    while True:
        conn, _ = srv.accept()
        threading.Thread(target=serve, args=(conn,), daemon=True).start()


if __name__ == "__main__":
    sys.exit(main())
