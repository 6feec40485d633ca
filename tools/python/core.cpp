// spinfin._core: the pybind11 extension behind the Python package spinfin (tools/python/spinfin).
// It runs the command line's own code in process: the one-point commands through their CLI11
// registrations (the same options, ranges, messages and JSON), fly through cli::fly_scenario,
// study and optimize through the studies/ runners. Results cross as JSON text (shortest
// round-trip numbers, so Python reads the very doubles the CLI prints); spinfin/__init__.py
// turns them into dicts, numpy arrays and DataFrames.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "studies/aggregate/outcome_trust.hpp"
#include "studies/optimize/run_optimization.hpp"
#include "studies/run/progress.hpp"
#include "studies/run/runner.hpp"
#include "studies/scenario/flight_scenario.hpp"
#include "studies/spec/file_kind.hpp"
#include "studies/spec/json_file.hpp"
#include "studies/spec/notice.hpp"
#include "studies/spec/spec.hpp"
#include "tools/spinfin/cli_common.hpp"
#include "tools/spinfin/fly_run.hpp"
#include "tools/spinfin/run_answer.hpp"
#include "tools/python/plain_csv.hpp"

namespace py = pybind11;
using namespace spinfin;

namespace {

// An input named by a path, or given as JSON text (Python passes a dict as json.dumps text).
struct Source {
  std::string path_or_text;
  bool is_text = false;
  std::string name;  // how messages name a text input, e.g. "<dict>"
};

// The document of a text input, checked as the CLI checks a file; relative "$file" paths resolve
// against the current directory.
nlohmann::json document_of(const Source& s, studies::FileKind kind) {
  nlohmann::json doc = studies::parse_json_text(s.path_or_text, s.name, "");
  studies::require_file_kind(doc, kind, s.name);
  return doc;
}

// A scenario given as text, its messages prefixed with its name as load_flight_scenario prefixes
// a file's path.
studies::FlightScenario scenario_of_text(const Source& src) {
  const nlohmann::json doc = document_of(src, studies::FileKind::scenario);
  try {
    return studies::parse_flight_scenario(doc, ".");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(src.name + ": " + e.what());
  }
}

// C++ errors as Python exceptions, with the CLI's one-line message: bad input (the CLI's exit 2)
// ValueError, file and write errors OSError, anything else RuntimeError.
template <class F>
auto translating_errors(F&& work) -> decltype(work()) {
  try {
    return work();
  } catch (const py::error_already_set&) {
    throw;
  } catch (const CLI::ParseError& e) {
    throw py::value_error(cli::error_line(e.what()));
  } catch (const std::invalid_argument& e) {
    throw py::value_error(cli::error_line(e.what()));
  } catch (const std::system_error& e) {  // std::filesystem_error, std::ios_base::failure included
    PyErr_SetString(PyExc_OSError, cli::error_line(e.what()).c_str());
    throw py::error_already_set();
  } catch (const WriteError& e) {  // a full disk, a read-only folder: earlier files are intact
    PyErr_SetString(PyExc_OSError, cli::error_line(e.what()).c_str());
    throw py::error_already_set();
  } catch (const std::exception& e) {
    throw std::runtime_error(cli::error_line(e.what()));
  }
}

// Runs `work` on its own thread with the GIL released, while this (Python's main) thread checks
// for signals every 50 ms: Ctrl-C sets `cancel` (the runner stops starting chunks and writes
// those in flight), waits for the work to end and raises KeyboardInterrupt. An exception of the
// work (or of a Python progress callback it called) is raised here.
template <class F>
void run_interruptibly(F&& work, std::atomic<bool>& cancel) {
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr error;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(m);
    done = true;
    cv.notify_one();
  });
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::unique_lock<std::mutex> lock(m);
    while (!done) {
      if (cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
      if (interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) {  // KeyboardInterrupt (or a handler's exception) now pending
          interrupted = true;
          cancel.store(true);
        }
      }
      lock.lock();
    }
  }
  worker.join();
  if (interrupted) {
    // The pending exception (KeyboardInterrupt) is raised, the rows so far are on disk.
    try {
      if (error) std::rethrow_exception(error);
    } catch (const studies::Interrupted&) {
    } catch (...) {
    }
    throw py::error_already_set();
  }
  if (error) std::rethrow_exception(error);
}

// Progress of a study: a Python callable(done, total, failed) called from the runner's in-order
// stage (with the GIL taken); an exception in it stops the study like Ctrl-C and is raised.
class CallbackProgress final : public studies::ProgressSink {
 public:
  CallbackProgress(py::function f, std::atomic<bool>& cancel) : f_(std::move(f)), cancel_(cancel) {}
  void start(std::uint64_t total, std::uint64_t done) override {
    total_ = total;
    call(done, 0);
  }
  void update(std::uint64_t done, std::uint64_t failed) override { call(done, failed); }
  void finish(std::uint64_t done, std::uint64_t failed) override { call(done, failed); }
  std::exception_ptr error;

 private:
  void call(std::uint64_t done, std::uint64_t failed) {
    if (error) return;
    py::gil_scoped_acquire acquire;
    try {
      f_(done, total_, failed);
    } catch (py::error_already_set&) {
      error = std::current_exception();
      cancel_.store(true);
    }
  }
  py::function f_;
  std::atomic<bool>& cancel_;
  std::uint64_t total_ = 0;
};

// The same for an optimization: callable(evaluations, budget, best_feasible or None).
class CallbackOptimizeProgress final : public studies::OptimizeProgress {
 public:
  explicit CallbackOptimizeProgress(py::function f) : f_(std::move(f)) {}
  void start(std::uint64_t budget, std::uint64_t /*replayable*/) override { budget_ = budget; }
  void update(std::uint64_t done, std::uint64_t /*replayed*/, std::optional<double> best) override { call(done, best); }
  void finish(std::uint64_t done, std::uint64_t /*replayed*/, std::optional<double> best) override { call(done, best); }
  std::exception_ptr error;

 private:
  void call(std::uint64_t done, std::optional<double> best) {
    if (error) return;
    py::gil_scoped_acquire acquire;
    try {
      f_(done, budget_, best ? py::object(py::float_(*best)) : py::object(py::none()));
    } catch (py::error_already_set&) {
      error = std::current_exception();
    }
  }
  py::function f_;
  std::uint64_t budget_ = 0;
};

void capture_json(const nlohmann::ordered_json& j, void* context) { *static_cast<std::string*>(context) = j.dump(); }

// One-point command `args[0]` with its CLI options: the JSON text the CLI prints.
std::string run_point(const std::vector<std::string>& args) {
  return translating_errors([&] {
    CLI::App app{"spinfin"};
    app.require_subcommand(1);
    for (cli::Registration reg : {cli::register_shock, cli::register_expansion, cli::register_cone, cli::register_atmosphere,
                                  cli::register_crossflow, cli::register_body, cli::register_fins})
      reg(app);
    std::vector<const char*> argv{"spinfin"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    std::string out;
    struct SinkScope {
      explicit SinkScope(std::string* o) { cli::set_json_sink(capture_json, o); }
      ~SinkScope() { cli::set_json_sink(nullptr, nullptr); }
    } scope(&out);
    app.parse(static_cast<int>(argv.size()), argv.data());  // with the GIL: the sink is one global
    return out;
  });
}

// spinfin fly: the summary JSON text; trajectory.csv and summary.json written into out_dir.
std::string fly(const Source& src, const std::string& out_dir, const std::string& cache_dir, bool no_cache, bool force,
                int threads, bool quiet) {
  return translating_errors([&] {
    const studies::FlightScenario s = src.is_text ? scenario_of_text(src) : studies::load_flight_scenario(src.path_or_text);
    cli::FlyRun run;
    run.out_dir = out_dir;
    run.cache_dir = cache_dir;
    run.no_cache = no_cache;
    run.force = force;
    run.threads = threads;
    run.quiet = quiet;
    nlohmann::ordered_json summary;
    {
      py::gil_scoped_release release;
      summary = cli::fly_scenario(s, run);
    }
    if (!quiet) std::fprintf(stderr, "%s\n", cli::flight_answer_line(summary).c_str());
    return summary.dump();
  });
}

py::dict study(const Source& src, const std::string& out_dir, int threads, bool resume, const std::string& shard,
               bool quiet, double cache_cap_mb, std::optional<py::function> progress_callback) {
  return translating_errors([&] {
    const studies::Study st = src.is_text ? [&] {
      studies::ParseOptions o;
      return studies::parse_study(document_of(src, studies::FileKind::study), o);
    }()
                                          : studies::load_study(src.path_or_text);
    if (studies::notices_enabled())
      for (const std::string& n : st.notices) std::fprintf(stderr, "spinfin study: note: %s\n", n.c_str());
    if (studies::notices_enabled() && !quiet)
      for (const std::string& w : st.warnings) std::fprintf(stderr, "spinfin study: warning: %s\n", w.c_str());
    std::atomic<bool> cancel{false};
    studies::RunOptions run;
    run.threads = threads;
    run.resume = resume;
    run.shard = studies::Shard::parse(shard);
    run.out_dir = out_dir;
    run.cache_byte_cap = static_cast<std::size_t>(cache_cap_mb * 1048576.0);
    run.cancel = &cancel;
    const bool outcomes =
        studies::UntrustedCounter(st.evaluator ? st.evaluator->outputs() : std::vector<studies::OutputColumn>{}, st.output_indices)
            .counts_outcomes();
    std::unique_ptr<studies::ProgressSink> sink;
    CallbackProgress* callback = nullptr;
    if (progress_callback) {
      auto c = std::make_unique<CallbackProgress>(*progress_callback, cancel);
      callback = c.get();
      sink = std::move(c);
    } else {
      sink = studies::make_stderr_progress(quiet, outcomes);
    }
    studies::RunSummary s;
    try {
      run_interruptibly([&] { s = studies::run_study(st, run, *sink); }, cancel);
    } catch (const studies::Interrupted&) {
      if (callback && callback->error) std::rethrow_exception(callback->error);
      throw;
    }
    if (callback && callback->error) std::rethrow_exception(callback->error);
    if (!quiet) cli::print_study_answer(out_dir, st, s, run.shard.sharded());
    py::dict d;
    d["rows"] = s.total;
    d["resumed"] = s.resumed;
    d["evaluated"] = s.evaluated;
    d["not_ok"] = s.not_ok;
    d["counts_outcomes"] = s.counts_outcomes;
    d["seconds"] = s.seconds;
    return d;
  });
}

py::dict optimize(const Source& src, const std::string& out_dir, int threads, bool resume, bool quiet,
                  std::optional<py::function> progress_callback) {
  return translating_errors([&] {
    const studies::OptimizationSpec spec = src.is_text
                                               ? studies::parse_optimization(document_of(src, studies::FileKind::optimization), ".")
                                               : studies::load_optimization(src.path_or_text);
    studies::OptimizeOptions run;
    run.threads = threads;
    run.out_dir = out_dir;
    run.resume = resume;
    std::unique_ptr<studies::OptimizeProgress> sink;
    CallbackOptimizeProgress* callback = nullptr;
    if (progress_callback) {
      auto c = std::make_unique<CallbackOptimizeProgress>(*progress_callback);
      callback = c.get();
      sink = std::move(c);
    } else {
      sink = studies::make_stderr_optimize_progress(quiet);
    }
    std::atomic<bool> cancel{false};  // the optimizer has no cancel hook: Ctrl-C is raised when it ends
    studies::OptimizeSummary s;
    run_interruptibly([&] { s = studies::run_optimization(spec, run, *sink); }, cancel);
    if (callback && callback->error) std::rethrow_exception(callback->error);
    if (!quiet) cli::print_optimize_answer(out_dir, s);
    py::dict d;
    d["evaluations"] = s.evaluations;
    d["replayed"] = s.replayed;
    d["feasible"] = s.feasible;
    d["best_objective"] = s.best_objective;
    d["seconds"] = s.seconds;
    d["certified"] = s.certified ? py::object(py::bool_(*s.certified)) : py::object(py::none());
    d["verdict"] = s.verdict;
    d["answer"] = s.answer;
    return d;
  });
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "spinfin's C++ engine in process (use the package spinfin, not this module)";
  py::class_<Source>(m, "Source")
      .def(py::init([](std::string path_or_text, bool is_text, std::string name) {
             return Source{std::move(path_or_text), is_text, std::move(name)};
           }),
           py::arg("path_or_text"), py::arg("is_text"), py::arg("name"));
  m.def("run_point", &run_point, py::arg("args"), "a one-point command with CLI options: its JSON text");
  m.def("fly", &fly, py::arg("source"), py::arg("out_dir"), py::arg("cache_dir"), py::arg("no_cache"), py::arg("force"),
        py::arg("threads"), py::arg("quiet"), "one flight into out_dir: the summary JSON text");
  m.def("study", &study, py::arg("source"), py::arg("out_dir"), py::arg("threads"), py::arg("resume"), py::arg("shard"),
        py::arg("quiet"), py::arg("cache_cap_mb"), py::arg("progress"), "a study into out_dir: the run's counts");
  m.def("read_plain_csv", &spinfin::python::read_plain_csv, py::arg("data"), "a CSV's bytes without quotes as {column: values} typed as pandas types them");
  m.def("optimize", &optimize, py::arg("source"), py::arg("out_dir"), py::arg("threads"), py::arg("resume"),
        py::arg("quiet"), py::arg("progress"), "an optimization into out_dir: its summary");
}
