"""Test set-up: Qt bindings, private cache/data folders, and VTK clean-up."""

import os

os.environ.setdefault("QT_API", "pyside6")
os.environ.setdefault("PYVISTA_OFF_SCREEN", "true")

import atexit  # noqa: E402
import shutil  # noqa: E402
import subprocess  # noqa: E402

import pytest  # noqa: E402


def pytest_configure(config):
    """Under `pytest -n` each worker process gets an X server of its own. On one shared
    display the windows of two workers take the keyboard focus from each other, and a test
    that checks where the focus went would fail whenever the other worker's window was
    activated in between."""
    if os.environ.get("PYTEST_XDIST_WORKER") and shutil.which("Xvfb"):
        read, write = os.pipe()
        server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0",
                                   "1280x1024x24", "-nolisten", "tcp"], pass_fds=(write,),
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write)
        with os.fdopen(read) as chosen:  # Xvfb writes the display number it took
            number = chosen.readline().strip()
        if not number.isdigit():
            server.kill()
            raise RuntimeError("Xvfb did not start for this test worker")
        os.environ["DISPLAY"] = f":{number}"
        atexit.register(server.terminate)
    # as the window does (awsapp/gui/app.py): an X error is a line in the log, not exit(1)
    # of the whole test process (CI lost workers so while VTK drew)
    from awsapp.x_errors import keep_running_on_x_errors

    keep_running_on_x_errors()


def pytest_collection_modifyitems(config, items):
    """Longest files first. `--dist loadfile` hands whole files to the workers in
    collection order; a long file handed out last keeps one worker busy alone at the end.
    A file's weight is the CPU seconds its `slow` tests state (`@pytest.mark.slow(cpu_s=N)`,
    measured on the development machine), the rest keep their order after them."""
    weight: dict = {}
    for item in items:
        mark = item.get_closest_marker("slow")
        if mark:
            weight[item.path] = weight.get(item.path, 0) + mark.kwargs.get("cpu_s", 30)
    items.sort(key=lambda item: -weight.get(item.path, 0))


@pytest.fixture(autouse=True)
def _private_folders(tmp_path, monkeypatch):
    """Each test gets its own cache and data folders; nothing touches the user's."""
    monkeypatch.setenv("AWS_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv("AWS_DATA_DIR", str(tmp_path / "data"))
    yield


@pytest.fixture
def window(qtbot):
    """The main window on a fresh sheet (GUI tests); closed cleanly afterwards."""
    from tests.gui_support import close_window, make_window

    w = make_window(qtbot)
    yield w
    close_window(w)


@pytest.fixture
def db(tmp_path):
    """A patient database of the test's own."""
    from awsapp.records.database import Database

    database = Database(tmp_path / "patients.sqlite3")
    yield database
    database.close()


@pytest.fixture
def db_window(qtbot, db):
    """The main window on a fresh sheet that saves into `db`; closed cleanly afterwards."""
    from awsapp.records.patient import Patient
    from tests.gui_support import close_window, make_window

    w = make_window(qtbot, Patient(height_cm=180.0, side="left"), db=db)
    yield w
    close_window(w)


@pytest.fixture(scope="session")
def pg_cluster():
    """A throwaway PostgreSQL cluster for the session (tests/pg_cluster.py) with the database
    `aws` set up by server-init and the login roles pg_cluster.ROLES. Without PostgreSQL installed
    this fails, saying so: the server tests are part of the suite, never skipped."""
    import psycopg

    from awsapp.records import server_schema
    from tests.pg_cluster import PASSWORD, ROLES, Cluster, PostgresMissing

    try:
        cluster = Cluster(password_roles=("pwtest",))
    except PostgresMissing as exc:
        pytest.fail(str(exc), pytrace=False)
    try:
        cluster.start()
        with psycopg.connect(cluster.url(database="postgres"), autocommit=True) as conn:
            conn.execute("CREATE DATABASE aws")
        with psycopg.connect(cluster.url(), autocommit=True) as conn:
            server_schema.init_server(conn)
            for role, group in ROLES.items():
                conn.execute(f"CREATE ROLE {role} LOGIN IN ROLE {group}")
            conn.execute(f"ALTER ROLE pwtest PASSWORD '{PASSWORD}'")
        yield cluster
    finally:
        cluster.stop()


@pytest.fixture
def pg_url(pg_cluster):
    """The URL of the test cluster's database `aws` as the therapist alice, emptied first
    (patients, audit, and the change numbers start again)."""
    import psycopg

    with psycopg.connect(pg_cluster.url(), autocommit=True) as conn:
        conn.execute("TRUNCATE patients, visits, healthy, aws_audit RESTART IDENTITY")
        conn.execute("ALTER SEQUENCE aws_change_seq RESTART")
    return pg_cluster.url("alice")


@pytest.fixture(params=["sqlite", "postgresql"])
def storage(request, tmp_path):
    """The same tests against both backends: the laptop's SQLite file and the clinic server
    (as a therapist's role); the server is started only for the postgresql case."""
    from awsapp.records.storage import open_storage

    target = (tmp_path / "aws.sqlite3" if request.param == "sqlite"
              else request.getfixturevalue("pg_url"))
    with open_storage(target) as db:
        yield db
