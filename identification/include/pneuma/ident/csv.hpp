// CSV tables as pneuma writes them (`pneuma run GRAPH --log FILE`): a header
// `t,block.port,block.vec[i],...` then one row of numbers per sample. Any other CSV with a
// header row of names and numeric rows reads the same way.
// Errors are InputError with the message `FILE:LINE:COL: error: ...`, LINE the CSV row
// (1 = header), COL the field (1-based); a number that does not parse, a NaN or an
// infinity, a row with the wrong number of fields, a duplicate column name and a file
// with no data rows are errors. A UTF-8 byte order mark is skipped. A last row without
// its newline is a row cut short (a run that was killed while writing): it is left out
// with a warning, never read as numbers that may have lost digits. Only regular files
// of at most kMaxCsvBytes are read.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace pneuma::ident {

/// A bad input: the message is ready to print (`FILE:LINE:COL: error: ...` where known).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file:line:col: error: what" (line/col 0 = left out).
std::string located(const std::string& file, int line, int col, const std::string& what);

inline constexpr std::uint64_t kMaxCsvBytes = 4ull << 30;  ///< 4 GiB

struct CsvTable {
  std::string file;
  std::vector<std::string> warnings;         ///< "FILE:LINE: warning: ..." (a cut last row)
  std::vector<std::string> names;           ///< header fields, in file order
  std::vector<std::vector<double>> columns;  ///< columns[c][row] (empty when not asked for)
  std::vector<int> lines;                    ///< file line of each row
  std::size_t n_rows = 0;
  std::size_t rows() const { return n_rows; }
  /// Index of a column or −1.
  int find(const std::string& name) const;
  /// The column; InputError at the header naming the columns there are when missing.
  const std::vector<double>& column(const std::string& name) const;
};

/// Reads a file; `needed` (may be empty = all) limits which columns are parsed and kept,
/// and a missing one is an error at the header line.
CsvTable read_csv(const std::string& path, const std::vector<std::string>& needed = {});
/// The same from text (tests); `file` names it in messages.
CsvTable parse_csv(const std::string& text, const std::string& file, const std::vector<std::string>& needed = {});

}  // namespace pneuma::ident
