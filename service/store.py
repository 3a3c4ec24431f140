"""The job store: the source of truth for every job (status, progress, timings, files, logs).

SQLite (WAL, one transaction per change) by default; PostgreSQL through a ``postgresql://`` URL. The SQL
is written once with ``?`` placeholders; :class:`Database` adapts it. The API process, the embedded
executor's job processes and remote workers all read and write jobs here, so nothing lives only in memory.
"""

from __future__ import annotations

import contextlib
import json
import sqlite3
import threading
import time
import uuid
from collections.abc import Iterator
from dataclasses import dataclass, fields
from enum import StrEnum
from pathlib import Path
from typing import Any

from sparis.pipeline.stages import NAMES, WEIGHTS


class Status(StrEnum):
    """A job's status (a ``str``: stored and served as its value)."""

    UPLOADING = "uploading"
    QUEUED = "queued"
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    CANCELED = "canceled"


STATUSES = tuple(Status)
TERMINAL = (Status.SUCCEEDED, Status.FAILED, Status.CANCELED)
#: The pipeline's stages in order, and the fraction of a whole job each takes (the stage registry).
STAGES, STAGE_WEIGHTS = NAMES, WEIGHTS

#: Schema migrations, applied in order; a database records the last one it has.
MIGRATIONS: list[str] = [
    """
    CREATE TABLE jobs (
        id TEXT PRIMARY KEY,
        owner TEXT,
        status TEXT NOT NULL,
        stage TEXT,
        stage_progress REAL NOT NULL DEFAULT 0,
        progress REAL NOT NULL DEFAULT 0,
        eta_s REAL,
        options TEXT NOT NULL,
        input TEXT,
        timings TEXT NOT NULL DEFAULT '{}',
        error_code TEXT,
        error_message TEXT,
        error_field TEXT,
        error_file TEXT,
        attempts INTEGER NOT NULL DEFAULT 0,
        cancel_requested INTEGER NOT NULL DEFAULT 0,
        from_stage TEXT,
        worker TEXT,
        heartbeat REAL,
        created REAL NOT NULL,
        updated REAL NOT NULL,
        queued_at REAL,
        started REAL,
        finished REAL
    );
    CREATE INDEX jobs_status ON jobs (status, queued_at);
    CREATE TABLE files (
        job_id TEXT NOT NULL,
        name TEXT NOT NULL,
        size BIGINT NOT NULL,
        sha256 TEXT NOT NULL,
        PRIMARY KEY (job_id, name)
    );
    CREATE TABLE logs (
        id INTEGER PRIMARY KEY AUTOINCREMENT,
        job_id TEXT NOT NULL,
        time REAL NOT NULL,
        line TEXT NOT NULL
    );
    CREATE INDEX logs_job ON logs (job_id, id);
    """,
    # 2: when a queued job was last handed to the distributed queue (None: not yet, or queued again)
    "ALTER TABLE jobs ADD COLUMN dispatched REAL",
    # 3: times the job's own process died; the retry limit counts these, not server restarts
    "ALTER TABLE jobs ADD COLUMN crashes INTEGER NOT NULL DEFAULT 0",
    # 4: the headline metrics of a finished job (the list shows its F-score without opening files)
    "ALTER TABLE jobs ADD COLUMN result TEXT",
    "CREATE INDEX jobs_updated ON jobs (updated)",
]


class Database:
    """A connection per thread to SQLite or PostgreSQL, with ``?`` placeholders in both."""

    def __init__(self, url: str):
        self.url = url
        self.postgres = url.startswith(("postgresql://", "postgres://"))
        if not self.postgres and not url.startswith("sqlite:///"):
            raise ValueError(f"database URL must be sqlite:///PATH or postgresql://..., got {url!r}")
        self._local = threading.local()

    def _connect(self) -> Any:
        if self.postgres:
            import psycopg

            return psycopg.connect(self.url, autocommit=False)
        path = Path(self.url.removeprefix("sqlite:///"))
        path.parent.mkdir(parents=True, exist_ok=True)
        conn = sqlite3.connect(path, timeout=30, isolation_level=None, check_same_thread=False)
        conn.row_factory = sqlite3.Row
        conn.execute("PRAGMA journal_mode=WAL")
        conn.execute("PRAGMA synchronous=NORMAL")  # WAL + NORMAL: durable across process crashes
        conn.execute("PRAGMA busy_timeout=30000")
        return conn

    @property
    def conn(self) -> Any:
        conn = getattr(self._local, "conn", None)
        if conn is None:
            conn = self._local.conn = self._connect()
        return conn

    def sql(self, text: str) -> str:
        if self.postgres:
            text = text.replace("?", "%s")
            text = text.replace("INTEGER PRIMARY KEY AUTOINCREMENT", "BIGSERIAL PRIMARY KEY")
            text = text.replace(" REAL", " DOUBLE PRECISION")  # PostgreSQL's REAL has 4 bytes: not a time
        return text

    @contextlib.contextmanager
    def transaction(self) -> Iterator[Any]:
        """A cursor inside one transaction (``BEGIN IMMEDIATE`` on SQLite: writers queue, never deadlock)."""
        conn = self.conn
        if self.postgres:
            with conn.transaction(), conn.cursor(row_factory=_pg_rows()) as cur:
                yield _Cursor(cur, self)
            return
        conn.execute("BEGIN IMMEDIATE")
        try:
            yield _Cursor(conn.cursor(), self)
        except BaseException:
            conn.execute("ROLLBACK")
            raise
        conn.execute("COMMIT")

    def query(self, text: str, params: tuple = ()) -> list[dict]:
        if self.postgres:
            with self.transaction() as cur:
                return cur.execute(text, params).fetchall()
        return [dict(r) for r in self.conn.execute(text, _plain(params)).fetchall()]

    def close(self) -> None:
        conn = getattr(self._local, "conn", None)
        if conn is not None:
            conn.close()
            self._local.conn = None


def _plain(params: tuple) -> tuple:
    """Enum members (a :class:`Status`) as their plain values: drivers adapt str subclasses unevenly."""
    return tuple(p.value if isinstance(p, StrEnum) else p for p in params)


def _pg_rows() -> Any:
    from psycopg.rows import dict_row

    return dict_row


class _Cursor:
    def __init__(self, cur: Any, db: Database):
        self.cur, self.db = cur, db

    def execute(self, text: str, params: tuple = ()) -> _Cursor:
        self.cur.execute(self.db.sql(text), _plain(params))
        return self

    def fetchall(self) -> list[dict]:
        return [dict(r) for r in self.cur.fetchall()]

    def fetchone(self) -> dict | None:
        row = self.cur.fetchone()
        return dict(row) if row is not None else None

    @property
    def rowcount(self) -> int:
        return self.cur.rowcount


@dataclass(frozen=True, slots=True)
class JobError:
    """Why a job failed: a stable code, a message, and where in the dataset when it was the input."""

    code: str
    message: str
    field: str | None = None
    file: str | None = None


@dataclass(frozen=True, slots=True)
class Job:
    """One job as the store holds it (a snapshot: read it again to see later changes)."""

    id: str
    owner: str | None  #: the token digest that created it (None: auth off)
    status: Status
    stage: str | None  #: the stage running or last run
    stage_progress: float  #: 0..1 within the stage
    progress: float  #: 0..1 over the whole job; never goes down
    eta_s: float | None
    options: dict[str, Any]
    input: dict[str, Any] | None  #: the validated input's summary (None until committed)
    timings: dict[str, float]  #: seconds per finished stage
    error: JobError | None
    attempts: int  #: times a process started it (resumes count)
    crashes: int  #: times its process died without finishing it (the retry limit counts these)
    cancel_requested: bool
    from_stage: str | None  #: redo this stage and later ones on the next run (None: resume)
    worker: str | None  #: who holds its lease while running
    heartbeat: float | None
    created: float
    updated: float
    queued_at: float | None
    started: float | None
    finished: float | None
    dispatched: float | None  #: when last handed to the distributed queue
    result: dict[str, Any] | None  #: headline metrics once the metrics stage ran (None before)

    @classmethod
    def from_row(cls, row: dict) -> Job:
        error = None
        if row["error_code"]:
            error = JobError(
                row["error_code"], row["error_message"] or "", row["error_field"], row["error_file"]
            )
        parsed = {
            "status": Status(row["status"]),
            "options": json.loads(row["options"]),
            "input": json.loads(row["input"]) if row["input"] else None,
            "result": json.loads(row["result"]) if row["result"] else None,
            "timings": json.loads(row["timings"]),
            "error": error,
            "cancel_requested": bool(row["cancel_requested"]),
        }
        # every other field is its column as stored
        return cls(**{f.name: parsed[f.name] if f.name in parsed else row[f.name] for f in fields(cls)})

    @property
    def terminal(self) -> bool:
        return self.status in TERMINAL


def _jobs(rows: list[dict]) -> list[Job]:
    return [Job.from_row(r) for r in rows]


class JobStore:
    """Jobs, their files and their log lines. Every method is one transaction."""

    def __init__(self, url: str):
        self.db = Database(url)

    def migrate(self) -> int:
        """Bring the schema up to date; returns the schema version."""
        db = self.db
        with db.transaction() as cur:
            cur.execute("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL)")
            row = cur.execute("SELECT version FROM schema_version").fetchone()
            version = row["version"] if row else 0
            for step in MIGRATIONS[version:]:
                for statement in filter(str.strip, step.split(";")):
                    cur.execute(statement)
            if row is None:
                cur.execute("INSERT INTO schema_version (version) VALUES (?)", (len(MIGRATIONS),))
            else:
                cur.execute("UPDATE schema_version SET version = ?", (len(MIGRATIONS),))
        return len(MIGRATIONS)

    # --- jobs ---------------------------------------------------------------------------------------

    def create(self, options: dict, owner: str | None) -> Job:
        now = time.time()
        job_id = uuid.uuid4().hex
        with self.db.transaction() as cur:
            cur.execute(
                "INSERT INTO jobs (id, owner, status, options, created, updated) VALUES (?, ?, ?, ?, ?, ?)",
                (job_id, owner, Status.UPLOADING, json.dumps(options), now, now),
            )
        job = self.get(job_id)
        assert job is not None
        return job

    def get(self, job_id: str) -> Job | None:
        rows = self.db.query("SELECT * FROM jobs WHERE id = ?", (job_id,))
        return Job.from_row(rows[0]) if rows else None

    def list_jobs(
        self, owner: str | None = None, status: str | None = None, limit: int = 50, offset: int = 0
    ) -> tuple[list[Job], int]:
        where, params = [], []
        if owner is not None:
            where.append("owner = ?")
            params.append(owner)
        if status is not None:
            where.append("status = ?")
            params.append(status)
        clause = f"WHERE {' AND '.join(where)}" if where else ""
        total = self.db.query(f"SELECT COUNT(*) AS n FROM jobs {clause}", tuple(params))[0]["n"]
        rows = self.db.query(
            f"SELECT * FROM jobs {clause} ORDER BY created DESC, id LIMIT ? OFFSET ?",
            (*params, limit, offset),
        )
        return _jobs(rows), int(total)

    def updated_since(self, since: float, owner: str | None = None, limit: int = 200) -> list[Job]:
        """Jobs changed after ``since`` (unix time), oldest change first: what a live list follows."""
        where = "updated > ?"
        params: list[Any] = [since]
        if owner is not None:
            where += " AND owner = ?"
            params.append(owner)
        rows = self.db.query(f"SELECT * FROM jobs WHERE {where} ORDER BY updated LIMIT ?", (*params, limit))
        return _jobs(rows)

    def set_result(self, job_id: str, result: dict[str, Any] | None) -> None:
        with self.db.transaction() as cur:
            cur.execute(
                "UPDATE jobs SET result = ?, updated = ? WHERE id = ?",
                (None if result is None else json.dumps(result), time.time(), job_id),
            )

    def count(self, *statuses: str) -> int:
        marks = ", ".join("?" for _ in statuses)
        return int(
            self.db.query(f"SELECT COUNT(*) AS n FROM jobs WHERE status IN ({marks})", statuses)[0]["n"]
        )

    def ahead(self, job_id: str) -> int:
        """Queued jobs that will be claimed before this one."""
        rows = self.db.query(
            "SELECT COUNT(*) AS n FROM jobs WHERE status = 'queued'"
            " AND queued_at < (SELECT queued_at FROM jobs WHERE id = ?)",
            (job_id,),
        )
        return int(rows[0]["n"])

    def queue(self, job_id: str, summary: dict | None = None, from_stage: str | None = None) -> bool:
        """uploading/finished -> queued (commit, restart); False if the job is not in such a state."""
        now = time.time()
        with self.db.transaction() as cur:
            sets = "status = 'queued', queued_at = ?, updated = ?, cancel_requested = 0, from_stage = ?"
            sets += ", error_code = NULL, error_message = NULL, error_field = NULL, error_file = NULL"
            sets += ", finished = NULL, eta_s = NULL, dispatched = NULL"
            params: tuple = (now, now, from_stage)
            if summary is not None:
                sets += ", input = ?"
                params += (json.dumps(summary),)
            if from_stage is not None:
                sets += ", progress = 0, stage = NULL, stage_progress = 0"
            cur.execute(
                f"UPDATE jobs SET {sets} WHERE id = ? AND status IN ('uploading', {_quoted(TERMINAL)})",
                (*params, job_id),
            )
            return cur.rowcount == 1

    def claim(self, worker: str, job_id: str | None = None) -> Job | None:
        """Atomically take the oldest queued job (or ``job_id`` if it is queued) and mark it running."""
        now = time.time()
        pick = "SELECT id FROM jobs WHERE status = 'queued'"
        params: tuple = ()
        if job_id is not None:
            pick += " AND id = ?"
            params = (job_id,)
        pick += " ORDER BY queued_at, id LIMIT 1"
        if self.db.postgres:
            pick += " FOR UPDATE SKIP LOCKED"
        with self.db.transaction() as cur:
            row = cur.execute(
                f"UPDATE jobs SET status = 'running', worker = ?, heartbeat = ?, updated = ?,"
                f" started = COALESCE(started, ?), attempts = attempts + 1"
                f" WHERE id = ({pick}) AND status = 'queued' RETURNING id",
                (worker, now, now, now, *params),
            ).fetchone()
        return self.get(row["id"]) if row else None

    def progress(
        self, job_id: str, stage: str, stage_progress: float, eta_s: float | None = None
    ) -> bool | None:
        """Record progress within a stage; overall progress is derived and never goes down. Returns
        whether a cancel was requested (None: the job is gone)."""
        fraction = min(max(stage_progress, 0.0), 1.0)
        done = sum(STAGE_WEIGHTS[s] for s in STAGES[: STAGES.index(stage)]) if stage in STAGE_WEIGHTS else 0
        overall = min(done + STAGE_WEIGHTS.get(stage, 0) * fraction, 1.0)
        now = time.time()
        with self.db.transaction() as cur:
            row = cur.execute(
                "UPDATE jobs SET stage = ?, stage_progress = ?, eta_s = ?, updated = ?, heartbeat = ?,"
                " progress = CASE WHEN progress > ? THEN progress ELSE ? END"
                " WHERE id = ? RETURNING cancel_requested",
                (stage, fraction, eta_s, now, now, overall, overall, job_id),
            ).fetchone()
        return None if row is None else bool(row["cancel_requested"])

    def beat(self, job_id: str, worker: str | None = None) -> bool | None:
        """A running job's heartbeat; returns whether a cancel was requested, or None when the job is no
        longer running under ``worker`` (its lease was taken away: the process must stop)."""
        now = time.time()
        where = "id = ? AND status = 'running'"
        params: tuple = (now, job_id)
        if worker is not None:
            where += " AND worker = ?"
            params += (worker,)
        with self.db.transaction() as cur:
            row = cur.execute(
                f"UPDATE jobs SET heartbeat = ? WHERE {where} RETURNING cancel_requested", params
            ).fetchone()
        return None if row is None else bool(row["cancel_requested"])

    def stage_done(self, job_id: str, stage: str, seconds: float) -> None:
        with self.db.transaction() as cur:
            row = cur.execute("SELECT timings FROM jobs WHERE id = ?", (job_id,)).fetchone()
            if row is None:
                return
            timings = {**json.loads(row["timings"]), stage: round(seconds, 2)}
            cur.execute("UPDATE jobs SET timings = ? WHERE id = ?", (json.dumps(timings), job_id))
        self.progress(job_id, stage, 1.0)

    def finish(self, job_id: str, status: Status, error: JobError | None = None) -> None:
        """running -> succeeded, failed or canceled (and queued -> canceled)."""
        assert status in TERMINAL
        now = time.time()
        extra = (
            ", progress = 1, stage_progress = 1, eta_s = 0"
            if status == Status.SUCCEEDED
            else ", eta_s = NULL"
        )
        with self.db.transaction() as cur:
            cur.execute(
                f"UPDATE jobs SET status = ?, finished = ?, updated = ?, worker = NULL, error_code = ?,"
                f" error_message = ?, error_field = ?, error_file = ?{extra}"
                f" WHERE id = ? AND status IN ('queued', 'running')",
                (
                    status,
                    now,
                    now,
                    error and error.code,
                    error and error.message,
                    error and error.field,
                    error and error.file,
                    job_id,
                ),
            )

    def request_cancel(self, job_id: str) -> str | None:
        """Cancel: a queued or uploading job ends now; a running one is asked to stop. Returns the status."""
        now = time.time()
        with self.db.transaction() as cur:
            row = cur.execute("SELECT status FROM jobs WHERE id = ?", (job_id,)).fetchone()
            if row is None:
                return None
            if row["status"] in (Status.QUEUED, Status.UPLOADING):
                cur.execute(
                    "UPDATE jobs SET status = 'canceled', finished = ?, updated = ?, eta_s = NULL"
                    " WHERE id = ?",
                    (now, now, job_id),
                )
                return Status.CANCELED
            if row["status"] == Status.RUNNING:
                cur.execute("UPDATE jobs SET cancel_requested = 1, updated = ? WHERE id = ?", (now, job_id))
            return str(row["status"])

    def crashed(self, job_id: str) -> None:
        """Count a death of the job's process that is not followed by a retry."""
        with self.db.transaction() as cur:
            cur.execute("UPDATE jobs SET crashes = crashes + 1 WHERE id = ?", (job_id,))

    def requeue(self, job_id: str, crashed: bool = False) -> None:
        """running -> queued: its process was lost (``crashed``: it died; otherwise the server stopped
        or restarted under it); it resumes from its last finished stage."""
        now = time.time()
        with self.db.transaction() as cur:
            cur.execute(
                "UPDATE jobs SET status = 'queued', worker = NULL, updated = ?, eta_s = NULL,"
                " dispatched = NULL, crashes = crashes + ? WHERE id = ? AND status = 'running'",
                (now, int(crashed), job_id),
            )

    def running(self, worker: str | None = None) -> list[Job]:
        if worker is None:
            rows = self.db.query("SELECT * FROM jobs WHERE status = 'running'")
        else:
            rows = self.db.query("SELECT * FROM jobs WHERE status = 'running' AND worker = ?", (worker,))
        return _jobs(rows)

    def undispatched(self, sent_before: float | None = None) -> list[Job]:
        """Queued jobs not yet handed to the distributed queue, or handed before ``sent_before`` (their
        message may be lost: a broker restarted without persistence), oldest first."""
        where = "dispatched IS NULL" if sent_before is None else "(dispatched IS NULL OR dispatched < ?)"
        params = () if sent_before is None else (sent_before,)
        rows = self.db.query(
            f"SELECT * FROM jobs WHERE status = 'queued' AND {where} ORDER BY queued_at", params
        )
        return _jobs(rows)

    def mark_dispatched(self, job_id: str) -> None:
        with self.db.transaction() as cur:
            cur.execute("UPDATE jobs SET dispatched = ? WHERE id = ?", (time.time(), job_id))

    def stale(self, heartbeat_before: float) -> list[Job]:
        """Running jobs whose process stopped beating: their worker was lost."""
        rows = self.db.query(
            "SELECT * FROM jobs WHERE status = 'running' AND heartbeat < ?", (heartbeat_before,)
        )
        return _jobs(rows)

    def clear_from_stage(self, job_id: str) -> None:
        with self.db.transaction() as cur:
            # a restart redoes the metrics stage at least: its result is not the job's any more
            cur.execute("UPDATE jobs SET from_stage = NULL, result = NULL WHERE id = ?", (job_id,))

    def delete(self, job_id: str) -> None:
        with self.db.transaction() as cur:
            for table, key in (("logs", "job_id"), ("files", "job_id"), ("jobs", "id")):
                cur.execute(f"DELETE FROM {table} WHERE {key} = ?", (job_id,))

    def expired(self, finished_before: float, uploading_before: float) -> list[str]:
        rows = self.db.query(
            f"SELECT id FROM jobs WHERE (status IN ({_quoted(TERMINAL)}) AND finished < ?)"
            " OR (status = 'uploading' AND updated < ?)",
            (finished_before, uploading_before),
        )
        return [r["id"] for r in rows]

    # --- files and logs -----------------------------------------------------------------------------

    def put_file(self, job_id: str, name: str, size: int, sha256: str) -> None:
        with self.db.transaction() as cur:
            cur.execute("DELETE FROM files WHERE job_id = ? AND name = ?", (job_id, name))
            cur.execute(
                "INSERT INTO files (job_id, name, size, sha256) VALUES (?, ?, ?, ?)",
                (job_id, name, size, sha256),
            )
            cur.execute("UPDATE jobs SET updated = ? WHERE id = ?", (time.time(), job_id))

    def reserve_file(self, job_id: str, name: str, size: int, sha256: str, limit: int) -> bool:
        """Record a file only if the job's files, this one replacing any of its name, stay within
        ``limit`` bytes; False (and nothing recorded) otherwise. One transaction with the job's row
        locked, so parallel uploads (from any API process) cannot overrun the budget together."""
        with self.db.transaction() as cur:
            if self.db.postgres:  # SQLite's BEGIN IMMEDIATE already serialises writers
                cur.execute("SELECT id FROM jobs WHERE id = ? FOR UPDATE", (job_id,))
            row = cur.execute(
                "SELECT COALESCE(SUM(size), 0) AS n FROM files WHERE job_id = ? AND name <> ?", (job_id, name)
            ).fetchone()
            if int(row["n"] if row else 0) + size > limit:
                return False
            cur.execute("DELETE FROM files WHERE job_id = ? AND name = ?", (job_id, name))
            cur.execute(
                "INSERT INTO files (job_id, name, size, sha256) VALUES (?, ?, ?, ?)",
                (job_id, name, size, sha256),
            )
            cur.execute("UPDATE jobs SET updated = ? WHERE id = ?", (time.time(), job_id))
        return True

    def files(self, job_id: str) -> list[dict]:
        return self.db.query("SELECT name, size, sha256 FROM files WHERE job_id = ? ORDER BY name", (job_id,))

    def upload_bytes(self, job_id: str) -> int:
        rows = self.db.query("SELECT COALESCE(SUM(size), 0) AS n FROM files WHERE job_id = ?", (job_id,))
        return int(rows[0]["n"])

    def log(self, job_id: str, line: str) -> None:
        with self.db.transaction() as cur:
            cur.execute("INSERT INTO logs (job_id, time, line) VALUES (?, ?, ?)", (job_id, time.time(), line))

    def logs(self, job_id: str, since: int = 0, limit: int = 1000) -> list[dict]:
        return self.db.query(
            "SELECT id, time, line FROM logs WHERE job_id = ? AND id > ? ORDER BY id LIMIT ?",
            (job_id, since, limit),
        )


def _quoted(values: tuple[str, ...]) -> str:
    return ", ".join(f"'{v}'" for v in values)
