// What the fuzz harnesses of tests/fuzz share (docs/fuzzing.md):
//   - a private folder for the files an input is made of (mkdtemp under $TMPDIR, which the
//     fuzz tests point into the build tree), removed when the process exits normally;
//   - inputs of several files: the text up to the first line "#%file NAME" is the main file,
//     each such line starts another file NAME in the same folder, and a line "#%set K=V"
//     anywhere is an override as `--set K=V` gives it (both are YAML comments, so a seed
//     stays a readable graph, test file or job file);
//   - the line between a documented error and a finding: pneuma reports bad input as a
//     std::runtime_error (InputError, GraphError, ...) or as diagnostics, each with a message
//     and a place. A std::logic_error (out_of_range from .at(), invalid_argument from stoi,
//     length_error), an empty message, a diagnostic without a file, or a failure without any
//     diagnostic is a finding: the harness aborts, and libFuzzer keeps the input. Crashes,
//     sanitizer reports, exceptions of other types (they reach std::terminate), hangs
//     (-timeout) and unbounded memory (-rss_limit_mb, -malloc_limit_mb) are findings by
//     themselves.
#pragma once

#include <dlfcn.h>
#include <stdlib.h>
#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pneuma/base/diagnostics.hpp"
#ifdef PNEUMA_FUZZ_BASIC_PLUGIN
#include "pneuma/runtime/graph.hpp"
#endif

namespace pneuma::fuzz {

namespace fs = std::filesystem;

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "FUZZ FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

/// With PNEUMA_FUZZ_VERBOSE set, what an input was refused for goes to stderr (to check
/// that a seed is read as intended: PNEUMA_FUZZ_VERBOSE=1 fuzz_NAME corpus/NAME/FILE).
inline void note(const std::string& what) {
  static const bool verbose = std::getenv("PNEUMA_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "%s\n", what.c_str());
}

/// The process's private folder, made on first use and removed at a normal exit.
inline const fs::path& temp_dir() {
  static const fs::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string t = std::string(tmp && *tmp ? tmp : "/tmp") + "/pneuma-fuzz-XXXXXX";
    if (::mkdtemp(t.data()) == nullptr) finding("mkdtemp failed for " + t);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(temp_dir(), ec);
    });
    return fs::path(t);
  }();
  return dir;
}

struct Parts {
  std::vector<std::pair<std::string, std::string>> files;  ///< name, text; the main file first
  std::vector<std::string> sets;
};

/// A file name of the container: letters, digits, '_', '-', '.', not starting with '.'.
inline bool plain_name(std::string_view n) {
  if (n.empty() || n.size() > 40 || n.front() == '.') return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

/// Splits an input into files and overrides (at most 8 files and 16 overrides; a line
/// "#%file" with a name that is not plain stays text of the file it is in).
inline Parts split(std::string_view data, const std::string& main_name) {
  Parts p;
  p.files.push_back({main_name, ""});
  std::size_t pos = 0;
  while (pos < data.size()) {
    std::size_t end = data.find('\n', pos);
    const std::size_t next = end == std::string_view::npos ? data.size() : end + 1;
    std::string_view line = data.substr(pos, (end == std::string_view::npos ? data.size() : end) - pos);
    if (line.substr(0, 7) == "#%file " && p.files.size() < 8 && plain_name(line.substr(7)) &&
        line.substr(7) != main_name) {
      p.files.push_back({std::string(line.substr(7)), ""});
    } else if (line.substr(0, 6) == "#%set " && p.sets.size() < 16) {
      p.sets.emplace_back(line.substr(6));
      p.files.back().second.append(data.substr(pos, next - pos));  // the file keeps its lines
    } else {
      p.files.back().second.append(data.substr(pos, next - pos));
    }
    pos = next;
  }
  return p;
}

/// Writes the parts into `dir`, emptied first (a later file of the same name wins).
inline void write_parts(const fs::path& dir, const Parts& p) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  for (const auto& [name, text] : p.files) {
    std::ofstream f(dir / name, std::ios::binary | std::ios::trunc);
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!f) finding("cannot write " + (dir / name).string());
  }
}

/// An exception pneuma threw for bad input: fine when it is a documented error (see the
/// header), a finding otherwise.
inline void check_error(const std::exception& e, const char* where) {
  note(std::string(where) + ": " + e.what());
  if (dynamic_cast<const std::logic_error*>(&e) != nullptr)
    finding(std::string(where) + " threw a std::logic_error (a bug, not an input error): " + e.what());
  if (std::string_view(e.what()).empty()) finding(std::string(where) + " threw an error without a message");
}

/// Every diagnostic has a message and names a file (line and column may be 0 for an error
/// about a whole file).
inline void check_diagnostics(const Diagnostics& d, const char* where) {
  if (!d.empty()) note(std::string(where) + ":\n" + d.str());
  for (const auto& x : d.list()) {
    if (x.message.empty()) finding(std::string(where) + ": a diagnostic without a message at " + x.loc.file.str());
    if (x.loc.file.empty()) finding(std::string(where) + ": a diagnostic without a place: " + x.message);
  }
}

#ifdef PNEUMA_FUZZ_BASIC_PLUGIN
/// A folder holding only the basic plugin (the build's, linked by name), loaded once for
/// good (RTLD_NODELETE): the harnesses drop a graph's own plugin_paths, so no other library
/// is ever loaded, and the instrumented library is never unmapped under libFuzzer, which
/// keeps pointers to its coverage counters.
inline const fs::path& basic_plugin_dir() {
  static const fs::path dir = [] {
    ::unsetenv("PNEUMA_PLUGIN_PATH");
    const fs::path d = temp_dir() / "plugins";
    fs::create_directories(d);
    const fs::path lib = d / "pneuma_basic.so";
    fs::create_symlink(PNEUMA_FUZZ_BASIC_PLUGIN, lib);
    if (::dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE) == nullptr)
      finding(std::string("cannot load the basic plugin: ") + ::dlerror());
    return d;
  }();
  return dir;
}

/// Builds a read graph as `pneuma check` does, with the basic plugin only (see above) and
/// without the swaps that load a library file (they would map a copy of a file the input
/// names). Null when it does not build, with the reasons in `d`.
inline std::unique_ptr<Graph> build_graph(GraphSpec spec, Diagnostics& d, const char* where) {
  spec.plugin_paths.clear();
  spec.cli_plugin_paths = {basic_plugin_dir().string()};
  std::erase_if(spec.swaps, [](const SwapSpec& s) { return !s.library.empty(); });
  std::unique_ptr<Graph> g;
  try {
    g = Graph::build(std::move(spec), d);
  } catch (const std::exception& e) {
    check_error(e, where);
  }
  check_diagnostics(d, where);
  if (!g && d.empty()) finding(std::string(where) + ": the graph did not build, and no diagnostic says why");
  if (g) note(std::string(where) + ": built, " + std::to_string(g->blocks().size()) + " blocks");
  return g;
}
#endif

}  // namespace pneuma::fuzz
