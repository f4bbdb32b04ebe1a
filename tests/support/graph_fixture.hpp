// Graph-level test support: load a YAML graph (text or file), run it, get the logged
// signals back as columns.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pneuma/runtime/graph.hpp"
#include "pneuma/runtime/logger.hpp"
#include "pneuma/runtime/runner.hpp"

namespace pneuma::testing {

/// Built with AddressSanitizer (the asan preset): its shadow memory needs an address
/// space no limit allows, and it multiplies memory use; tests skip memory bounds then.
#if defined(__SANITIZE_ADDRESS__)  // gcc's macro
#define PNEUMA_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)  // clang's test
#define PNEUMA_TEST_SANITIZED 1
#endif
#endif
#ifdef PNEUMA_TEST_SANITIZED
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

struct Run {
  std::vector<double> t;
  std::map<std::string, std::vector<double>> columns;
  RunResult result;
  /// Throws std::out_of_range naming the column when it was not logged.
  const std::vector<double>& column(const std::string& name) const;
  /// Value of a column at the sample nearest to time t_s.
  double at(const std::string& name, double t_s) const;
};

/// The plugin folder of this build (tests do not rely on the environment).
LoadOptions test_options(LoadOptions o = {});

/// Loads a graph from text; throws GraphError listing the diagnostics.
std::unique_ptr<Graph> load_yaml(const std::string& text, LoadOptions o = {});
/// configs/control/servo_conventional.yaml activated and run 1500 ticks, into contact: the
/// graph the swap tests and bench_swap replace its impedance controller in.
std::unique_ptr<Graph> servo_in_contact();

/// Loads and runs `text` for its duration (or `seconds` when > 0), logging what its
/// log section names (default: every output).
Run run_yaml(const std::string& text, double seconds = 0.0, LoadOptions o = {});
Run run_file(const std::string& path, double seconds = 0.0, LoadOptions o = {});
Run run_graph(Graph& g, double seconds);

/// `build/bin/pneuma ARGS` as a user runs it: exit code and stdout + stderr.
struct CliResult {
  int code = -1;
  std::string out;
};
CliResult pneuma_cmd(const std::string& args);
/// The same under `timeout` and a limit on the address space: a case that would hang or
/// grow without end fails the test instead of taking the machine.
CliResult pneuma_cmd_limited(const std::string& args, int timeout_s = 20, int max_mb = 2048);

/// The pneuma executable the CLI tests run: $PNEUMA_TEST_EXE when set (to try the tests
/// on another build, e.g. main's), else this build's bin/pneuma.
std::string pneuma_exe();

/// Starts `pneuma ARGS...` with stdout and stderr into `out_file`; returns its pid.
int spawn_pneuma(const std::vector<std::string>& args, const std::string& out_file);
/// Waits for `pid` at most `timeout_s` (then kills it with SIGKILL): its exit code, or
/// −(the signal) when a signal ended it.
int wait_pneuma(int pid, double timeout_s);

/// The whole of a file ("" when it cannot be read).
std::string file_text(const std::string& path);

/// A fresh empty folder TMPDIR/pneuma_NAME_PID (removed first if it exists).
std::filesystem::path scratch_dir(const std::string& name);

/// A graph of a basic.constant feeding a chain of n basic.gain blocks.
std::string gain_chain_yaml(int n);

/// The diagnostics of loading `text` ("line:col: message" strings; empty = valid).
std::vector<Diagnostic> check_yaml(const std::string& text, LoadOptions o = {});
std::vector<Diagnostic> check_file(const std::string& path, LoadOptions o = {});

}  // namespace pneuma::testing
