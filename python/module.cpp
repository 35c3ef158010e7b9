// couplet._couplet: the CLI's commands called in-process (same code, same messages, their JSON
// output handed to couplet/__init__.py), and trace.jsonl read through host/trace as dicts.
#include <iostream>
#include <mutex>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "couplet/version.h"
#include "host/cli/command.h"
#include "host/trace/parse.h"
#include "host/trace/write.h"
#include "host/util/error.h"

namespace py = pybind11;

namespace {

// What a command printed and the exit code it returned.
struct Outcome {
  int code = 0;
  std::string out;
  std::string err;
};

// Sends std::cout and std::cerr into strings while it lives. The streams are process-wide, so
// one command runs at a time.
class Capture {
 public:
  Capture() : cout_(std::cout.rdbuf(out_.rdbuf())), cerr_(std::cerr.rdbuf(err_.rdbuf())) {}
  ~Capture() {
    std::cout.rdbuf(cout_);
    std::cerr.rdbuf(cerr_);
  }
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  [[nodiscard]] std::string out() const { return out_.str(); }
  [[nodiscard]] std::string err() const { return err_.str(); }

 private:
  std::ostringstream out_, err_;
  std::streambuf* cout_;
  std::streambuf* cerr_;
};

std::mutex& command_mutex() {
  static std::mutex m;
  return m;
}

// Writes what a command printed to stderr (its warnings) to Python's sys.stderr.
void forward_stderr(const std::string& text) {
  if (text.empty()) return;
  py::gil_scoped_acquire gil;
  py::module_::import("sys").attr("stderr").attr("write")(text);
}

const couplet::cli::Command& find_command(const std::string& name) {
  for (const auto& c : couplet::cli::commands())
    if (name == c.name) return c;
  throw couplet::UserError("unknown command '" + name + "'");
}

// Runs `couplet NAME ARGS...` as main() does, without its catch-all: a UserError or an
// Infeasible reaches Python as couplet.Error / couplet.Infeasible with the CLI's message.
Outcome run_command(const std::string& name, const std::vector<std::string>& args) {
  const couplet::cli::Command& command = find_command(name);
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(command_mutex());
  Outcome o;
  std::string err;
  try {
    Capture capture;
    try {
      o.code = command.run(args);
    } catch (...) {
      err = capture.err();
      throw;
    }
    o.out = capture.out();
    o.err = capture.err();
  } catch (const nlohmann::json::exception& e) {
    forward_stderr(err);
    throw couplet::UserError(std::string("invalid JSON: ") + e.what());
  } catch (...) {
    forward_stderr(err);
    throw;
  }
  forward_stderr(o.err);
  return o;
}

py::object to_python(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& v : j) out.append(to_python(v));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = to_python(v);
      return out;
    }
    default:
      throw couplet::UserError("a JSON value Python cannot hold");
  }
}

// Every line of the trace at `path`, validated by the one trace reader, as written.
py::list read_trace(const std::string& path) {
  std::vector<couplet::trace::Event> events;
  {
    py::gil_scoped_release release;
    events = couplet::trace::read_trace(path);
  }
  py::list out;
  for (const auto& e : events) out.append(to_python(couplet::trace::to_json(e)));
  return out;
}

}  // namespace

PYBIND11_MODULE(_couplet, m) {
  m.doc() = "couplet's commands in-process; see the couplet package";
  static py::exception<couplet::UserError> error(m, "Error", PyExc_ValueError);
  static py::exception<couplet::Infeasible> infeasible(m, "Infeasible", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const couplet::Infeasible& e) {
      infeasible(e.what());
    } catch (const couplet::UserError& e) {
      error(e.what());
    }
  });
  m.attr("version") = couplet::kVersion;
  m.def(
      "command_names",
      [] {
        std::vector<std::string> names;
        for (const auto& c : couplet::cli::commands()) names.emplace_back(c.name);
        return names;
      },
      "The commands of `couplet --help`.");
  m.def(
      "run_command",
      [](const std::string& name, const std::vector<std::string>& args) {
        const Outcome o = run_command(name, args);
        return py::make_tuple(o.code, py::bytes(o.out), o.err);
      },
      py::arg("name"), py::arg("args"),
      "Runs `couplet NAME ARGS...` in this process: (exit code, stdout bytes, stderr text).");
  m.def("read_trace", &read_trace, py::arg("path"),
        "The events of a trace.jsonl as dicts, each line checked against the trace format.");
}
