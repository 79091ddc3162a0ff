"""plga-bench from Python: the suite's scenes, physics, success rules and methods, driven gym-style.

    import plga_bench
    env = plga_bench.make("ripe", seed=0)              # the seed's test states
    obs, info = env.reset(0)                           # top-down RGB, segmentation, caption, things
    obs, reward, terminated, truncated, info = env.step({"pick": 0, "onto": 2})

Everything runs in the C++ core (plga_bench._core): the same seed gives the same bytes as the CLI.
docs/python.md has the API and the observation and action layouts per family.
"""
import json
import operator
import os
import re
import subprocess
import tempfile

from . import _build, _core
from ._core import Error

__all__ = ["Error", "Env", "make", "scenarios", "demos", "mask", "thing_masks", "evaluate", "train_eval", "run", "version"]

_NAME = re.compile(r"[a-z0-9][a-z0-9_-]{0,63}\Z")
_BUILT_IN = set(_core.method_names())


def scenarios():
    """The names of the scenarios in scenarios/."""
    return _core.scenario_names()


def version():
    """The build: version, git revision, compiler, build type."""
    return _core.version()


class Env:
    """One scenario's states of one seed and split ("test", "train" for the demonstrations' states,
    "training_like" for the ceiling's). An episode is one action: reset(i), then step(action)."""

    def __init__(self, scenario, seed=0, participant=None, split="test"):
        self._wrap(_core.Env(scenario, _seed(seed), participant or "", split))

    @classmethod
    def _of(cls, core_env):  # an Env over states the C++ side made (an experiment's item)
        env = cls.__new__(cls)
        env._wrap(core_env)
        return env

    def _wrap(self, core_env):
        self._env = core_env
        self.spec = core_env.spec()
        self._next = 0

    def __len__(self):
        return len(self._env)

    def reset(self, state=None, *, seed=None, options=None):
        """Observe state `state` (default: the one after the last reset, from 0). Returns (obs, info).
        gymnasium's seed= must be None or the seed given to make(): states are fixed by it."""
        if seed is not None and seed != self.spec["seed"]:
            raise Error("reset: seed %r differs from make()'s %d; states are fixed by the seed given to make()" % (seed, self.spec["seed"]))
        if state is None and options is not None:
            if not isinstance(options, dict):
                raise Error("reset: options must be a dict, e.g. {\"state\": 0}")
            state = options.get("state")
        if state is None:
            state = self._next % len(self)
        try:
            state = operator.index(state)  # an int or a numpy integer, never a bool or a float
        except TypeError:
            state = None
        if state is None or isinstance(state, bool):
            raise Error("reset: state must be an int in 0..%d" % (len(self) - 1))
        if not 0 <= state < len(self):
            raise Error("state %d is out of range; allowed: 0..%d" % (state, len(self) - 1))
        self._next = state + 1
        return self._env.reset(state)

    def step(self, action):
        """Execute `action` physically and judge it by the scenario's success rule. action: the choose
        head's {role: thing index (or a list for a many-things role)} or the regress head's vector of
        spec["action_dim"] numbers. Returns (obs after, reward 1.0 or 0.0, terminated True, truncated
        False, info with success, outcome, waypoints, trajectory)."""
        return self._env.step(action)

    def oracle_choice(self):
        """What the oracle (a user holding the hidden preference) chooses in the current state."""
        return self._env.oracle_choice()

    def mask(self, features="relevant"):
        """The 36 x 72 mask of the current state for a feature set: "relevant" (the preference's ground
        truth), "language" (the command's), "all", or {"types": [...], "textures": [...] or "all"}."""
        return self._env.mask(features)


def make(scenario, seed=0, participant=None, split="test"):
    """An Env for a scenario of scenarios/ by name ("ripe") or a path to a scenario file."""
    return Env(scenario, seed, participant, split)


def demos(scenario, seed=0, participant=None, features="relevant"):
    """The oracle demonstrations of a seed, executed in Bullet, as arrays: rgb (N x H x W x 3 uint8),
    segmentation (N x H x W), masks (N x 36 x 72 uint8, of `features`), actions (N x action_dim float32,
    the regress head's encoding), success (N bool), choices (the oracle's, per demonstration), contexts,
    scenes, command, features, config and its SHA-256."""
    return _core.demos(scenario, _seed(seed), participant or "", features)


def mask(obs, features):
    """The 36 x 72 mask (uint8 0/255) of an observation for a feature set ({"types": [...], "textures":
    [...] or "all"}, e.g. demos()["features"]), by the rule the built-in methods use."""
    return _core.mask(obs, features)


def thing_masks(obs):
    """Per thing of obs["things"], its 36 x 72 silhouette by the same rule (things x 36 x 72 uint8)."""
    return _core.thing_masks(obs)


def evaluate(scenario, policy, *, seed=0, name="external", participant=None, split="test", out=None):
    """Judge `policy` (obs -> action, see Env.step) on the seed's states of `split` (the test states by
    default): one item record with the keys of a built-in method's, each test with the policy's answer. A
    policy that raises or returns a malformed action fails that state (recorded with why). With `out`, the
    record is also written there as the answers file of the work item SCENARIO[.PARTICIPANT].NAME.sSEED
    (.json; other splits add .SPLIT): an experiment's external method NAME with `answers: out` runs it."""
    _check_name(name, "evaluate")
    if not callable(policy):
        raise Error("evaluate: policy must be callable (obs -> action)")
    env = Env(scenario, seed, participant, split)
    record = _judge(env, policy, name)
    if out is not None:
        spec = env.spec
        stem = ".".join([spec["scenario"]] + ([spec["participant"]] if spec["participant"] else []) + [name, "s%d" % spec["seed"]]
                        + ([split] if split != "test" else []))
        _write_json(os.path.join(os.fspath(out), stem + ".json"), record)
    return record


def _judge(env, policy, name):
    tests = []
    for i in range(len(env)):
        obs, info = env.reset(i)
        try:
            action = policy(obs)
        except Exception as e:  # the policy's failure is this state's failure, not the run's
            tests.append(_failed(info["context"], "error: policy raised %s: %s" % (type(e).__name__, _line(e))))
            continue
        try:
            tests.append(env.step(action)[4]["record"])
        except Exception as e:  # a malformed action: plga_bench.Error, or whatever converting it raised
            tests.append(_failed(info["context"], "error: %s" % _line(e)))
    spec = env.spec
    successes = sum(1 for t in tests if t["success"])
    return {"scenario": spec["scenario"], "participant": spec["participant"], "family": spec["family"],
            "method": name, "head": "external", "seed": spec["seed"],
            "split": spec["split"], "config_sha256": spec["config_sha256"], "tests": tests,
            "success_rate": successes / len(tests) if tests else 0.0, "error": None}


def _write_json(path, value):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    temporary = "%s.tmp%d" % (path, os.getpid())
    with open(temporary, "w", encoding="utf-8") as f:
        json.dump(value, f, indent=1, sort_keys=True, allow_nan=False)
    os.replace(temporary, path)


def _check_name(name, where):
    if not isinstance(name, str) or not _NAME.match(name) or name in _BUILT_IN:
        raise Error("%s: name %r must be 1..64 of a-z, 0-9, '-', '_' and not a built-in method (%s)"
                    % (where, name, ", ".join(sorted(_BUILT_IN))))


def train_eval(scenario, method="plga", *, seed=0, participant=None, lm="offline", head="choose", epochs=None, cache=None):
    """One work item of a built-in method, as `plga-bench train-eval` runs it: returns {"record",
    "timing"}. lm: "offline", "oracle", or your own object with complete(messages) -> str (messages: a list
    of {"role", "content"} dicts; an optional `model` attribute names it in records and cache keys). What
    it raises or returns wrongly is a failed call, recorded. cache: a response cache file or directory."""
    if epochs is not None and (isinstance(epochs, bool) or not isinstance(epochs, int) or not 0 <= epochs <= 1000000):
        raise Error("train_eval: epochs must be an int in 0..1000000, got %r" % (epochs,))
    return _core.train_eval(scenario, method, _seed(seed), participant or "", lm, head,
                            -1 if epochs is None else epochs, "" if cache is None else os.fspath(cache))


def run(experiment, *, policies=None, out=None, workers=None, seeds=None, shard=None, retry_failed=False, quiet=False):
    """`plga-bench run EXPERIMENT` in its own process (its workers fork before OpenGL or libtorch start,
    which this process may already have done): resumable, sharded, the same bytes. Its progress is printed
    unless quiet. policies: {external method name: policy}, each judged first on every work item of that
    method (the scenarios as the experiment has them) and written to the method's `answers` directory;
    the run then executes those answers beside the built-in methods. Returns {"out": the run directory,
    "summary": its summary.json (None for a shard)}; bad input raises Error with the CLI's line, a run
    that stops early RuntimeError with its last line."""
    if policies is not None:
        _answer_items(os.fspath(experiment), policies, "" if seeds is None else str(seeds), "" if shard is None else str(shard),
                      None if out is None else os.fspath(out), retry_failed)
    args = [os.environ.get("PLGA_CLI", _build.CLI), "run", os.fspath(experiment)]
    for flag, value in (("--out", out), ("--workers", workers), ("--seeds", seeds), ("--shard", shard)):
        if value is not None:
            args += [flag, os.fspath(value) if flag == "--out" else str(value)]
    if retry_failed:
        args.append("--retry-failed")
    directory = os.fspath(out) if out is not None else None
    with tempfile.TemporaryFile("w+", encoding="utf-8") as stderr:  # a file: a chatty child never blocks on it
        with subprocess.Popen(args, stdout=subprocess.PIPE, stderr=stderr, text=True) as process:
            for line in process.stdout:
                if not quiet:
                    print(line, end="", flush=True)
                found = re.match(r"report: (.*)/report\.html |shard \S+ complete in (.*); ", line)
                if found and directory is None:  # the experiment's default, results/runs/NAME
                    directory = found.group(1) or found.group(2)
        stderr.seek(0)
        errors = [line for line in stderr.read().splitlines() if line.strip()]
    if process.returncode == 2:
        last = errors[-1] if errors else ""
        raise Error(last[len("plga-bench: "):] if last.startswith("plga-bench: ") else last)
    if process.returncode != 0 or directory is None:
        raise RuntimeError("plga-bench run exited with %d: %s" % (process.returncode, errors[-1] if errors else ""))
    summary = os.path.join(directory, "summary.json")
    if shard is not None:
        return {"out": directory, "summary": None}
    with open(summary, encoding="utf-8") as f:
        return {"out": directory, "summary": json.load(f)}


def _answer_items(experiment, policies, seeds, shard, out, retry_failed):
    """Judge each policy on its method's items of this shard and write their answers files. An item the run
    directory already holds a record of keeps its answers: if the policy now answers it otherwise, nothing
    is written and Error says so (the record would no longer be the policy's)."""
    if not isinstance(policies, dict):
        raise Error("run: policies must be a dict {external method name: policy}")
    found = _core.external_items(experiment, seeds, shard)
    for name, policy in policies.items():
        if not isinstance(name, str) or name not in found["methods"]:
            raise Error("run: policies: %r names no external method of %s; allowed: %s"
                        % (name, experiment, ", ".join(found["methods"]) or "none (the file has no external: block)"))
        if not callable(policy):
            raise Error("run: policies: %s must be callable (obs -> action)" % name)
    directory = out if out is not None else os.path.join("results", "runs", found["name"])
    writes, conflicts = [], []
    for item in found["items"]:
        if item["method"] not in policies:
            continue
        env = Env._of(_core.item_env(experiment, seeds, item["id"]))
        judged = _judge(env, policies[item["method"]], item["method"])
        before = _read_json(item["answers"])
        if _executed(before) == _executed(judged):
            continue
        if not _needs_run(os.path.join(directory, "items", item["id"] + ".json"), retry_failed):
            conflicts.append(item["id"])
        writes.append((item["answers"], judged))
    if conflicts:
        raise Error("run: policies: the answers of %d items differ from those their records in %s were made from "
                    "(first: %s); give another out=, or remove those records to judge the policy anew there"
                    % (len(conflicts), directory, conflicts[0]))
    for path, judged in writes:
        _write_json(path, judged)


def _executed(answers):  # what a run executes of an answers file (harness/external.cpp's digest)
    if not isinstance(answers, dict) or not isinstance(answers.get("tests"), list):
        return None
    return [t.get("answer") if isinstance(t, dict) else t for t in answers["tests"]]


def _read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _needs_run(record, retry_failed):  # as the runner decides it
    done = _read_json(record)
    return not isinstance(done, dict) or (retry_failed and done.get("error") is not None)


def _seed(seed):
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2 ** 64:
        raise Error("seed must be an int in 0..2^64-1, got %r" % (seed,))
    return seed


def _failed(context, why):
    why = why.encode("utf-8", "replace")[:500].decode("utf-8", "ignore")  # lone surrogates replaced, cut whole
    return {"context": context, "answer": None, "action": [], "success": False, "outcome": why}


def _line(e):
    text = str(e).splitlines()
    return text[0] if text else type(e).__name__
