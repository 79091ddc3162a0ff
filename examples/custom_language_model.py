"""Your own language model in PLGA's loop: any object with complete(messages) -> str. This one talks to an
OpenAI-compatible chat endpoint with nothing but the standard library (a local llama.cpp or vLLM server, or
any client library in its place); the built-in methods use it through the suite's prompts, parsers,
response cache and records (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/custom_language_model.py ripe \
        --url http://127.0.0.1:8080/v1 --model my-model --cache results/mine/cache
The API key, if the server needs one, comes from the environment variable --key-env names (never a flag).
"""
import argparse
import json
import os
import urllib.request

import plga_bench


class ChatEndpoint:
    """complete(messages) -> the reply's text, from POST {url}/chat/completions."""

    def __init__(self, url, model, key_env, timeout=60):
        self.url = url.rstrip("/") + "/chat/completions"
        self.model = model  # names the model in records and cache keys
        self._key = os.environ.get(key_env, "") if key_env else ""
        self._timeout = timeout

    def complete(self, messages):
        body = json.dumps({"model": self.model, "messages": messages, "temperature": 0}).encode()
        headers = {"Content-Type": "application/json"}
        if self._key:
            headers["Authorization"] = "Bearer " + self._key
        request = urllib.request.Request(self.url, data=body, headers=headers, method="POST")
        with urllib.request.urlopen(request, timeout=self._timeout) as reply:  # raises: a recorded failure
            return json.load(reply)["choices"][0]["message"]["content"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="ripe")
    parser.add_argument("--method", default="plga", choices=["lga", "plga", "active_plga"])
    parser.add_argument("--url", required=True)
    parser.add_argument("--model", default="local-model")
    parser.add_argument("--key-env", default="")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--epochs", type=int, default=None)
    parser.add_argument("--cache", default=None)
    args = parser.parse_args()
    model = ChatEndpoint(args.url, args.model, args.key_env)
    out = plga_bench.train_eval(args.scenario, args.method, seed=args.seed, lm=model, epochs=args.epochs, cache=args.cache)
    record = out["record"]
    if record["error"]:
        print("%s %s: recorded failure: %s" % (args.scenario, args.method, record["error"]))
        return 1
    inference = record["abstraction"].get("inference") or {}
    print("%s %s with %s: preference %r, relevant %s, test success %.2f" % (
        args.scenario, args.method, args.model, inference.get("top", ""),
        record["abstraction"]["relevant"], record["success_rate"]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
