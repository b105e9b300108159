"""A throwaway PostgreSQL cluster for the tests: initdb in a temporary folder, as an
unprivileged user when run as root (PostgreSQL refuses to run as root), the server on a Unix
socket in that folder only (no TCP), stopped and removed at the end.

pg_hba.conf trusts local connections, except for the roles in `password_roles`, which must
give a password (scram-sha-256), so a wrong one can be tested.
"""

from __future__ import annotations

import glob
import os
import pwd
import shutil
import socket
import subprocess
import tempfile
import time
from pathlib import Path
from urllib.parse import quote

OS_USER = "awspg"
ADMIN = "aws_admin"  # the cluster's bootstrap superuser, for setting up
DATABASE = "aws"
ROLES = {"alice": "aws_therapist", "reader": "aws_readonly", "pwtest": "aws_therapist"}
"""The login roles conftest makes and the group each is in; pwtest must give a password."""
PASSWORD = "right horse battery"


class PostgresMissing(RuntimeError):
    """No PostgreSQL server binaries on this machine."""


def bindir() -> Path:
    """The folder of initdb, pg_ctl and postgres: pg_config --bindir, else the newest
    /usr/lib/postgresql/*/bin (Debian's postgresql package)."""
    candidates = []
    if shutil.which("pg_config"):
        out = subprocess.run(["pg_config", "--bindir"], capture_output=True, text=True)
        candidates.append(out.stdout.strip())
    candidates += sorted(glob.glob("/usr/lib/postgresql/*/bin"),
                         key=lambda p: int(Path(p).parent.name), reverse=True)
    for folder in candidates:
        if folder and all((Path(folder) / b).exists() for b in ("initdb", "pg_ctl", "postgres")):
            return Path(folder)
    raise PostgresMissing("PostgreSQL is not installed (no initdb, pg_ctl and postgres in "
                          "`pg_config --bindir` or /usr/lib/postgresql/*/bin): install the "
                          "Debian package postgresql (installer/dev-setup.sh does, as root)")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Cluster:
    def __init__(self, password_roles: tuple[str, ...] = ()):
        self.bin = bindir()
        self.password_roles = password_roles
        self.as_user = None
        if os.geteuid() == 0:
            _ensure_os_user()
            self.as_user = pwd.getpwnam(OS_USER)
        self.folder = Path(tempfile.mkdtemp(prefix="aws-pg-"))
        if self.as_user:
            os.chown(self.folder, self.as_user.pw_uid, self.as_user.pw_gid)
        self.data = self.folder / "data"
        self.port = _free_port()

    def _run(self, *argv: str) -> None:
        kw = {}
        if self.as_user:
            kw = {"user": self.as_user.pw_uid, "group": self.as_user.pw_gid,
                  "extra_groups": []}
        proc = subprocess.run([str(self.bin / argv[0]), *argv[1:]], capture_output=True,
                              text=True, cwd=self.folder, timeout=120, **kw)
        if proc.returncode != 0:
            raise RuntimeError(f"{argv[0]} failed ({proc.returncode}): {proc.stderr.strip()}")

    def start(self) -> Cluster:
        self._run("initdb", "-D", str(self.data), "-U", ADMIN, "-E", "UTF8", "--locale=C",
                  "--auth=trust", "--no-sync")
        hba = [f"local all {role} scram-sha-256" for role in self.password_roles]
        (self.data / "pg_hba.conf").write_text("\n".join([*hba, "local all all trust", ""]))
        options = (f"-k {self.folder} -c listen_addresses='' -p {self.port} -c fsync=off "
                   "-c synchronous_commit=off -c full_page_writes=off")
        self._run("pg_ctl", "-D", str(self.data), "-l", str(self.folder / "log"), "-w",
                  "-o", options, "start")
        return self

    def restart(self) -> None:
        """Stop the server (fast: sessions end, everything committed stays) and start it
        again with the same options; its output to the log, so no pipe is held open."""
        self._run("pg_ctl", "-D", str(self.data), "-l", str(self.folder / "log"), "-m", "fast",
                  "-w", "restart")

    def url(self, user: str = ADMIN, database: str = DATABASE) -> str:
        return (f"postgresql:///{database}?host={quote(str(self.folder), safe='')}"
                f"&port={self.port}&user={user}")

    def stop(self) -> None:
        try:
            if (self.data / "postmaster.pid").exists():
                self._run("pg_ctl", "-D", str(self.data), "-m", "fast", "-w", "stop")
        finally:
            shutil.rmtree(self.folder, ignore_errors=True)


def _ensure_os_user() -> None:
    """The unprivileged user that runs the test clusters; a second test process (pytest -n)
    may be making it at the same moment, so a failed useradd is fine once the user exists."""
    for _attempt in range(5):
        try:
            pwd.getpwnam(OS_USER)
            return
        except KeyError:
            made = subprocess.run(["useradd", "--system", "--no-create-home", "--shell",
                                   "/bin/false", OS_USER], capture_output=True, text=True)
            if made.returncode != 0:
                time.sleep(1.0)  # the other process holds /etc/passwd's lock
    pwd.getpwnam(OS_USER)  # still missing: KeyError names the user
