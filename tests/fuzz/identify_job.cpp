// Fuzz target: `pneuma identify`'s input, the job file and its CSV logs (identification/:
// job.cpp, dataset.cpp, filters.cpp; core/base/csv_table.cpp). An input is a job file with
// the CSV files it names (fuzz_support.hpp: "#%file NAME" starts another file). Every
// other file is first read by the CSV reader as it is, in the three ways pneuma reads
// CSV (a log for a fit, a log converted exactly, RFC 4180 records). Then the job file is
// read (read_job_file, finish_job) and, when it is good, each of its files in the folder
// becomes an experiment as run_job makes it before fitting: the columns it names, scaled,
// cut to its time range, checked, resampled and filtered. The fit itself (Ceres) is not
// fuzzed: its input is what make_experiment returns.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "pneuma/base/csv_table.hpp"
#include "pneuma/ident/dataset.hpp"
#include "pneuma/ident/job.hpp"

namespace {

void read_csv_three_ways(const std::string& text, const std::string& file) {
  using namespace pneuma;
  for (const CsvReadOptions& o : {CsvReadOptions{}, CsvReadOptions{.finite_only = false, .exact = true}}) {
    try {
      const CsvTable t = parse_csv(text, file, o);
      if (t.rows() == 0) fuzz::finding("parse_csv returned a table without rows");
      if (t.lines.size() != t.rows()) fuzz::finding("parse_csv: a row without its line number");
      for (const auto& c : t.columns)
        if (!c.empty() && c.size() != t.rows()) fuzz::finding("parse_csv: a column of another length than the rows");
    } catch (const std::exception& e) {
      fuzz::check_error(e, "parse_csv");
    }
  }
  std::size_t pos = 0;
  std::vector<std::string> fields;
  for (int n = 0; csv_record(text, pos, fields); ++n)
    if (n > 1 << 20) fuzz::finding("csv_record does not come to the end of the text");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pneuma;
  const fuzz::Parts parts = fuzz::split({reinterpret_cast<const char*>(data), size}, "job.yaml");
  const auto dir = fuzz::temp_dir() / "in";
  fuzz::write_parts(dir, parts);
  for (std::size_t i = 1; i < parts.files.size(); ++i)
    read_csv_three_ways(parts.files[i].second, (dir / parts.files[i].first).string());

  ident::Job job;
  try {
    ident::read_job_file((dir / "job.yaml").string(), job);
    ident::finish_job(job);
  } catch (const std::exception& e) {
    fuzz::check_error(e, "read_job_file");
    return 0;
  }
  for (const auto& f : job.files) {
    // only the files of the input (a path elsewhere is the file system's, not the input's)
    if (std::filesystem::path(f).parent_path() != dir) continue;
    try {
      const CsvTable table = read_csv(f, {.needed = ident::needed_columns(job.data)});
      const ident::Experiment e = ident::make_experiment(table, job.data);
      if (e.size() < 10) fuzz::finding("an experiment of fewer samples than the fit needs");
      if (!(e.dt > 0.0 && std::isfinite(e.dt))) fuzz::finding("an experiment whose sample period is not positive");
      fuzz::note(f + ": an experiment of " + std::to_string(e.size()) + " samples");
      for (const auto& [role, v] : e.signal)
        if (v.size() != e.size()) fuzz::finding("signal '" + role + "' is not as long as the time");
    } catch (const std::exception& e) {
      fuzz::check_error(e, "make_experiment");
    }
  }
  return 0;
}
