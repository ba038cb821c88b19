"""``mrta tune``: a tiny study writes a model file the auction reads; a study killed mid-way
resumes from its storage with the earlier trials kept and the killed one failed; train and
held-out seeds stay apart; a bad storage or sampler seed is refused before anything runs; two
tuners on one study finish exactly the trials asked."""

import os
import re
import signal
import subprocess
import sys

import numpy as np
import optuna
import pytest
import yaml
from typer.testing import CliRunner

import baselines
from baselines.interference_model import load_model
from baselines.rollout import run_episode
from learning.tune import (
    MODEL_FILE,
    RESULT_FILE,
    TuneError,
    _bin_distances,
    check_seeds,
    space,
    storage_url,
    tune,
)
from mrta.cli import app

#: a tiny deadline scenario: 4 robots, 2 objects, 1500 ticks
TINY = {"world.ticks": 1500, "robots.0.count": 4, "tasks.count": 2, "tasks.weight": 10}


def finished_trials(url: str, name: str) -> list[optuna.trial.FrozenTrial]:
    study = optuna.load_study(study_name=name, storage=url)
    states = (optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.PRUNED)
    return study.get_trials(states=states)


def test_tiny_study_writes_a_model_the_auction_reads(tmp_path):
    out = tmp_path / "tuned"
    result = tune(
        "guerrero_oliver", "bins", "deadline", TINY, train_seeds=[0, 1], heldout_seeds=[7, 8],
        trials=3, out=out, bins=2, pruner="none", progress=False,
    )  # fmt: skip
    assert result["trials_finished"] == 3
    model = load_model(out / MODEL_FILE)
    # the model holds the best trial's α, β, γ at the two bin distances
    url = storage_url(out / "study.db")
    best = optuna.load_study(study_name=result["study"], storage=url).best_trial
    assert best.number == result["trial"]
    assert model.polynomial.distances == _bin_distances(2)
    for i in range(2):
        a, b, g = model.polynomial.at(model.polynomial.distances[i])
        assert (a, b, g) == pytest.approx(
            (best.params[f"alpha_{i}"], best.params[f"beta_{i}"], best.params[f"gamma_{i}"])
        )
    assert model.source["tuned"]["train_seeds"] == [0, 1]
    # the result names the tuned policy, and the auction runs an episode with it
    written = yaml.safe_load((out / RESULT_FILE).read_text())
    assert written["spec"] == f"guerrero_oliver:interference=polynomial,model={out / MODEL_FILE}"
    assert written["heldout_seeds"] == [7, 8]
    assert set(written["heldout"]) == {"tuned", "default", "difference"}
    name, params = baselines.parse_policy_spec(written["spec"])
    policy = baselines.make(name, **params)
    assert policy.model == model
    # the written spec, played on the held-out seeds, gives the held-out figures of the result
    episodes = [run_episode("deadline", policy, s, overrides=TINY) for s in (7, 8)]
    tuned = written["heldout"]["tuned"]
    assert "tasks_finished" in tuned
    for metric in ("deadline_met_rate", "tasks_finished"):
        if metric in tuned:
            mean = np.mean([m[metric] for m in episodes])
            assert tuned[metric]["mean"] == pytest.approx(mean, nan_ok=True)
    # the first trial is the shipped model's values (the default is always tried)
    first = optuna.load_study(study_name=result["study"], storage=url).trials[0]
    assert first.params == pytest.approx(space("guerrero_oliver", "bins", 2).initial())


def test_train_and_heldout_seeds_must_be_disjoint(tmp_path):
    with pytest.raises(TuneError, match=r"overlap: \[2, 3\]"):
        check_seeds([0, 1, 2, 3], [2, 3, 4])
    with pytest.raises(TuneError, match="held-out seeds: empty"):
        check_seeds([0], [])
    with pytest.raises(TuneError, match="overlap"):
        tune("guerrero_oliver", scenario="deadline", overrides=TINY, train_seeds=[0, 1],
             heldout_seeds=[1], trials=1, out=tmp_path / "t", progress=False)  # fmt: skip
    assert not (tmp_path / "t").exists()  # refused before anything was written
    res = CliRunner().invoke(
        app, ["tune", "--train-seeds", "0-4", "--heldout-seeds", "4-6", "--out", str(tmp_path)]
    )
    assert res.exit_code == 2 and "overlap: [4]" in res.output


def test_other_baselines_have_spaces_and_bad_names_are_refused():
    for policy, params in (
        ("threshold_priority", {"threshold", "aggregation_wait"}),
        ("response_threshold", {"threshold", "steepness"}),
        ("bertsekas", {"eps"}),
    ):
        sp = space(policy)
        assert {p.name for p in sp.params} == params
        init = sp.initial()
        built = sp.build(init, None)
        baselines.make(policy, **built)  # the defaults are valid policy parameters
    with pytest.raises(TuneError, match="tunable: bertsekas, ccf, cfla, cts, edf, guerrero_oliver"):
        space("random")
    with pytest.raises(TuneError, match="no search space 'guerrero_oliver:cubic'"):
        space("guerrero_oliver", "cubic")


@pytest.mark.parametrize("solver", ["edf", "cfla", "ccf", "cts"])
def test_cfstp_solvers_have_an_eq2_and_a_model_space(solver, tmp_path):
    own = {"slack", "serve_late"} | ({"improved"} if solver == "cfla" else set())
    eq2 = space(solver)  # the first space: the coalition value of eq. 2
    assert eq2.name == "eq2" and {p.name for p in eq2.params} == own
    init = eq2.initial()  # the policy's defaults
    assert init["slack"] == 0.0 and init["serve_late"] is True
    assert init.get("improved", False) is False
    assert eq2.build(init, tmp_path) == init and dict(eq2.default_params) == {}
    baselines.make(solver, **eq2.build(init, tmp_path))
    model = space(solver, "model")
    names = {p.name for p in model.params}
    assert names == own | {f"{c}_{i}" for c in ("alpha", "beta", "gamma") for i in range(3)}
    built = model.build(model.initial(), tmp_path)
    assert built["value"] == "model" and built["interference"] == "polynomial"
    policy = baselines.make(solver, **built)  # reads the model file the space wrote
    a, b, g = policy.capacity.model.polynomial.at(_bin_distances(3)[1])
    assert (a, b, g) == pytest.approx(
        tuple(model.initial()[f"{c}_1"] for c in ("alpha", "beta", "gamma"))
    )
    assert dict(model.default_params) == {"value": "model"}


def test_a_cfstp_study_records_its_choices_and_model(tmp_path):
    out = tmp_path / "cfla"
    tune(
        "cfla", "model", "deadline", TINY, train_seeds=[0], heldout_seeds=[5], trials=2,
        out=out, pruner="none", progress=False,
    )  # fmt: skip
    written = yaml.safe_load((out / RESULT_FILE).read_text())
    assert isinstance(written["values"]["serve_late"], bool)
    assert isinstance(written["values"]["improved"], bool)
    from learning.tuned_file import read_tuned

    assert read_tuned(out / RESULT_FILE).values["serve_late"] is written["values"]["serve_late"]
    assert written["params"]["model"] == str(out / MODEL_FILE)
    name, params = baselines.parse_policy_spec(written["spec"])
    assert name == "cfla" and params["value"] == "model"
    policy = baselines.make(name, **params)
    episode = run_episode("deadline", policy, 5, overrides=TINY)
    assert episode["on_time"] == written["heldout"]["tuned"]["on_time"]["mean"]


def test_fixed_parameters_are_held_in_every_trial_and_in_the_default(tmp_path):
    sp = space("guerrero_oliver", "bins", 3, {"deadline_mode": "remaining"})
    built = sp.build(sp.initial(), tmp_path)
    assert built["deadline_mode"] == "remaining" and built["interference"] == "polynomial"
    assert dict(sp.default_params) == {"interference": "polynomial", "deadline_mode": "remaining"}
    baselines.make("guerrero_oliver", **built)
    with pytest.raises(TuneError, match="'speed' is not a parameter of guerrero_oliver; allowed:"):
        space("guerrero_oliver", fixed={"speed": 2})
    with pytest.raises(
        TuneError, match="'threshold' is what space response_threshold:main searches"
    ):
        space("response_threshold", fixed={"threshold": 2.0})
    with pytest.raises(TuneError, match="deadline_mode"):
        tune("guerrero_oliver", scenario="deadline", overrides=TINY, train_seeds=[0],
             heldout_seeds=[1], trials=1, out=tmp_path / "t", progress=False,
             fixed={"deadline_mode": "sometimes"})  # fmt: skip
    assert not (tmp_path / "t").exists()
    res = CliRunner().invoke(
        app, ["tune", "--param", "deadline_mode", "--out", str(tmp_path / "u")]
    )
    assert res.exit_code == 2 and "--param 'deadline_mode': expected KEY=VALUE" in res.output
    # the result records them: the tuned spec and the default compared with both carry them
    result = tune(
        "response_threshold", None, "deadline", TINY, train_seeds=[0], heldout_seeds=[5],
        trials=1, out=tmp_path / "rt", pruner="none", progress=False, fixed={"quit_prob": 0.01},
    )  # fmt: skip
    assert "quit_prob=0.01" in result["spec"]
    assert result["default_spec"] == "response_threshold:quit_prob=0.01"


def test_response_threshold_is_tuned_the_same_way(tmp_path):
    result = tune(
        "response_threshold", None, "deadline", TINY, train_seeds=[0], heldout_seeds=[5],
        trials=2, out=tmp_path, pruner="none", progress=False,
    )  # fmt: skip
    assert result["spec"].startswith("response_threshold:threshold=")
    name, params = baselines.parse_policy_spec(result["spec"])
    assert name == "response_threshold" and set(params) == {"threshold", "steepness"}
    assert not (tmp_path / MODEL_FILE).exists()


def test_a_study_made_with_other_settings_is_refused(tmp_path):
    kw = dict(scenario="deadline", heldout_seeds=[9], trials=1, out=tmp_path, progress=False)
    tune("response_threshold", overrides=TINY, train_seeds=[0], **kw)
    with pytest.raises(TuneError, match="train_seeds: stored \\[0\\], given \\[1\\]"):
        tune("response_threshold", overrides=TINY, train_seeds=[1], study=None, **kw)


#: the child of the SIGKILL test: ``tune`` with a hook, installed from outside learning.tune,
#: that SIGKILLs the process as it starts episode $KILL_AT (counted in this process): a kill
#: at a known point, in the middle of a trial, with no polling or timing
KILLED_CHILD = """
import os, signal, sys
import learning.tune as lt
import learning.tune.objective as objective

kill_at = int(os.environ["KILL_AT"])
run = objective.run_episode
started = 0

def run_or_die(job):
    global started
    started += 1
    if started == kill_at:
        os.kill(os.getpid(), signal.SIGKILL)
    return run(job)

objective.run_episode = run_or_die
tiny = {"world.ticks": 1500, "robots.0.count": 4, "tasks.count": 2, "tasks.weight": 10}
lt.tune("guerrero_oliver", "power", "deadline", tiny, train_seeds=[0, 1], heldout_seeds=[9],
        trials=int(sys.argv[2]), out=sys.argv[1], pruner="none", progress=False)
"""


def run_child(out, trials: int, kill_at: int) -> subprocess.CompletedProcess:
    env = {**os.environ, "KILL_AT": str(kill_at)}
    return subprocess.run(
        [sys.executable, "-c", KILLED_CHILD, str(out), str(trials)],
        env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=600,
    )  # fmt: skip


def test_a_killed_study_resumes_with_its_trials_kept(tmp_path):
    out = tmp_path / "study"
    url = storage_url(out / "study.db")
    name = "guerrero_oliver-power-deadline"
    # 2 seeds per trial: trials 0 and 1 play episodes 1-4; the kill comes as trial 2 starts
    # its second episode, after it reported its first seed
    proc = run_child(out, trials=5, kill_at=6)
    assert proc.returncode == -signal.SIGKILL, proc.stderr.decode()[-2000:]
    before = finished_trials(url, name)
    assert [t.number for t in before] == [0, 1]  # trial 2 died after its first seed
    study = optuna.load_study(study_name=name, storage=url)
    running = [t for t in study.trials if t.state == optuna.trial.TrialState.RUNNING]
    assert [t.number for t in running] == [2] and list(running[0].intermediate_values) == [0]
    before_params = {2: running[0].params}
    assert not (out / RESULT_FILE).exists()  # nothing half-written

    proc = run_child(out, trials=5, kill_at=10**9)  # resumed: runs to the end
    assert proc.returncode == 0, proc.stderr.decode()[-2000:]
    after = finished_trials(url, name)
    assert len(after) == 5
    kept = {t.number: (t.params, t.value) for t in after}
    for t in before:  # the trials finished before the kill are kept as they were
        assert kept[t.number] == (t.params, t.value)
    assert 2 not in kept  # the killed trial is not counted as finished
    # its process is gone: the resumed run failed it at once (no trial stays RUNNING) and
    # retried its parameters once
    study = optuna.load_study(study_name=name, storage=url)
    states = {t.number: t.state for t in study.trials}
    assert states[2] == optuna.trial.TrialState.FAIL
    assert optuna.trial.TrialState.RUNNING not in states.values()
    retried = [t for t in study.trials if t.system_attrs.get("failed_trial") == 2]
    assert len(retried) == 1 and retried[0].params == before_params[2]
    result = yaml.safe_load((out / RESULT_FILE).read_text())
    assert result["trials_finished"] == 5
    assert np.isfinite(result["train_value"])


def test_objectives():
    from learning.tune import Objective, default_objective

    m = {"deadline_met_rate": 0.5, "tasks_finished": 8.0, "lateness_le_-0.1": 3.0,
         "lateness_-0.1_0.0": 1.0, "on_time": 4.0, "distance_total": 10.0}  # fmt: skip
    assert default_objective("deadline") == Objective("deadline_met_rate", "tasks_finished")
    assert Objective("deadline_met_rate", "tasks_finished").value(m) == pytest.approx(0.5008)
    assert Objective("on_time").value(m) == 4.0  # the finished tasks that met the deadline
    nothing = {**m, "deadline_met_rate": float("nan"), "tasks_finished": 0.0}
    assert Objective("deadline_met_rate", "tasks_finished").value(nothing) == 0.0
    assert default_objective("dynamic_assignment") == Objective("distance_total", minimize=True)
    assert default_objective("priorities") == Objective("weight_delivered")


# --------------------------------------------------------------------------- Optuna plumbing


def _not_sqlite(tmp_path):
    bad = tmp_path / "notes.txt"
    bad.write_text("not a database\n")
    return str(bad)


@pytest.mark.parametrize(
    "make, why",
    [
        (lambda tmp: "foo://somewhere/study", "unsupported database scheme 'foo'"),
        (lambda tmp: "mysql+mysqldb://user@localhost/study", "driver of 'mysql+mysqldb' is not"),
        (_not_sqlite, "is not an SQLite database"),
        (lambda tmp: str(tmp), "is a folder, not a database file"),
        (lambda tmp: f"sqlite:///{tmp}", "is a folder, not a database file"),
        (lambda tmp: f"sqlite:///{_not_sqlite(tmp)}/study.db", "is not a folder"),
    ],
    ids=["scheme", "driver", "not-a-database", "folder", "sqlite-folder", "file-as-folder"],
)
def test_a_bad_storage_is_refused_up_front_naming_the_option(tmp_path, make, why):
    import importlib.util

    value = make(tmp_path)
    if "mysqldb" in value and importlib.util.find_spec("MySQLdb") is not None:
        pytest.skip("the MySQLdb driver is installed here")
    with pytest.raises(TuneError, match=re.escape(why)):
        storage_url(value)
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["tune", "--storage", value, "--out", str(out), "--no-progress"])
    assert res.exit_code == 2, res.output
    text = " ".join(res.output.split())
    assert f"--storage {value!r}: " in text and why in text and "allowed:" in text, text
    assert "Traceback" not in res.output
    assert not out.exists()  # nothing ran


def test_a_sampler_seed_out_of_range_is_refused():
    from learning.tune import check_sampler_seed

    assert check_sampler_seed(2**32 - 1) == 2**32 - 1
    with pytest.raises(TuneError, match=r"sampler_seed 4294967296: out of range; allowed"):
        check_sampler_seed(2**32)
    with pytest.raises(TuneError, match=r"sampler_seed 4294967295: .* 0 \.\. 4294967292"):
        check_sampler_seed(2**32 - 1, workers=4)  # worker 3 would sample with seed + 3
    with pytest.raises(TuneError, match="not an integer"):
        check_sampler_seed(True)
    for seed in ("-1", str(2**32), str(2**70)):
        res = CliRunner().invoke(app, ["tune", "--sampler-seed", seed, "--no-progress"])
        assert res.exit_code == 2, res.output
        assert f"--sampler-seed {seed}: out of range" in res.output, res.output


@pytest.mark.filterwarnings("ignore:Heartbeat of storage")  # the other tuners' trials: ask()
def test_a_trial_beyond_the_count_is_not_run(tmp_path):
    """Trials claim their places in the order the storage numbers them: with two trials of
    other processes running, a study of 2 runs nothing more (it waits for those two), a study
    of 3 one more."""
    import threading

    from learning import studies

    url = storage_url(tmp_path / "s.db")
    study = studies.load_study("s", url, False, optuna.samplers.RandomSampler(seed=0))
    others = [study.ask(), study.ask()]  # two other tuners' running trials
    ran = []

    def objective(trial):
        ran.append(trial.number)
        return trial.suggest_float("x", 0, 1)

    finish_others = threading.Timer(0.5, lambda: [study.tell(t, 0.5) for t in others])
    finish_others.start()
    studies.optimize(study, objective, target=2, poll=0.05)
    finish_others.join()
    assert ran == [] and studies.finished(study) == 2  # it returned once they had finished
    surplus = study.trials[2]
    assert surplus.state == optuna.trial.TrialState.FAIL and "surplus" in surplus.user_attrs
    studies.optimize(study, objective, target=3)
    assert ran == [3] and studies.finished(study) == 3
    studies.optimize(study, objective, target=3)  # already complete: nothing runs
    assert ran == [3]


@pytest.mark.filterwarnings("ignore:Heartbeat of storage")
def test_the_place_of_a_dead_process_trial_is_taken_over(tmp_path):
    """A trial held by a process that died is failed, and its retry is run in its place."""
    from learning import studies

    url = storage_url(tmp_path / "s.db")
    study = studies.load_study("s", url, False, optuna.samplers.RandomSampler(seed=0))
    gone = subprocess.Popen([sys.executable, "-c", "pass"])
    gone.wait()
    held = study.ask()
    held.suggest_float("x", 0, 1)
    held.set_user_attr(studies.PROCESS_ATTR, {"machine": studies._machine(), "pid": gone.pid})
    ran = []

    def objective(trial):
        ran.append(trial.number)
        return trial.suggest_float("x", 0, 1)

    studies.optimize(study, objective, target=1, poll=0.05)
    states = [t.state for t in study.trials]
    assert states[0] == optuna.trial.TrialState.FAIL  # the dead process's trial
    assert studies.finished(study) == 1 and len(ran) == 1
    retry = study.trials[ran[0]]
    assert retry.system_attrs.get("failed_trial") == 0 and retry.params == held.params


#: a tuner of the concurrency test: after its imports it waits for the other (a file each in
#: argv[4]), so the two work on the study at the same time
CONCURRENT_CHILD = """
import pathlib, sys, time
import learning.tune as lt
barrier = pathlib.Path(sys.argv[4])
(barrier / pathlib.Path(sys.argv[1]).name).touch()
deadline = time.monotonic() + 120
while len(list(barrier.iterdir())) < 2 and time.monotonic() < deadline:
    time.sleep(0.02)
tiny = {"world.ticks": 1000, "robots.0.count": 3, "tasks.count": 2, "tasks.weight": 4}
lt.tune("bertsekas", None, "deadline", tiny, train_seeds=[0], heldout_seeds=[9],
        trials=int(sys.argv[3]), storage=sys.argv[2], study="shared", out=sys.argv[1],
        pruner="none", progress=False)
"""


def test_concurrent_tuners_finish_exactly_the_trials_asked(tmp_path):
    """Two `tune` processes on one study (SQLite), each asked for 6 trials: the study holds
    exactly 6 finished trials, none left running."""
    url = storage_url(tmp_path / "shared.db")
    barrier = tmp_path / "ready"
    barrier.mkdir()
    procs = [
        subprocess.Popen(
            [
                sys.executable,
                "-c",
                CONCURRENT_CHILD,
                str(tmp_path / f"out{i}"),
                url,
                "6",
                str(barrier),
            ],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
        )  # fmt: skip
        for i in range(2)
    ]
    for p in procs:
        _, err = p.communicate(timeout=600)
        assert p.returncode == 0, err.decode()[-2000:]
    study = optuna.load_study(study_name="shared", storage=url)
    states = [t.state for t in study.trials]
    assert len(finished_trials(url, "shared")) == 6
    assert optuna.trial.TrialState.RUNNING not in states
    for i in range(2):
        result = yaml.safe_load((tmp_path / f"out{i}" / RESULT_FILE).read_text())
        assert result["trials_finished"] == 6


def test_workers_are_processes_of_the_projects_pool(tmp_path):
    """--workers 2: both workers are pool processes (mrta_env.workers), none is this one, and
    the study holds exactly the trials asked."""
    result = tune(
        "bertsekas", None, "deadline", TINY, train_seeds=[0], heldout_seeds=[9], trials=3,
        out=tmp_path, workers=2, pruner="none", progress=False,
    )  # fmt: skip
    assert result["trials_finished"] == 3
    url = storage_url(tmp_path / "study.db")
    pids = {t.user_attrs["process"]["pid"] for t in finished_trials(url, result["study"])}
    assert pids and os.getpid() not in pids
