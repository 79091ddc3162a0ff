"""The Python package against the C++ suite: real scenes, physics and success rules (run by ctest, which
sets PYTHONPATH to build/python and PLGA_CLI to the plga-bench binary)."""
import json
import os
import subprocess

import numpy as np
import pytest

import plga_bench

CLI = os.environ.get("PLGA_CLI", "plga-bench")
SOURCE = os.path.join(os.path.dirname(__file__), "..", "..")


def cli(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True)


def test_reset_observes_the_state_rendered_segmented_and_captioned():
    env = plga_bench.make("ripe", seed=0)
    assert len(env) == 5 and env.spec["family"] == "pick" and env.spec["command"] == "bring me a fruit"
    assert [r["name"] for r in env.spec["choice_roles"]] == ["pick", "onto"]
    obs, info = env.reset(0)
    assert obs["rgb"].dtype == np.uint8 and obs["rgb"].shape == (128, 256, 3)
    assert obs["segmentation"].shape == (128, 256)
    ids = {c["id"] for c in obs["caption"]}
    assert ids == set(np.unique(obs["segmentation"])) - {0}  # every captioned object is seen, and only those
    assert {c["type"] for c in obs["caption"]} >= {"banana", "square"}
    assert len(obs["things"]) == len(info["scene"]["objects"])
    assert info["context"] in ("ripe banana near", "ripe banana far")


def test_the_oracle_choice_succeeds_physically_and_the_episode_ends():
    env = plga_bench.make("ripe", seed=0)
    for i in range(len(env)):
        env.reset(i)
        obs, reward, terminated, truncated, info = env.step(env.oracle_choice())
        assert (reward, terminated, truncated, info["success"], info["outcome"]) == (1.0, True, False, True, "ok")
        assert info["trajectory"].shape[1] == 3 and len(info["trajectory"]) > 10
    with pytest.raises(plga_bench.Error, match="this episode is over: call reset"):
        env.step(env.oracle_choice())


def test_a_wrong_choice_fails_by_the_rule_and_the_scene_after_shows_it():
    env = plga_bench.make("ripe", seed=0)
    obs, info = env.reset(0)
    right = env.oracle_choice()
    wrong = dict(right, pick=next(k for k, t in enumerate(obs["things"]) if k not in (right["pick"], right["onto"])))
    after, reward, _, _, info = env.step(wrong)
    assert reward == 0.0 and not info["success"] and info["outcome"] != "ok"
    assert not np.array_equal(after["rgb"], obs["rgb"])  # something moved


def test_malformed_actions_are_refused_with_the_allowed_values_and_leave_the_episode_open():
    env = plga_bench.make("ripe", seed=0)
    obs, _ = env.reset(1)
    with pytest.raises(plga_bench.Error, match="role 'grab' is not one of the pick family's; allowed: pick, onto"):
        env.step({"grab": 0, "onto": 1})
    with pytest.raises(plga_bench.Error, match=r"thing 9 is out of range; allowed: 0\.\.%d" % (len(obs["things"]) - 1)):
        env.step({"pick": 9, "onto": 1})
    with pytest.raises(plga_bench.Error, match="role 'pick' must be an int, got bool"):
        env.step({"pick": True, "onto": 1})
    with pytest.raises(plga_bench.Error, match="role 'pick': 1000000000000000000000 is out of range"):
        env.step({"pick": 10 ** 21, "onto": 1})
    with pytest.raises(plga_bench.Error, match="caption: 'id' must be an int, got str"):
        plga_bench.mask({"segmentation": obs["segmentation"], "caption": [{"id": "1", "type": "banana", "texture": "red"}]},
                        {"types": ["banana"]})
    with pytest.raises(plga_bench.Error, match=r"obs\['things'\] must be a list of lists of object ids"):
        plga_bench.thing_masks({"segmentation": obs["segmentation"], "things": 5})
    with pytest.raises(plga_bench.Error, match="role 'onto' is missing"):
        env.step({"pick": 0})
    with pytest.raises(plga_bench.Error, match="regress head's vector must have 12 numbers for the pick family, got"):
        env.step([0.5, 0.1])
    with pytest.raises(plga_bench.Error, match="value 3 is not a finite number"):
        env.step([0.0] * 3 + [float("nan")] + [0.0] * 8)
    assert env.step(env.oracle_choice())[1] == 1.0
    with pytest.raises(plga_bench.Error, match=r"state 5 is out of range; allowed: 0\.\.4"):
        env.reset(5)
    with pytest.raises(plga_bench.Error, match="split 'val' is not known; allowed: test, train"):
        plga_bench.make("ripe", split="val")


def test_bad_input_raises_the_message_the_cli_prints(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nfamily: pick\ncommand: 3\nbogus: 1\n")
    with pytest.raises(plga_bench.Error) as raised:
        plga_bench.make(str(bad))
    printed = cli("demos", str(bad), "--out", str(tmp_path / "out"))
    assert printed.returncode == 2
    assert printed.stderr.strip() == "plga-bench: " + str(raised.value)
    assert "bad.yaml:4:1: field 'bogus'" in str(raised.value)
    with pytest.raises(plga_bench.Error, match="scenario 'rip' is not one of .* \\(did you mean 'ripe'\\?\\)"):
        plga_bench.make("rip")
    with pytest.raises(plga_bench.Error, match="scenario 'Ripe!' is not one of"):
        plga_bench.make("Ripe!")  # a name is only ever one of scenarios/, never a path made of it
    with pytest.raises(plga_bench.Error, match="YAML file 'no/such.yaml' cannot be read"):
        plga_bench.make("no/such.yaml")
    with pytest.raises(plga_bench.Error, match="seed must be an int"):
        plga_bench.make("ripe", seed=-1)
    with pytest.raises(plga_bench.Error, match="features: type 'bananna' is not in the catalog \\(did you mean 'banana'"):
        plga_bench.demos("ripe", features={"types": ["bananna"]})


def test_demonstrations_are_the_clis_bytes_and_deterministic(tmp_path):
    d = plga_bench.demos("ripe", seed=3)
    n = len(d["contexts"])
    assert n == 20 and d["rgb"].shape == (n, 128, 256, 3) and d["masks"].shape == (n, 36, 72)
    assert d["actions"].shape == (n, 12) and d["actions"].dtype == np.float32 and d["success"].all()
    assert cli("demos", os.path.join(SOURCE, "scenarios", "ripe.yaml"), "--seed", "3", "--out", str(tmp_path)).returncode == 0
    with open(tmp_path / "demos.jsonl") as f:
        records = [json.loads(line) for line in f]
    assert [r["scene"] for r in records] == d["scenes"]
    again = plga_bench.demos("ripe", seed=3)
    for key in ("rgb", "segmentation", "masks", "actions"):
        assert again[key].tobytes() == d[key].tobytes()
    # an observation's mask, from Python or from the env, is the demonstration's mask byte for byte
    env = plga_bench.make("ripe", seed=3, split="train")
    for i in (0, 19):
        obs, _ = env.reset(i)
        assert plga_bench.mask(obs, d["features"]).tobytes() == d["masks"][i].tobytes()
        assert env.mask("relevant").tobytes() == d["masks"][i].tobytes()
        silhouettes = plga_bench.thing_masks(obs)
        assert silhouettes.shape == (len(obs["things"]), 36, 72) and (silhouettes.reshape(len(obs["things"]), -1).max(1) == 255).all()
    # the relevant mask keeps the ripe tomato only; the language mask every tomato
    language = plga_bench.demos("ripe", seed=3, features="language")
    assert (language["masks"] > 0).sum() > (d["masks"] > 0).sum() > 0


def test_the_regress_head_executes_the_encoded_demonstration():
    d = plga_bench.demos("ripe", seed=0)
    env = plga_bench.make("ripe", seed=0, split="train")
    for i in (0, 10):
        env.reset(i)
        _, reward, _, _, info = env.step(d["actions"][i])
        assert reward == 1.0, info["outcome"]


def test_evaluate_judges_a_users_policy_and_records_its_failures(tmp_path):
    oracle = plga_bench.make("ripe", seed=1)
    calls = []

    def policy(obs):
        calls.append(obs["command"])
        oracle.reset(len(calls) - 1)
        if len(calls) == 2:
            raise RuntimeError("my network diverged")
        if len(calls) == 3:
            return {"pick": 99, "onto": 0}
        return oracle.oracle_choice()

    record = plga_bench.evaluate("ripe", policy, seed=1, name="my-method", out=str(tmp_path))
    assert [t["success"] for t in record["tests"]] == [True, False, False, True, True]
    assert record["tests"][1]["outcome"] == "error: policy raised RuntimeError: my network diverged"
    assert "thing 99 is out of range" in record["tests"][2]["outcome"]
    assert record["success_rate"] == 0.6 and record["method"] == "my-method" and record["seed"] == 1
    with open(tmp_path / "ripe.my-method.s1.json") as f:  # the answers file of run's item ripe.my-method.s1
        assert json.load(f) == record
    assert set(record["tests"][0]["answer"]) == {"pick", "onto"}  # what a run executes again
    assert record["tests"][1]["answer"] is None and record["tests"][2]["answer"] is None  # failed: none to execute
    with pytest.raises(plga_bench.Error, match="not a built-in method"):
        plga_bench.evaluate("ripe", policy, name="plga")


class KeywordModel:
    """Answers every question yes when it names a fruit: a language model of the user's own."""
    model = "keyword-fruit-1"

    def __init__(self):
        self.calls = 0

    def complete(self, messages):
        self.calls += 1
        question = messages[-1]["content"].lower()
        return "Yes" if any(w in question for w in ("tomato", "banana", "peach", "apple", "pepper")) else "No"


def test_a_python_language_model_drives_lga_through_the_cache(tmp_path):
    model = KeywordModel()
    first = plga_bench.train_eval("ripe", "lga", seed=0, lm=model, epochs=2, cache=str(tmp_path / "cache"))
    record = first["record"]
    assert model.calls > 0 and record["error"] is None
    assert record["lm"] == {"backend": "python", "model": "keyword-fruit-1"}
    assert set(record["abstraction"]["relevant"]["types"]) == {"tomato", "banana"}

    class Broken:
        model = "keyword-fruit-1"

        def complete(self, messages):
            raise ConnectionError("no server")

    replayed = plga_bench.train_eval("ripe", "lga", seed=0, lm=Broken(), epochs=2, cache=str(tmp_path / "cache"))
    assert replayed["record"] == record  # every answer came from the cache
    failed = plga_bench.train_eval("ripe", "lga", seed=0, lm=Broken(), epochs=2)["record"]
    assert failed["success_rate"] == 0.0 and "complete() raised ConnectionError: no server" in failed["error"]


def test_the_hdf5_export_holds_the_demonstrations_in_robomimics_layout_byte_for_byte(tmp_path):
    import h5py  # python3-h5py: scripts/setup.sh --test installs it
    ripe = os.path.join(SOURCE, "scenarios", "ripe.yaml")
    for name in ("a.h5", "b.h5"):
        done = cli("export", ripe, "--seed", "2", "--features", "language", "--format", "hdf5", "--out", str(tmp_path / name))
        assert done.returncode == 0, done.stderr
    assert (tmp_path / "a.h5").read_bytes() == (tmp_path / "b.h5").read_bytes()  # no timestamps inside
    d = plga_bench.demos("ripe", seed=2, features="language")
    with h5py.File(tmp_path / "a.h5", "r") as f:
        data = f["data"]
        assert data.attrs["total"] == 20 and json.loads(data.attrs["env_args"])["env_name"] == "ripe"
        assert data.attrs["config_sha256"] == d["config_sha256"] and json.loads(data.attrs["features"]) == d["features"]
        for i in (0, 7, 19):
            demo = data["demo_%d" % i]
            assert demo.attrs["num_samples"] == 1 and demo.attrs["context"] == d["contexts"][i]
            assert demo["obs/rgb"][0].tobytes() == d["rgb"][i].tobytes()
            assert demo["obs/segmentation"][0].tobytes() == d["segmentation"][i].tobytes()
            assert demo["obs/mask"][0].tobytes() == d["masks"][i].tobytes()
            assert demo["actions"][0].tobytes() == d["actions"][i].tobytes()
            assert demo["rewards"][0] == 1.0 and demo["dones"][0] == 1
    bad = cli("export", ripe, "--format", "csv", "--out", str(tmp_path / "c.h5"))
    assert bad.returncode == 2 and "export: flag --format: 'csv' is not known; allowed: hdf5" in bad.stderr
    bad = cli("export", ripe, "--format", "hdf5", "--features", "ripe", "--out", str(tmp_path / "c.h5"))
    assert bad.returncode == 2 and "'ripe' is not known; allowed: relevant, language, all" in bad.stderr
    assert not (tmp_path / "c.h5").exists()


def test_run_drives_the_runner_in_its_own_process_and_returns_its_summary(tmp_path, capsys):
    experiment = tmp_path / "tiny.yaml"
    experiment.write_text("name: tiny\nscenario_dir: %s\nlm: {backend: oracle}\nseeds: [0]\ntrain: {epochs: 20}\n"
                          "runs:\n  - scenarios: [ripe]\n    methods: [floor, plga]\n" % os.path.join(SOURCE, "scenarios"))
    first = plga_bench.run(experiment, out=tmp_path / "out")
    assert "report: " in capsys.readouterr().out
    cells = {(c["scenario"], c["method"]): c for c in first["summary"]["cells"]}
    assert set(cells) == {("ripe", "floor"), ("ripe", "plga")} and cells[("ripe", "plga")]["n"] == 1
    records = (tmp_path / "out" / "records.jsonl").read_bytes()
    again = plga_bench.run(experiment, out=tmp_path / "out", quiet=True)  # resumed: nothing to redo, same bytes
    assert again["summary"] == first["summary"] and (tmp_path / "out" / "records.jsonl").read_bytes() == records
    experiment.write_text(experiment.read_text().replace("[floor, plga]", "[floor, plgaa]"))
    with pytest.raises(plga_bench.Error, match=r"tiny.yaml:8:22: field 'runs\[0\].methods\[1\]': 'plgaa' is not allowed \(did you mean 'plga'\?\)"):
        plga_bench.run(experiment, out=tmp_path / "out2")


def oracle_of(experiment_seeds, scenario="ripe"):
    """A policy answering as the oracle on the items of one external method, called seed by seed in order."""
    envs = [plga_bench.make(scenario, seed=s) for s in experiment_seeds]
    calls = []

    def policy(obs):
        k = len(calls)
        calls.append(k)
        env = envs[k // len(envs[0])]
        env.reset(k % len(envs[0]))
        assert obs["command"] == env.spec["command"]
        return env.oracle_choice()
    return policy


def test_an_external_method_runs_beside_the_built_in_ones_in_the_summary_tests_report_and_check(tmp_path):
    experiment = tmp_path / "mine.yaml"
    experiment.write_text("name: mine\nscenario_dir: %s\nlm: {backend: oracle}\nseeds: 2\n"
                          "external:\n  my-oracle: {answers: answers/oracle, description: 'the oracle, from Python'}\n"
                          "  nearest: {answers: answers/nearest}\n"
                          "runs:\n  - scenarios: [ripe]\n    methods: [floor, my-oracle, nearest]\n" % os.path.join(SOURCE, "scenarios"))
    out = tmp_path / "out"
    first = plga_bench.run(experiment, out=out, quiet=True,
                           policies={"my-oracle": oracle_of([0, 1]), "nearest": lambda obs: {"pick": 0, "onto": 1}})
    cells = {c["method"]: c for c in first["summary"]["cells"]}
    assert cells["my-oracle"]["mean"] == 1.0 and cells["my-oracle"]["n"] == 2 and cells["my-oracle"]["errors"] == 0
    assert cells["nearest"]["mean"] < 1.0
    record = json.loads((out / "items" / "ripe.my-oracle.s1.json").read_text())
    assert record["head"] == "external" and all(t["outcome"] == "ok" for t in record["tests"])
    stats = (out / "stats.csv").read_text()
    assert "external: my-oracle > lga" not in stats  # no LGA in this run: nothing to test against
    report = (out / "report.md").read_text()
    assert "| scenario | floor | GCBC | LGA | PLGA | my-oracle | nearest | ceiling |" in report
    assert "### my-oracle: the oracle, from Python" in report
    # the gate works on it: a reference from this run passes, one that expects less of it fails
    assert cli("check", str(out), "--write-reference", str(tmp_path / "ref.json")).returncode == 0
    reference = json.loads((tmp_path / "ref.json").read_text())
    for c in reference["cells"]:
        if c["method"] == "my-oracle":
            c["success"] = 0.2
    (tmp_path / "low.json").write_text(json.dumps(reference))
    low = cli("check", str(out), "--against", str(tmp_path / "low.json"))
    assert low.returncode == 1 and "ripe my-oracle: success 1.00, reference 0.20" in low.stdout
    # the same policies again: the same answers, so the run resumes with the same bytes
    records = (out / "records.jsonl").read_bytes()
    plga_bench.run(experiment, out=out, quiet=True,
                   policies={"my-oracle": oracle_of([0, 1]), "nearest": lambda obs: {"pick": 0, "onto": 1}})
    assert (out / "records.jsonl").read_bytes() == records
    # another policy under the same name: refused before anything is written, the old answers kept
    answers = (tmp_path / "answers" / "nearest" / "ripe.nearest.s0.json").read_bytes()
    with pytest.raises(plga_bench.Error, match=r"the answers of 2 items differ from those their records in .*out were made from \(first: ripe.nearest.s0\)"):
        plga_bench.run(experiment, out=out, quiet=True, policies={"nearest": lambda obs: {"pick": 1, "onto": 0}})
    assert (tmp_path / "answers" / "nearest" / "ripe.nearest.s0.json").read_bytes() == answers
    # and the same answers reformatted are the same answers (what runs decides, not the bytes)
    path = tmp_path / "answers" / "nearest" / "ripe.nearest.s0.json"
    path.write_text(json.dumps(json.loads(answers), indent=4))
    assert plga_bench.run(experiment, out=out, quiet=True)["summary"] == first["summary"]
    # a file changed by hand is refused by the run itself, naming it
    changed = json.loads(answers)
    changed["tests"][0]["answer"] = {"pick": 1, "onto": 0}
    path.write_text(json.dumps(changed))
    with pytest.raises(plga_bench.Error, match=r"made from other answers \(.*ripe.nearest.s0.json changed"):
        plga_bench.run(experiment, out=out, quiet=True)


def test_a_run_refuses_missing_or_foreign_answers_before_any_work(tmp_path):
    experiment = tmp_path / "mine.yaml"
    experiment.write_text("name: mine\nscenario_dir: %s\nseeds: 1\nexternal:\n  cnn: {answers: answers}\n"
                          "runs:\n  - scenarios: [ripe, stable]\n    methods: [cnn]\n" % os.path.join(SOURCE, "scenarios"))
    with pytest.raises(plga_bench.Error, match=r"2 of the 2 external items to run have no answers file \(first: .*answers/ripe.cnn.s0.json\)"):
        plga_bench.run(experiment, out=tmp_path / "out", quiet=True)
    # answers made on another seed's states under this item's name
    record = plga_bench.evaluate("ripe", lambda obs: {"pick": 0, "onto": 1}, seed=3, name="cnn")
    (tmp_path / "answers").mkdir()
    (tmp_path / "answers" / "ripe.cnn.s0.json").write_text(json.dumps(record))
    plga_bench.evaluate("stable", lambda obs: {"pick": 0, "onto": 1}, seed=0, name="cnn", out=tmp_path / "answers")
    with pytest.raises(plga_bench.Error, match=r"ripe.cnn.s0.json: field 'seed' is 3, but this item's is 0"):
        plga_bench.run(experiment, out=tmp_path / "out", quiet=True)
    with pytest.raises(plga_bench.Error, match="policies: 'cnm' names no external method of .*; allowed: cnn"):
        plga_bench.run(experiment, out=tmp_path / "out", policies={"cnm": lambda obs: {}})
    assert not (tmp_path / "out" / "items").exists() or not any((tmp_path / "out" / "items").iterdir())


def test_a_policy_that_raises_any_text_is_a_recorded_failure_of_its_states_in_a_run(tmp_path):
    experiment = tmp_path / "mine.yaml"
    experiment.write_text("name: mine\nscenario_dir: %s\nseeds: 1\nexternal:\n  shaky: {answers: answers}\n"
                          "runs:\n  - scenarios: [ripe]\n    methods: [shaky]\n" % os.path.join(SOURCE, "scenarios"))

    def shaky(obs):  # long, multi-byte, with a lone surrogate: still one bounded, valid line
        raise ValueError("\u4e2d" * 600 + "\udcff")
    done = plga_bench.run(experiment, out=tmp_path / "out", quiet=True, policies={"shaky": shaky})
    assert done["summary"]["cells"][0]["mean"] == 0.0 and done["summary"]["cells"][0]["errors"] == 0
    record = json.loads((tmp_path / "out" / "items" / "ripe.shaky.s0.json").read_text())
    outcome = record["tests"][0]["outcome"]
    assert outcome.startswith("error: policy raised ValueError: \u4e2d") and len(outcome.encode()) <= 500


def test_train_eval_from_python_writes_the_clis_record(tmp_path):
    ripe = os.path.join(SOURCE, "scenarios", "ripe.yaml")
    done = cli("train-eval", ripe, "--method", "plga", "--lm", "oracle", "--seed", "4", "--epochs", "30", "--out", str(tmp_path))
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "record.json") as f:
        from_cli = json.load(f)
    from_python = plga_bench.train_eval("ripe", "plga", seed=4, lm="oracle", epochs=30)["record"]
    assert from_python == from_cli and from_python["policy"]["weights_sha256"]


def test_a_sweep_takes_a_list_of_things_to_avoid_and_its_regress_vector():
    d = plga_bench.demos("sharp", seed=0)
    env = plga_bench.make("sharp", seed=0, split="train")
    assert [r["name"] for r in env.spec["choice_roles"]] == ["sweep", "into", "avoid"] and env.spec["action_dim"] == 8
    obs, info = env.reset(0)  # a knife on the way: the oracle avoids it
    choice = env.oracle_choice()
    assert isinstance(choice["avoid"], list) and len(choice["avoid"]) == 1
    assert env.step(choice)[1] == 1.0
    env.reset(0)
    assert env.step(dict(choice, avoid=[]))[4]["outcome"] != "ok"  # straight over the knife
    env.reset(0)
    assert env.step(d["actions"][0])[1] == 1.0  # the regress head: the demonstration's own path
    env.reset(np.int64(1))
    with pytest.raises(plga_bench.Error, match=r"role 'avoid' must be an int, got ndarray"):
        env.step(dict(choice, avoid=[np.zeros((1, 1))]))
    with pytest.raises(plga_bench.Error, match=r"value 0 is out of range; allowed: -10\.\.10"):
        env.step([1e39] * 8)
    with pytest.raises(plga_bench.Error, match="action: a role is not valid Unicode"):
        env.step({"\ud800": 0})
    with pytest.raises(plga_bench.Error, match="role 'avoid' lists thing 2 twice"):
        env.step(dict(choice, avoid=[2, 2]))
    with pytest.raises(plga_bench.Error, match=r"role 'avoid' lists 1000 things; the scene has \d+"):
        env.step(dict(choice, avoid=list(range(1000))))
    with pytest.raises(plga_bench.Error, match="vector must have 8 numbers for the sweep family, got 100000000"):
        env.step(np.zeros(10 ** 8, dtype=np.float32))  # refused before it is copied


def test_a_language_model_is_named_by_a_str_and_ctrl_c_stops_train_eval(tmp_path):
    class Method:
        def model(self):
            return "x"

        def complete(self, messages):
            return "Yes"

    with pytest.raises(plga_bench.Error, match="lm: its `model` attribute must be a str"):
        plga_bench.train_eval("ripe", "lga", lm=Method(), epochs=1)

    class Unnamed:
        def complete(self, messages):
            return "Yes"

    with pytest.raises(plga_bench.Error, match="with a cache, the object needs a `model` attribute"):
        plga_bench.train_eval("ripe", "lga", lm=Unnamed(), epochs=1, cache=str(tmp_path / "c"))
    assert plga_bench.train_eval("ripe", "lga", lm=Unnamed(), epochs=1)["record"]["lm"]["model"].endswith(
        "test_a_language_model_is_named_by_a_str_and_ctrl_c_stops_train_eval.<locals>.Unnamed")

    class Interrupted:
        model = "interrupted"

        def complete(self, messages):
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        plga_bench.train_eval("ripe", "lga", lm=Interrupted(), epochs=1)

    class Leaky:
        model = "leaky"

        def complete(self, messages):
            raise ConnectionError("cannot reach https://user:pw@example.org/v1?key=sk-secret now")

    error = plga_bench.train_eval("ripe", "lga", lm=Leaky(), epochs=1)["record"]["error"]
    assert "example.org/v1" in error and "sk-secret" not in error and "pw@" not in error


def test_export_refuses_a_directory_as_its_file(tmp_path):
    done = cli("export", os.path.join(SOURCE, "scenarios", "ripe.yaml"), "--format", "hdf5", "--out", str(tmp_path))
    assert done.returncode == 2 and "is a directory; give a file name" in done.stderr
