"""Training across conditions (``mrta train --randomize``, :mod:`learning.randomize`): the draws
come from the episode seed alone and stay in range, a varying team is padded to the largest,
the SB3 adapter runs the task and bid modes on it, the ranges are recorded and a resume must
repeat them, bad input is one error naming the option, and a short set-network run across
deadlines and team sizes writes a model that ``learned`` plays at either end of the range."""

from __future__ import annotations

import pickle
import zlib

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

import baselines
from baselines.rollout import run_episode
from learning.modes import get_mode
from learning.randomize import (
    Randomization,
    RandomizedEnv,
    check_randomize,
    key_id,
    parse_randomize,
    randomized_env,
)
from learning.train import train
from learning.vec_env import make_vec_env
from mrta.cli import app
from mrta_env.config_errors import ConfigError
from mrta_env.streams import STREAMS

DEADLINE = {"rule": "integer", "low": 600, "high": 1500}
TEAM = {"rule": "integer", "low": 4, "high": 6}
BOTH = {"tasks.deadline": DEADLINE, "robots.0.count": TEAM}


def _env(mode="task", entries=BOTH, max_robots=6, scenario="deadline"):
    over = {"env.observation": "flat"} if mode == "task" else {}
    return randomized_env(mode, scenario, over, {}, entries, max_robots)


# --------------------------------------------------------------------------- the draws


def test_the_same_seed_draws_the_same_values_and_episodes_differ():
    a, b = _env(), _env()
    seq_a, seq_b = [], []
    for env, seq in ((a, seq_a), (b, seq_b)):
        env.reset(seed=11)
        seq.append((env.episode_seed, dict(env.episode_values)))
        for _ in range(5):  # the next episodes of the env's own generator
            env.reset()
            seq.append((env.episode_seed, dict(env.episode_values)))
    assert seq_a == seq_b
    assert len({s for s, _ in seq_a}) == 6
    assert len({v["tasks.deadline"] for _, v in seq_a}) > 1  # episodes draw their own values
    assert a.config.tasks.deadline == seq_a[-1][1]["tasks.deadline"]  # the episode is built so
    assert a.inner.n == seq_a[-1][1]["robots.0.count"]


def test_draws_stay_in_range_integers_for_integer_keys_uniform_otherwise():
    r = Randomization({**BOTH, "robots.0.speed": {"rule": "uniform", "low": 1.5, "high": 4.0},
                       "tasks.weight": {"rule": "choice", "values": [10, 20, 40]}})  # fmt: skip
    draws = [r.draw(s) for s in range(200)]
    dl = [d["tasks.deadline"] for d in draws]
    team = [d["robots.0.count"] for d in draws]
    speed = [d["robots.0.speed"] for d in draws]
    assert all(type(v) is int and 600 <= v <= 1500 for v in dl)
    assert set(team) == {4, 5, 6}  # both ends included
    assert all(type(v) is float and 1.5 <= v < 4.0 for v in speed)
    assert {d["tasks.weight"] for d in draws} == {10, 20, 40}
    assert len(set(dl)) > 100 and len(set(speed)) == 200


def test_the_draws_are_the_episode_seeds_randomize_stream_and_nothing_else():
    # the documented rule: SeedSequence(seed, spawn_key=(randomize, crc32(key)))
    assert key_id("tasks.deadline") == zlib.crc32(b"tasks.deadline")
    seed = 123456789
    rng = np.random.default_rng(np.random.SeedSequence(
        seed, spawn_key=(STREAMS["randomize"], zlib.crc32(b"tasks.deadline"))))  # fmt: skip
    want = int(rng.integers(600, 1500, endpoint=True))
    assert Randomization(BOTH).draw(seed)["tasks.deadline"] == want
    # another key, or the order of the keys, changes nothing of this key's draws
    alone = Randomization({"tasks.deadline": DEADLINE})
    reordered = Randomization({"robots.0.count": TEAM, "tasks.deadline": DEADLINE})
    for s in range(20):
        d = Randomization(BOTH).draw(s)["tasks.deadline"]
        assert alone.draw(s)["tasks.deadline"] == d == reordered.draw(s)["tasks.deadline"]


def test_the_draws_do_not_depend_on_what_the_policy_does():
    seqs = []
    for actions_seed in (0, 1):
        env, rng = _env(), np.random.default_rng(actions_seed)
        env.reset(seed=4)
        for _ in range(30):
            masks = env.action_masks()
            acts = {a: int(rng.choice(np.flatnonzero(masks[i])))
                    for i, a in enumerate(env.possible_agents)}  # fmt: skip
            env.step(acts)
        env.reset()
        seqs.append((env.episode_seed, env.episode_values))
    assert seqs[0] == seqs[1]


# --------------------------------------------------------------------------- padding


def test_a_smaller_team_is_padded_with_absent_robots():
    env = _env()
    for seed in range(40):  # the first episode of 4 robots
        obs, infos = env.reset(seed=seed)
        if env.inner.n == 4:
            break
    assert env.inner.n == 4 and env.possible_agents == [f"robot_{i}" for i in range(6)]
    assert sorted(obs) == sorted(env.possible_agents) == sorted(infos)
    for a in ("robot_4", "robot_5"):
        assert not obs[a].any() and infos[a]["padded"] is True
    assert infos["robot_0"]["padded"] is False
    masks = env.action_masks()
    assert masks.shape == (6, env.K + 2)
    assert masks[4:].tolist() == [[True] + [False] * (env.K + 1)] * 2  # keep only
    acts = {a: 0 for a in env.possible_agents}
    acts["robot_5"] = 3  # an absent robot's action is ignored
    obs, rew, term, trunc, infos = env.step(acts)
    assert rew["robot_4"] == rew["robot_5"] == 0.0 and set(rew) == set(env.possible_agents)
    assert not obs["robot_5"].any() and infos["robot_5"]["padded"]


@pytest.mark.parametrize("mode", ["task", "bid"])
def test_the_sb3_adapter_runs_both_modes_on_the_padded_env(mode):
    fn = pickle.loads(pickle.dumps(_factory(mode)))  # what the env workers receive
    venv = make_vec_env(fn, envs=1)
    try:
        venv.seed(3)
        obs = venv.reset()
        assert venv.num_envs == 6 and obs.shape[0] == 6
        rng = np.random.default_rng(0)
        for _ in range(5):
            if mode == "task":
                masks = venv.action_masks()
                acts = np.array([rng.choice(np.flatnonzero(m)) for m in masks])
            else:
                acts = rng.uniform(-1, 1, (6, venv.action_space.shape[0])).astype(np.float32)
            obs, rew, dones, infos = venv.step(acts)
            assert obs.shape[0] == 6 and rew.shape == (6,) and len(infos) == 6
        n = venv.get_attr("inner")[0].n
        assert [i["padded"] for i in infos] == [False] * n + [True] * (6 - n)
        assert np.all(rew[n:] == 0.0)
    finally:
        venv.close()


def _factory(mode):
    import functools

    over = {"env.observation": "flat"} if mode == "task" else {}
    return functools.partial(randomized_env, mode, "deadline", over, {}, BOTH, 6)


# --------------------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    "spec, net, words",
    [
        ({"tasks.bogus": "1:2"}, "set", "tasks.bogus = '1:2': the scenario refuses the key "
         "'tasks.bogus': unknown key; allowed keys:"),
        ({"robots.3.count": "1:2"}, "set", "'robots' is a list of 1; use an index 0..0"),
        ({"tasks.deadline": "1500:600"}, "set", "LOW 1500 > HIGH 600; LOW must be at most HIGH"),
        ({"tasks.deadline": "0:900"}, "set", "the scenario refuses 0: Input should be greater "
         "than 0"),
        ({"robots.0.count": "1:100000"}, "set", "the scenario refuses 100000"),
        ({"tasks.deadline": "600.5:900"}, "set", "an integer key: LOW and HIGH must be integers"),
        ({"tasks.deadline": "600:abc"}, "set", "must be integers (got 600 and 'abc')"),
        ({"robots.0.speed": "1:.nan"}, "set", "LOW and HIGH must be finite numbers"),
        ({"tasks.deadline": "600"}, "set", "expected LOW:HIGH (a range) or V1,V2,..."),
        ({"tasks.deadline": "600:900:1200"}, "set", "expected LOW:HIGH, e.g. 600:1500"),
        ({"tasks.deadline": "600,,900"}, "set", "no empty value"),
        ({"tasks.deadline": "600,-1"}, "set", "the scenario refuses -1"),
        ({"tasks.spawn.depot_distance": "1:2"}, "set", "a range needs a number key"),
        ({"tasks.count": "2:4"}, "set", "cannot vary per episode: at 2 the task env's "
         "observation or action space changes"),
        ({"env.nearby_robots": "0:2"}, "set", "cannot vary per episode"),
        ({"robots.0.count": "4:6"}, "mlp", "the team size varies (4 .. 6 robots) and an mlp "
         "model is tied to one team size; allowed with --net set"),
        ({"world.ticks": "100:200"}, "set", "also fixed by --set world.ticks=500"),
        ({"tasks.deadline": {"rule": "uniform", "low": 600, "high": 900}}, "set",
         "rule 'uniform' given; this key and range take 'integer'"),
        ({"tasks.deadline": {"rule": "gauss", "low": 600, "high": 900}}, "set",
         "rule 'gauss'; allowed: integer, uniform, choice"),
        ({"tasks.deadline": {"low": 600}}, "set", "a mapping needs low and high, or values"),
        ({"tasks.deadline": []}, "set", "an empty list; give at least one value"),
    ],
)  # fmt: skip
def test_bad_input_is_one_error_naming_the_option_the_value_and_what_is_allowed(spec, net, words):
    with pytest.raises(ConfigError) as err:
        check_randomize(spec, "deadline", {"world.ticks": 500}, get_mode("task"), net)
    text = str(err.value)
    assert text.startswith("invalid --randomize (training across conditions):"), text
    assert words in text, text
    assert len(err.value.errors) == 1


def test_good_input_is_accepted_with_its_rule():
    r = check_randomize({"tasks.deadline": "600:1500", "robots.0.speed": "2:3",
                         "tasks.weight": "20,40"}, "deadline", {}, get_mode("bid"), "mlp")  # fmt: skip
    assert r.entries == {"tasks.deadline": DEADLINE,
                         "robots.0.speed": {"rule": "uniform", "low": 2.0, "high": 3.0},
                         "tasks.weight": {"rule": "choice", "values": [20, 40]}}  # fmt: skip
    assert r.max_robots is None  # the team does not vary: no padding
    team = check_randomize({"robots.0.count": "5:20"}, "deadline", {}, get_mode("task"), "set")
    assert (team.min_robots, team.max_robots) == (5, 20)
    assert check_randomize(None, "deadline", {}, get_mode("task")) is None


def test_the_cli_items_are_parsed_once_each():
    assert parse_randomize(["tasks.deadline=600:1500", " robots.0.count = 4:6"]) == {
        "tasks.deadline": "600:1500", "robots.0.count": "4:6"}  # fmt: skip
    with pytest.raises(ConfigError, match="given twice"):
        parse_randomize(["tasks.deadline=600:900", "tasks.deadline=600:1500"])
    with pytest.raises(ConfigError, match="expected KEY=LOW:HIGH"):
        parse_randomize(["tasks.deadline"])


def test_the_cli_refuses_bad_input_with_exit_code_2_before_anything_is_written(tiny, tmp_path):
    out = tmp_path / "r"
    for args, words in (
        (["--randomize", "tasks.deadline=900:600"], "LOW 900 > HIGH 600"),
        (["--randomize", "robots.0.count=2:4"], "--net set"),
        (["--randomize", "tasks.deadline=600:900", "--randomize", "tasks.deadline=1:2"],
         "given twice"),
    ):  # fmt: skip
        res = CliRunner().invoke(app, ["train", tiny, "--out", str(out), "--no-progress", *args])
        assert res.exit_code == 2, res.output
        assert "--randomize" in res.output and words in res.output, res.output
        assert not out.exists()


# --------------------------------------------------------------------------- a run


@pytest.fixture(scope="module")
def run(tiny, tmp_path_factory, entry_points):
    out = tmp_path_factory.mktemp("rand") / "tiny_set"
    res = CliRunner().invoke(app, [
        "train", tiny, "--net", "set", "--randomize", "tasks.deadline=600:1500",
        "--randomize", "robots.0.count=4:6", "--timesteps", "3000", "--hp", "n_steps=64",
        "--out", str(out), "--eval-seeds", "0", "--no-progress"])  # fmt: skip
    assert res.exit_code == 0, res.output
    return out


def test_a_set_network_run_across_deadlines_and_team_sizes(run, tiny):
    settings = yaml.safe_load((run / "run.yaml").read_text())
    assert settings["randomize"] == BOTH
    cfg = yaml.safe_load((run / "config.yaml").read_text())
    assert cfg["randomize"] == BOTH and "episode seed" in cfg["randomize_rule"]
    assert cfg["padded_robots"] == 6 and cfg["robots_range"] == [4, 6]
    assert cfg["num_timesteps"] >= 3000 and cfg["shape"]["robots"] == 6
    for n in (4, 6):  # learned plays either end of the range, without any_team_size
        policy = baselines.make("learned", path=str(run / "model.zip"))
        metrics = run_episode(tiny, policy, 5, overrides={"robots.0.count": n})
        assert metrics["weight_delivered"] >= 0 and np.isfinite(metrics["distance_total"])


def test_a_resume_with_other_ranges_is_refused(run, tiny):
    args = ["train", tiny, "--net", "set", "--randomize", "robots.0.count=4:6",
            "--hp", "n_steps=64", "--timesteps", "4000", "--out", str(run), "--resume",
            "--eval-seeds", "0", "--no-progress"]  # fmt: skip
    res = CliRunner().invoke(app, [*args, "--randomize", "tasks.deadline=600:1200"])
    assert res.exit_code == 2, res.output
    assert "resume:" in res.output and "other settings" in res.output
    assert "randomize:" in res.output and "'high': 1200" in res.output
    res = CliRunner().invoke(app, args)  # the deadline range left out: refused too
    assert res.exit_code == 2 and "randomize:" in res.output, res.output
    before = yaml.safe_load((run / "config.yaml").read_text())["num_timesteps"]
    assert before < 4000  # nothing was trained


def test_the_python_api_takes_the_same_ranges(tiny, tmp_path):
    with pytest.raises(ConfigError, match="LOW 2 > HIGH 1"):
        train(tiny, net="set", randomize={"robots.0.count": {"low": 2, "high": 1}},
              out=tmp_path / "x", timesteps=10, progress=False)  # fmt: skip
    assert not (tmp_path / "x").exists()
    env = RandomizedEnv(
        "task", tiny, {}, {}, {"tasks.deadline": {"rule": "choice", "values": [100, 200]}}
    )
    env.reset(seed=0)
    assert env.n == 3 and env.episode_values["tasks.deadline"] in (100, 200)


def test_each_autoreset_of_the_vector_env_draws_the_next_episode_anew(tiny):
    import functools

    fn = functools.partial(randomized_env, "task", tiny, {}, {}, BOTH, 6)
    venv = make_vec_env(fn, envs=1)
    try:
        venv.seed(0)
        venv.reset()
        rng = np.random.default_rng(0)
        episodes = [(venv.get_attr("episode_seed")[0], venv.get_attr("episode_values")[0])]
        for _ in range(2000):
            acts = np.array([rng.choice(np.flatnonzero(m)) for m in venv.action_masks()])
            dones = venv.step(acts)[2]
            if dones[0]:
                seed, values = venv.get_attr("episode_seed")[0], venv.get_attr("episode_values")[0]
                episodes.append((seed, values))
                assert venv.get_attr("inner")[0].n == values["robots.0.count"]
            if len(episodes) == 5:
                break
    finally:
        venv.close()
    assert len(episodes) == 5
    for seed, values in episodes:
        assert values == Randomization(BOTH).draw(seed)
    assert len({v["robots.0.count"] for _, v in episodes}) > 1
    assert len({v["tasks.deadline"] for _, v in episodes}) == 5


@pytest.mark.parametrize(
    "mode, net, randomize, envs",
    [
        ("bid", "set", {"robots.0.count": "2:4", "tasks.deadline": "100:300"}, 2),
        ("task", "mlp", {"tasks.deadline": "100,200,300"}, 1),
    ],
)
def test_short_runs_in_both_modes_and_with_either_network(tiny, tmp_path, mode, net,
                                                          randomize, envs):  # fmt: skip
    res = train(tiny, mode=mode, net=net, randomize=randomize, envs=envs, timesteps=200,
                hyperparams={"n_steps": 16}, out=tmp_path / "r", progress=False)  # fmt: skip
    assert res.num_timesteps >= 200
    settings = yaml.safe_load((tmp_path / "r" / "run.yaml").read_text())
    assert set(settings["randomize"]) == set(randomize)
    assert res.config["shape"]["robots"] == (4 if "robots.0.count" in randomize else 3)
