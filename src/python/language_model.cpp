// plga_bench._core's language-model side: a Python object as the suite's LanguageModel, and train_eval
// with it (or a built-in backend) through the suite's prompts, parsers, cache and records.
#include <pybind11/pybind11.h>

#include <algorithm>
#include <optional>

#include "abstraction/human.hpp"
#include "config/participants.hpp"
#include "core/error.hpp"
#include "harness/train_eval.hpp"
#include "lm/backends.hpp"
#include "lm/cache.hpp"
#include "lm/openai.hpp"
#include "python/bindings.hpp"

using namespace pybind11::literals;

namespace plga::python {
namespace {

constexpr std::size_t kMaxReplyBytes = 1 << 20;

// An object with complete(messages) -> str, where messages is a list of {"role", "content"} dicts. What it
// raises or returns wrongly is a failed call (a recorded failure), never a crash.
class PythonModel : public lm::LanguageModel {
 public:
  // the name is part of every cache key: a str the object states, or its class's qualified name
  PythonModel(py::object object, bool cached) : object_(std::move(object)) {
    if (!py::hasattr(object_, "complete")) throw UserError("lm: the object has no complete(messages) method");
    if (py::hasattr(object_, "model")) {
      name_ = text_of(object_.attr("model"), "lm: its `model` attribute");
    } else if (cached) {
      throw UserError("lm: with a cache, the object needs a `model` attribute (a str naming the model in cache keys)");
    } else {
      const py::handle type = py::type::of(object_);
      name_ = text_of(type.attr("__module__"), "lm: its class's module") + "." +
              text_of(type.attr("__qualname__"), "lm: its class");
    }
    if (name_.empty() || name_.size() > 200) throw UserError("lm: its model name must be 1..200 characters");
  }
  /// Ctrl-C (or SystemExit) inside complete(): the call fails so the work item ends, then train_eval raises it.
  std::optional<py::error_already_set> interrupt;
  std::string backend() const override { return "python"; }
  std::string model() const override { return name_; }
  lm::Outcome complete(const lm::Request& request) override {
    py::list messages;
    for (const auto& m : request.messages) messages.append(py::dict("role"_a = m.role, "content"_a = m.content));
    if (interrupt) return failed("interrupted", "interrupted");
    try {
      const py::object out = object_.attr("complete")(messages);
      lm::Reply reply;
      reply.text = text_of(out, "complete()'s reply");
      reply.model = name_;
      if (reply.text.size() > kMaxReplyBytes) return failed("too_large", "complete() returned more than 1 MiB");
      return lm::Outcome::success(std::move(reply));
    } catch (const UserError& e) {
      return failed("body", e.what());
    } catch (py::error_already_set& e) {
      if (e.matches(PyExc_KeyboardInterrupt) || e.matches(PyExc_SystemExit)) {
        interrupt = std::move(e);
        return failed("interrupted", "interrupted");
      }
      return failed("python", "complete() raised " + redacted(e.what()));
    }
  }

 private:
  // the exception's first line, bounded, every URL in it without credentials or query (a client's error
  // may quote the URL it called, key included)
  static std::string redacted(const std::string& what) {
    std::string line = what.substr(0, what.find('\n')).substr(0, 300), out;
    std::size_t at = 0;
    while (at < line.size()) {
      const std::size_t url = line.find("://", at);
      if (url == std::string::npos) break;
      std::size_t start = line.find_last_of(" '\"(<", url);
      start = start == std::string::npos ? 0 : start + 1;
      start = std::max(start, at);
      std::size_t end = line.find_first_of(" '\")>", url);
      if (end == std::string::npos) end = line.size();
      out += line.substr(at, start - at) + lm::url_without_credentials(line.substr(start, end - start));
      at = end;
    }
    return out + line.substr(std::min(at, line.size()));
  }
  static lm::Outcome failed(const std::string& kind, const std::string& message) {
    return lm::Outcome::failed(lm::Failure{kind, message, 0, 1});
  }
  py::object object_;
  std::string name_;
};

std::unique_ptr<lm::LanguageModel> model_of(const py::object& lm, const Scenario& scenario, const std::string& cache) {
  if (py::isinstance<py::str>(lm)) {
    lm::BackendSpec spec;
    spec.backend = lm.cast<std::string>();
    spec.cache = cache;
    lm::validate(spec, "lm");
    const lm::GroundTruth truth = harness::ground_truth(scenario);
    return lm::make_model(spec, &truth);
  }
  std::unique_ptr<lm::LanguageModel> model = std::make_unique<PythonModel>(lm, !cache.empty());
  if (cache.empty()) return model;
  return std::make_unique<lm::CachedModel>(std::move(model), cache);
}

}  // namespace

py::dict train_eval(const std::string& name, const std::string& method, std::uint64_t seed,
                    const std::string& participant, const py::object& lm, const std::string& head, int epochs,
                    const std::string& cache) {
  const Scenario scenario = load_scenario(name, participant);
  harness::TrainEvalConfig config;
  config.method = abstraction::parse_method(method);
  config.seed = seed;
  const auto& heads = harness::head_names();
  const auto at = std::find(heads.begin(), heads.end(), head);
  if (at == heads.end()) throw UserError("head '" + head + "' is not a head; allowed: " + join_allowed(heads));
  config.head = static_cast<harness::Head>(at - heads.begin());
  if (epochs != -1) {
    if (epochs < 0 || epochs > 1000000)
      throw UserError("epochs " + std::to_string(epochs) + " is out of range; allowed: 0..1000000");
    config.train.epochs = epochs;
  }
  const auto model = model_of(lm, scenario, cache);
  const auto human = abstraction::simulated_human(scenario, Participants::standard());
  const harness::TrainEvalResult r = harness::train_eval(scenario, config, *model, human.get());
  lm::LanguageModel* inner = model.get();
  if (auto* cached = dynamic_cast<lm::CachedModel*>(inner)) inner = &cached->inner();
  if (auto* python = dynamic_cast<PythonModel*>(inner); python && python->interrupt) {
    python->interrupt->restore();
    throw py::error_already_set();
  }
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C during the C++ stages
  return py::dict("record"_a = to_python(r.record), "timing"_a = to_python(r.timing));
}

}  // namespace plga::python
