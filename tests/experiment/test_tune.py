"""``tune``: the searched space, the objectives from the runs' rows, the chosen point of a
front, and real tunings of a small scenario (resumed, reproduced, checked on held-back
seeds, written as settings that ``run --settings`` takes) (issue 17)."""

import json
import shutil
from pathlib import Path
from types import SimpleNamespace

import optuna
import pandas as pd
import pytest

from agvsumo.cli.main import main
from agvsumo.controllers import registry
from agvsumo.errors import AgvsumoError
from agvsumo.experiment.tuning.check import chosen
from agvsumo.experiment.tuning.space import search_space
from agvsumo.experiment.tuning.study import aggregate
from agvsumo.sumo.scenario import read_settings_file

SHOP = Path(__file__).resolve().parents[2] / "docs" / "netedit"
SMALL = ["--seeds", "2", "--check-seeds", "2", "--duration", "600", "--set",
         "creation_rate=0.005", "--workers", "2", "-q"]  # fmt: skip


def test_the_space_is_the_controllers_ranged_parameters():
    field = registry()["field"].PARAMS
    space = search_space("field", field, {"battery": 0})
    assert "paramPrior" in space and "paramCharge" not in space
    assert all(lo < field[k].default < hi for k, (lo, hi) in space.items())
    assert "paramChargeSpan" in search_space("field", field, {"battery": 1})
    with pytest.raises(AgvsumoError, match="greedy controller has no parameter to tune"):
        search_space("greedy", registry()["greedy"].PARAMS, {})


def _row(seed, wait, by_pick, status="ok"):
    return {"seed": seed, "status": status, "error": "", "wait_all_s": wait,
            "wait_by_pick": json.dumps(by_pick), "transmissions_per_100s": 10.0 * seed,
            "transports_done": 5}  # fmt: skip


def test_the_objectives_of_a_parameter_set():
    got = aggregate(
        [_row(1, 30.0, {"P1": 20.0, "P2": 90.0}), _row(2, 50.0, {"P1": 60.0, "P2": 10.0})]
    )
    assert got["wait"] == 40.0 and got["messages"] == 15.0
    assert (got["worst_pick_at"], got["worst_pick"]) == ("P2", 50.0)  # means over the seeds
    assert got["failed"] == ""
    bad = aggregate([_row(1, 30.0, {}), _row(2, 0.0, {}, status="deadlock")])
    assert bad["failed"] == "seed 2: deadlock" and bad["wait"] == 30.0


def test_the_chosen_point_of_a_front_respects_the_starvation_bound():
    trial = lambda n, wait, worst: SimpleNamespace(number=n, values=(wait, worst))  # noqa: E731
    front = [trial(0, 10.0, 40.0), trial(1, 12.0, 20.0), trial(2, 20.0, 21.0)]
    t = SimpleNamespace(config=SimpleNamespace(objective="wait+fairness"),
                        study=SimpleNamespace(best_trials=front))  # fmt: skip
    assert chosen(t).number == 1  # 10 s starves a pick (40 > 2 x 10); 12 s does not
    t.study.best_trials = front[:1]
    assert chosen(t).number == 0  # none within the bound: the lowest mean wait


@pytest.fixture()
def shop(tmp_path):
    for name in ("shop.net.xml", "shop.stops.add.xml", "shop.sumocfg"):
        shutil.copy(SHOP / name, tmp_path / name)
    return tmp_path / "shop.sumocfg"


def _trials(db: Path, name: str):
    return optuna.load_study(study_name=name, storage=f"sqlite:///{db}").trials


@pytest.mark.slow
def test_a_tuning_resumes_reproduces_and_is_checked_on_held_back_seeds(shop, capsys):
    out = shop.parent / "t.toml"
    assert main(["tune", str(shop), "--trials", "2", "--out", str(out), *SMALL]) == 0
    assert main(["tune", str(shop), "--trials", "3", "--out", str(out), *SMALL]) == 0
    said = capsys.readouterr().out
    assert "2 trials done, 1 to run" in said  # resumed, not started again
    db = shop.parent / "t.tune.db"  # named after --out
    trials = _trials(db, "shop.field")
    assert len(trials) == 3
    field = registry()["field"].PARAMS
    assert trials[0].params == {k: float(field[k].default) for k in trials[0].params}
    settings = dict(read_settings_file(out))
    best = min((t for t in trials if t.values), key=lambda t: (t.values[0], t.number))
    assert settings == {k: repr(v) for k, v in best.params.items()}
    check = pd.read_csv(shop.parent / "t.check.csv")
    pairs = sorted(zip(check.setting, check.seed, strict=True))
    assert pairs == [("default", 1000), ("default", 1001), ("tuned", 1000), ("tuned", 1001)]
    assert "held-back seeds (2)" in said and "mean wait, all transports (s)" in said
    # a new study with the same options and sampler seed: the same trials, bit for bit
    twin_db = shop.parent / "twin.db"
    assert main(["tune", str(shop), "--trials", "3", "--out", str(shop.parent / "twin.toml"),
                 "--study", str(twin_db), *SMALL]) == 0  # fmt: skip
    assert "0 trials done, 3 to run" in capsys.readouterr().out
    twin = _trials(twin_db, "shop.field")
    assert [t.values for t in twin] == [t.values for t in trials]
    assert main(["run", str(shop), "--controller", "field", "--settings", str(out),
                 "--duration", "300", "-q"]) == 0  # fmt: skip


@pytest.mark.slow
def test_a_multi_objective_tuning_plots_its_front(shop, capsys):
    out = shop.parent / "c.toml"
    args = ["tune", str(shop), "--controller", "central", "--objective",
            "wait+fairness+messages", "--trials", "4", "--out", str(out), *SMALL]  # fmt: skip
    assert main(args) == 0
    assert (shop.parent / "c.pareto.png").stat().st_size > 10_000
    names = set(dict(read_settings_file(out)))
    assert names == {"priorWeight", "ageWeight", "switchBonus"}
    assert "worst_pick" in capsys.readouterr().out


@pytest.mark.parametrize("extra, needle", [
    (["--controller", "greedy"], "greedy controller has no parameter to tune"),
    (["--controller", "nosuch"], "unknown controller 'nosuch'"),
    (["--check-seeds", "1"], "--check-seeds 1: at least 2"),
])  # fmt: skip
def test_bad_tune_options_are_one_line(shop, capsys, extra, needle):
    assert main(["tune", str(shop), "--trials", "1", *SMALL, *extra]) == 1
    err = capsys.readouterr().err
    assert needle in err and err.strip().count("\n") == 0


def test_a_study_of_other_options_is_not_mixed_in(shop, capsys):
    out = str(shop.parent / "t.toml")
    assert main(["tune", str(shop), "--trials", "1", "--out", out, *SMALL]) == 0
    assert main(["tune", str(shop), "--trials", "2", "--out", out, *SMALL[2:],
                 "--seeds", "3"]) == 1  # fmt: skip
    assert "holds a study of shop.field with other options" in capsys.readouterr().err


@pytest.mark.slow
def test_a_tuning_on_a_dask_cluster_scores_as_one_at_home(shop):
    distributed = pytest.importorskip("distributed")
    home = shop.parent / "home.toml"
    assert main(["tune", str(shop), "--trials", "2", "--out", str(home), *SMALL]) == 0
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=None) as cluster:  # fmt: skip
        away = shop.parent / "away.toml"
        assert main(["tune", str(shop), "--trials", "2", "--out", str(away), "--study",
                     str(shop.parent / "away.db"), "--cluster", cluster.scheduler_address,
                     *SMALL]) == 0  # fmt: skip
    at_home = [t.values for t in _trials(shop.parent / "home.tune.db", "shop.field")]
    assert [t.values for t in _trials(shop.parent / "away.db", "shop.field")] == at_home


@pytest.mark.slow
def test_a_tuning_killed_in_its_first_trial_starts_again_from_the_defaults(shop, monkeypatch):
    from agvsumo.experiment.tuning import study as tuning_study

    real = tuning_study._objective
    calls = []

    def killed_once(*args):
        calls.append(1)
        if len(calls) == 1:
            raise KeyboardInterrupt  # the tuning is killed in trial 0
        return real(*args)

    monkeypatch.setattr(tuning_study, "_objective", killed_once)
    out = str(shop.parent / "k.toml")
    assert main(["tune", str(shop), "--trials", "2", "--out", out, *SMALL]) == 130
    assert main(["tune", str(shop), "--trials", "2", "--out", out, *SMALL]) == 0
    trials = _trials(shop.parent / "k.tune.db", "shop.field")
    done = [t for t in trials if t.state == optuna.trial.TrialState.COMPLETE]
    field = registry()["field"].PARAMS
    assert len(done) == 2
    assert done[0].params == {k: float(field[k].default) for k in done[0].params}


@pytest.mark.slow
def test_a_tuning_killed_before_its_first_trial_runs_the_defaults_once(shop, monkeypatch):
    real_ask = optuna.study.Study.ask
    calls = []

    def ask_killed_once(self, *args, **kwargs):
        calls.append(1)
        if len(calls) == 1:
            raise KeyboardInterrupt  # killed after the defaults were queued, before trial 0
        return real_ask(self, *args, **kwargs)

    monkeypatch.setattr(optuna.study.Study, "ask", ask_killed_once)
    out = str(shop.parent / "w.toml")
    assert main(["tune", str(shop), "--trials", "2", "--out", out, *SMALL]) == 130
    assert main(["tune", str(shop), "--trials", "2", "--out", out, *SMALL]) == 0
    done = [t for t in _trials(shop.parent / "w.tune.db", "shop.field")
            if t.state == optuna.trial.TrialState.COMPLETE]  # fmt: skip
    field = registry()["field"].PARAMS
    defaults = {k: float(field[k].default) for k in done[0].params}
    assert [t.params == defaults for t in done] == [True, False]  # queued once, not twice


def test_two_tunings_written_to_two_files_keep_two_studies(tmp_path):
    """docs/tuning.md's two commands, one after the other: the second was refused (one
    study file per scenario and controller, holding the first's other options)."""
    from agvsumo.experiment.tuning.study import TuneConfig

    wait = TuneConfig(tmp_path / "w.sumocfg", out=tmp_path / "d" / "warehouse.field.wait.toml")
    fair = TuneConfig(tmp_path / "w.sumocfg", objective="wait+fairness",
                      out=tmp_path / "d" / "warehouse.field.fair.toml")  # fmt: skip
    assert wait.study_path == tmp_path / "d" / "warehouse.field.wait.tune.db"
    assert fair.study_path != wait.study_path
    assert TuneConfig(tmp_path / "w.sumocfg").study_path == Path("w.field.tune.db")
