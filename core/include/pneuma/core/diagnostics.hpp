// Errors a user can act on: FILE:LINE:COL: error: what, where and what is accepted.
#pragma once

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pneuma {

/// A place in a graph file; line and column are 1-based (0 = unknown).
struct Location {
  std::string file;
  int line = 0;
  int col = 0;
};

struct Diagnostic {
  Location loc;
  std::string message;
  std::string str() const;  ///< "file:line:col: error: message"
};

/// Collects every error of a load so that a user sees them all at once; past kKept
/// errors only the count grows (a generated graph of 100 000 bad blocks must not print
/// gigabytes).
class Diagnostics {
 public:
  static constexpr std::size_t kKept = 1000;
  void error(const Location& loc, std::string message) {
    if (list_.size() < kKept) list_.push_back({loc, std::move(message)});
    ++count_;
  }
  bool empty() const { return count_ == 0; }
  std::size_t size() const { return count_; }  ///< every error, kept or not
  const std::vector<Diagnostic>& list() const { return list_; }
  void print(std::ostream& os) const;
  std::string str() const;

 private:
  std::vector<Diagnostic> list_;
  std::size_t count_ = 0;
};

/// Thrown by the loader when a graph cannot be built; carries every diagnostic.
class GraphError : public std::runtime_error {
 public:
  explicit GraphError(Diagnostics d) : std::runtime_error(d.str()), diags_(std::move(d)) {}
  const Diagnostics& diagnostics() const { return diags_; }

 private:
  Diagnostics diags_;
};

}  // namespace pneuma
