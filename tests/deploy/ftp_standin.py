#!/usr/bin/python3
"""Test stand-in for the AR.Drone's FTP server: anonymous, writable, rooted at a
directory, on 127.0.0.1 and a free port (printed as "listening PORT").
Usage: ftp_standin.py ROOT"""
import sys

from pyftpdlib.authorizers import DummyAuthorizer
from pyftpdlib.handlers import FTPHandler
from pyftpdlib.servers import FTPServer


def main():
    root = sys.argv[1]
    auth = DummyAuthorizer()
    auth.add_anonymous(root, perm="elradfmwMT")
    handler = FTPHandler
    handler.authorizer = auth
    handler.passive_ports = None
    handler.masquerade_address = None
    server = FTPServer(("127.0.0.1", 0), handler)
    server.max_cons = 8
    print("listening", server.socket.getsockname()[1], flush=True)
    server.serve_forever(timeout=0.5)


if __name__ == "__main__":
    main()
