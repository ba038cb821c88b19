"""The Optuna plumbing of the project's searches (:mod:`learning.tune`, :mod:`learning.calibrate`).

- **Storage URLs** are checked before anything runs (:func:`storage_url`): a plain path is an
  SQLite file; a URL must name a database SQLAlchemy knows (``sqlite``, ``postgresql``,
  ``mysql``) whose driver is installed, and an SQLite file must be one (or not exist yet).
  Anything else is one error naming the option, the value and what is allowed.
- **Storage** (:func:`open_storage`): Optuna's RDB storage with trial heartbeats every
  :data:`HEARTBEAT` seconds; a trial silent for :data:`GRACE` seconds is stale and failed,
  and Optuna's retry callback enqueues it once more.
- **Resume** (:func:`check_settings`): a study records the settings it was made with; loading
  it with other settings is refused, naming every key that differs.
- **Stale trials of dead processes** (:func:`fail_dead_trials`): every trial records the
  process that runs it; on resume a ``RUNNING`` trial whose process on this machine is gone is
  failed at once (and retried), without waiting for its heartbeat to go stale; trials of other
  machines are failed by the heartbeat.
- **Exact trial counts** (:func:`optimize`): several processes (or machines) working on one
  study finish exactly the number of trials asked. A trial claims its place when it starts:
  Optuna numbers trials in the order the storage creates them, and a trial with ``target`` or
  more live trials (waiting, running or finished) numbered before it is not run (it is failed
  as surplus, with a note). Its process then waits for the other processes' trials that hold
  the places (failing those whose process died, and running their retries), so that it
  returns with the study complete, as the others do.
- **Workers** (:func:`run_workers`): the processes of one search run on the project's pool
  (:mod:`mrta_env.workers`: ``spawn``, and workers die with the main process, even by SIGKILL),
  while the main process reports progress.
"""

from __future__ import annotations

import contextlib
import os
import socket
import threading
import time
import warnings
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from mrta_env.config_errors import shown

__all__ = [
    "HEARTBEAT",
    "GRACE",
    "SQLITE_HEADER",
    "StudyError",
    "storage_url",
    "open_storage",
    "load_study",
    "check_settings",
    "fail_dead_trials",
    "finished",
    "optimize",
    "run_workers",
]

#: seconds between trial heartbeats
HEARTBEAT = 10
#: a running trial silent for this long is stale (its process died); generous, because on a
#: loaded machine a live trial's heartbeat can be late by tens of seconds (the trials of this
#: machine's dead processes are failed at once anyway, by their process id)
GRACE = 12 * HEARTBEAT
#: the first bytes of every SQLite database file
SQLITE_HEADER = b"SQLite format 3\x00"
#: tries at opening a new database whose tables another process is creating
SCHEMA_ATTEMPTS = 5
#: the database back ends Optuna's RDB storage supports
BACKENDS = ("sqlite", "postgresql", "mysql")
_ALLOWED = (
    "allowed: a file path (an SQLite file), sqlite:///FILE, or a postgresql:// or mysql:// URL "
    "with its driver installed"
)
#: trial states that count as finished
FINISHED = ("COMPLETE", "PRUNED")
#: trial states that hold a place in the study (see :func:`optimize`)
LIVE = ("COMPLETE", "PRUNED", "RUNNING", "WAITING")
#: the user attribute in which a trial records the process running it
PROCESS_ATTR = "process"


class StudyError(ValueError):
    """A search was refused: a bad storage, a study made with other settings, ..."""


def storage_url(
    storage: str | os.PathLike, flag: str = "storage", error: type[Exception] = StudyError
) -> str:
    """The Optuna storage URL of ``storage``, checked: a plain path (no ``://``) is an SQLite
    file (absolute in the URL). Raises ``error`` naming ``flag`` and the value for an
    unsupported scheme, a missing driver, a folder or a file that is not an SQLite database."""
    s = os.fspath(storage)
    try:
        return _checked_url(s, flag)
    except StudyError as exc:
        raise error(str(exc)) from None


def _checked_url(s: str, flag: str) -> str:
    if "://" not in s:
        if not s.strip():
            _refuse(flag, s, "an empty path")
        url = f"sqlite:///{Path(s).resolve()}"
    else:
        url = s
    from sqlalchemy.engine import make_url
    from sqlalchemy.exc import ArgumentError, NoSuchModuleError

    try:
        parsed = make_url(url)
    except (ArgumentError, ValueError) as exc:
        _refuse(flag, s, f"not a database URL ({exc})")
    backend = parsed.get_backend_name()
    if backend not in BACKENDS:
        _refuse(flag, s, f"unsupported database scheme {parsed.drivername!r}")
    try:
        dialect = parsed.get_dialect()
    except NoSuchModuleError:
        _refuse(flag, s, f"unknown database driver {parsed.drivername!r}")
    try:
        dialect.import_dbapi()
    except ImportError as exc:
        _refuse(flag, s, f"the driver of {parsed.drivername!r} is not installed ({exc})")
    if backend == "sqlite":
        _check_sqlite_file(parsed.database, flag, s)
    return url


def _check_sqlite_file(database: str | None, flag: str, value: str) -> None:
    if not database or database == ":memory:" or database.startswith("file:"):
        return
    path = Path(database)
    if path.is_dir():
        _refuse(flag, value, f"{path} is a folder, not a database file")
    if path.exists():
        if not path.is_file():
            _refuse(flag, value, f"{path} is not a regular file")
        try:
            with open(path, "rb") as f:
                head = f.read(len(SQLITE_HEADER))
        except OSError as exc:
            _refuse(flag, value, f"{path} cannot be read ({exc.strerror or exc})")
        if head and head != SQLITE_HEADER:
            _refuse(flag, value, f"{path} is not an SQLite database")
        return
    for parent in path.parents:  # the first folder that exists must be a folder
        if parent.exists():
            if not parent.is_dir():
                _refuse(flag, value, f"{parent} is not a folder")
            return


def _refuse(flag: str, value: str, why: str) -> None:
    text = repr(value) if len(value) <= 500 else shown(value)  # a path is shown whole
    raise StudyError(f"{flag} {text}: {why}; {_ALLOWED}")


def open_storage(url: str) -> Any:
    """Optuna's RDB storage at ``url`` (checked by :func:`storage_url`), with heartbeats and
    one retry of a stale trial; an SQLite file's folder is created, its lock waited for."""
    import optuna

    kwargs: dict[str, Any] = {}
    if url.startswith("sqlite"):
        kwargs["engine_kwargs"] = {"connect_args": {"timeout": 60}}
        path = url.split(":///", 1)[-1]
        if path and path != ":memory:":
            Path(path).parent.mkdir(parents=True, exist_ok=True)
    from sqlalchemy.exc import IntegrityError, OperationalError

    for attempt in range(SCHEMA_ATTEMPTS):
        try:
            with warnings.catch_warnings():  # heartbeats are marked experimental in Optuna
                warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
                return optuna.storages.RDBStorage(
                    url,
                    heartbeat_interval=HEARTBEAT,
                    grace_period=GRACE,
                    heartbeat_stale_trial_callback=(
                        optuna.storages.RetryHeartbeatStaleTrialCallback(max_retry=1)
                    ),
                    **kwargs,
                )
        except (OperationalError, IntegrityError) as exc:
            # two processes creating the tables of a new database at once: the later one
            # finds them (or their version row) made, and opens the storage again
            racing = isinstance(exc, IntegrityError) or "already exists" in str(exc)
            if not racing or attempt + 1 == SCHEMA_ATTEMPTS:
                raise
            time.sleep(0.2 * (attempt + 1))
    raise AssertionError("unreachable")


def load_study(name: str, url: str | None, minimize: bool, sampler: Any, pruner: Any = None):
    """Create or load study ``name`` at ``url`` (:func:`open_storage`; ``None``: in memory)."""
    import optuna

    return optuna.create_study(
        study_name=name,
        storage=None if url is None else open_storage(url),
        direction="minimize" if minimize else "maximize",
        sampler=sampler,
        pruner=pruner,
        load_if_exists=url is not None,
    )


def check_settings(
    study: Any,
    settings: Mapping[str, Any],
    where: str,
    error: type[Exception] = StudyError,
    hint: str = "study name",
) -> bool:
    """Record ``settings`` in a new study, or refuse (``error``) a study made with other
    settings, naming each key that differs; ``where`` names the study and its storage,
    ``hint`` how to name another one. Returns whether the study is new (it holds no trial
    yet)."""
    attrs = dict(settings)
    stored = study.user_attrs.get("settings")
    if stored is None:
        study.set_user_attr("settings", attrs)
        return not study.get_trials(deepcopy=False)
    if stored != attrs:
        keys = list(dict.fromkeys([*attrs, *stored]))
        diff = [
            f"{k}: stored {stored.get(k)!r}, given {attrs.get(k)!r}"
            for k in keys
            if stored.get(k) != attrs.get(k)
        ]
        raise error(
            f"{where} was made with other settings ({'; '.join(diff)}); "
            f"use another {hint} or the same settings"
        )
    return False


def _states(names: Sequence[str]) -> tuple:
    import optuna

    return tuple(getattr(optuna.trial.TrialState, s) for s in names)


def finished(study: Any) -> int:
    """The study's finished (complete or pruned) trials."""
    return len(study.get_trials(deepcopy=False, states=_states(FINISHED)))


def _machine() -> str:
    """This machine and boot: a process id means something only there."""
    boot = ""
    with contextlib.suppress(OSError):
        boot = Path("/proc/sys/kernel/random/boot_id").read_text().strip()
    return f"{socket.gethostname()}/{boot}"


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return False  # this process runs no trial yet when it resumes
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True  # someone else's process: alive
    return True


def fail_dead_trials(study: Any) -> list[int]:
    """Fail the ``RUNNING`` trials whose process is gone: on this machine at once (the process
    each trial recorded no longer exists), elsewhere once their heartbeat is stale (Optuna's
    ``fail_stale_trials``); each is retried once (the storage's callback). Returns the numbers
    of the trials failed here."""
    import optuna
    from optuna.exceptions import UpdateFinishedTrialError

    storage = study._storage
    here = _machine()
    failed = []
    for t in study.get_trials(deepcopy=False, states=_states(("RUNNING",))):
        owner = t.user_attrs.get(PROCESS_ATTR)
        if not isinstance(owner, dict) or owner.get("machine") != here:
            continue
        if _alive(int(owner.get("pid", -1))):
            continue
        try:
            if storage.set_trial_state_values(t._trial_id, state=optuna.trial.TrialState.FAIL):
                failed.append(t)
        except UpdateFinishedTrialError:  # another process failed it first
            continue
    callback = getattr(storage, "get_heartbeat_stale_trial_callback", lambda: None)()
    if callback is not None:
        for t in failed:
            callback(study, storage.get_trial(t._trial_id))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        optuna.storages.fail_stale_trials(study)
    return [t.number for t in failed]


class _Surplus(Exception):
    """The study already holds its trials: this one is not run."""


def _places_before(study: Any, number: int) -> int:
    """Live trials (waiting, running, finished) numbered before trial ``number``."""
    live = study.get_trials(deepcopy=False, states=_states(LIVE))
    return sum(t.number < number for t in live)


def optimize(
    study: Any,
    objective: Callable[[Any], float],
    target: int,
    callbacks: Sequence[Callable] = (),
    catch: tuple[type[Exception], ...] = (),
    progress_bar: bool = False,
    poll: float = 1.0,
) -> None:
    """Run trials of ``objective`` until the study holds ``target`` finished ones, exactly,
    also with other processes working on the same study (see the module docstring). Each trial
    records its process (:func:`fail_dead_trials` reads it). ``catch``: exceptions that fail a
    trial and go on (the trial is spent, as in Optuna); ``progress_bar``: Optuna's own.

    When the study's places are all taken while trials of other processes still run, it waits
    for them (checking every ``poll`` seconds, failing those whose process died), so that it
    returns with the study's ``target`` trials finished, and claims the places of those that
    failed."""
    from optuna.study import MaxTrialsCallback

    process = {"machine": _machine(), "pid": os.getpid()}
    full = [False]

    def run(trial: Any) -> float:
        trial.set_user_attr(PROCESS_ATTR, process)
        before = _places_before(study, trial.number)
        if before >= target:
            full[0] = True
            trial.set_user_attr("surplus", f"the study already held {before} trials")
            study.stop()
            raise _Surplus(f"the study already holds {before} of {target} trials")
        return objective(trial)

    from optuna.exceptions import UpdateFinishedTrialError

    while (remaining := target - finished(study)) > 0:
        full[0] = False
        try:
            study.optimize(
                run,
                n_trials=remaining,
                callbacks=[MaxTrialsCallback(target, states=_states(FINISHED)), *callbacks],
                catch=(_Surplus, *catch),
                gc_after_trial=False,
                show_progress_bar=progress_bar,
            )
        except UpdateFinishedTrialError:
            # this process's trial was failed as stale by another while it still ran (its
            # heartbeat late on a loaded machine); the storage's callback has queued its retry,
            # so the search goes on and the count of finished trials stays exact
            continue
        if not full[0]:
            return  # the target reached, or this process's trials spent
        _wait_for_places(study, target, poll)


def _wait_for_places(study: Any, target: int, poll: float) -> None:
    """Wait until no trial among the study's first ``target`` live places is running (trials
    of other processes); those whose process died are failed meanwhile."""
    running = _states(("RUNNING",))[0]
    while True:
        fail_dead_trials(study)
        live = sorted(study.get_trials(deepcopy=False, states=_states(LIVE)), key=_number)
        if not any(t.state == running for t in live[:target]):
            return
        time.sleep(poll)


def _number(trial: Any) -> int:
    return trial.number


def run_workers(
    fn: Callable[..., Any],
    jobs: Sequence[tuple],
    poll: Callable[[], None] | None = None,
    period: float = 1.0,
) -> list[Any]:
    """``fn(*job)`` for every job, each in its own process of the project's pool
    (:func:`mrta_env.workers.run_all`), calling ``poll()`` every ``period`` seconds meanwhile
    (e.g. to show the study's progress) and once at the end. A worker that raises re-raises
    here; one that dies is a :class:`StudyError`. Give two jobs or more: the pool runs a
    single job in this process."""
    from concurrent.futures.process import BrokenProcessPool

    from mrta_env.workers import run_all

    done = threading.Event()

    def watch() -> None:
        while not done.wait(period):
            with contextlib.suppress(Exception):  # progress only: never stops the search
                poll()

    thread = None
    if poll is not None:
        thread = threading.Thread(target=watch, daemon=True, name="study-progress")
        thread.start()
    try:
        return run_all(fn, list(jobs), len(jobs))
    except BrokenProcessPool as exc:
        raise StudyError(f"a search worker process died ({exc})") from exc
    finally:
        done.set()
        if thread is not None:
            thread.join()
            with contextlib.suppress(Exception):
                poll()
