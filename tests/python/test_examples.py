"""examples/ run as a user runs them, on small settings: a PyTorch CNN trained on exported masks and judged
by the suite, and a language model of the user's own over HTTP to a real server on 127.0.0.1."""
import json
import os
import re
import subprocess
import sys
import threading
from http.server import BaseHTTPRequestHandler, HTTPServer

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples")


def run_example(name, *args):
    done = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *args], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    return done.stdout


def success_of(output):
    return float(re.search(r"test success ([0-9.]+)", output).group(1))


def test_a_torch_cnn_on_plga_masks_solves_ripe_and_on_lga_masks_does_not_always():
    relevant = run_example("train_cnn_on_masks.py", "ripe", "--features", "relevant", "--epochs", "150")
    language = run_example("train_cnn_on_masks.py", "ripe", "--features", "language", "--epochs", "150")
    # with the preference's mask only the ripe fruit is shown; with the command's, ripe and unripe look alike
    assert success_of(relevant) == 1.0, relevant
    assert success_of(language) < 1.0, language


class KeywordChat(BaseHTTPRequestHandler):
    """An OpenAI-compatible chat endpoint that answers yes when the question names a fruit."""
    requests = []

    def do_POST(self):
        body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        KeywordChat.requests.append(body)
        question = body["messages"][-1]["content"].lower()
        text = "Yes" if any(w in question for w in ("tomato", "banana", "peach", "apple", "pepper")) else "No"
        reply = json.dumps({"choices": [{"message": {"role": "assistant", "content": text}}]}).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(reply)))
        self.end_headers()
        self.wfile.write(reply)

    def log_message(self, *args):
        pass


def test_a_users_language_model_over_http_drives_lga(tmp_path):
    server = HTTPServer(("127.0.0.1", 0), KeywordChat)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        url = "http://127.0.0.1:%d/v1" % server.server_port
        out = run_example("custom_language_model.py", "ripe", "--method", "lga", "--url", url, "--model", "keyword-1",
                          "--epochs", "5", "--cache", str(tmp_path / "cache"))
    finally:
        server.shutdown()
        server.server_close()
    assert "ripe lga with keyword-1" in out and "'tomato'" in out and "'banana'" in out, out
    assert KeywordChat.requests and all(r["model"] == "keyword-1" and r["temperature"] == 0 for r in KeywordChat.requests)
    # a dead endpoint: the item is a recorded failure, and the example says so
    dead = subprocess.run([sys.executable, os.path.join(EXAMPLES, "custom_language_model.py"), "ripe", "--method", "lga",
                           "--url", url, "--epochs", "1"], capture_output=True, text=True, timeout=600)
    assert dead.returncode == 1 and "recorded failure" in dead.stdout and "URLError" in dead.stdout, dead.stdout
