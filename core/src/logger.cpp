#include "pneuma/core/logger.hpp"

#include <charconv>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "pneuma/core/units.hpp"

namespace pneuma {

CsvSink::CsvSink(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error("cannot open log file '" + path + "' for writing: " + std::strerror(errno));
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 16);
}

CsvSink::~CsvSink() {
  if (f_) std::fclose(f_);
}

void CsvSink::header(const std::vector<std::string>& names) {
  std::string h = "t";
  for (const auto& n : names) h += "," + n;
  h += '\n';
  std::fwrite(h.data(), 1, h.size(), f_);
}

void CsvSink::row(std::int64_t t_ns, std::span<const std::uint64_t> values, std::span<const Kind> kinds) {
  line_.resize(32 + values.size() * 32);
  char* p = line_.data();
  const std::string t = format_seconds(t_ns);
  std::memcpy(p, t.data(), t.size());
  p += t.size();
  char* end = line_.data() + line_.size();
  for (std::size_t i = 0; i < values.size(); ++i) {
    *p++ = ',';
    switch (kinds[i]) {
      case Kind::real: p = std::to_chars(p, end, std::bit_cast<double>(values[i])).ptr; break;
      case Kind::integer: p = std::to_chars(p, end, static_cast<std::int64_t>(values[i])).ptr; break;
      case Kind::boolean: *p++ = values[i] ? '1' : '0'; break;
    }
  }
  *p++ = '\n';
  std::fwrite(line_.data(), 1, static_cast<std::size_t>(p - line_.data()), f_);
}

void CsvSink::flush() {
  if (std::fflush(f_) != 0) throw std::runtime_error("cannot write log file '" + path_ + "'");
}

void MemorySink::header(const std::vector<std::string>& n) {
  names = n;
  columns.assign(n.size(), {});
}

void MemorySink::row(std::int64_t t_ns, std::span<const std::uint64_t> values, std::span<const Kind> kinds) {
  t.push_back(static_cast<double>(t_ns) * 1e-9);
  for (std::size_t i = 0; i < values.size(); ++i) {
    double v = 0;
    switch (kinds[i]) {
      case Kind::real: v = std::bit_cast<double>(values[i]); break;
      case Kind::integer: v = static_cast<double>(static_cast<std::int64_t>(values[i])); break;
      case Kind::boolean: v = values[i] ? 1.0 : 0.0; break;
    }
    columns[i].push_back(v);
  }
}

Logger::Logger(std::vector<SignalRef> columns, std::int64_t tick_ns, std::int64_t period_ticks, LogSink& sink,
               FullPolicy policy, std::size_t capacity_rows)
    : cols_(std::move(columns)), tick_ns_(tick_ns), period_(period_ticks < 1 ? 1 : period_ticks), sink_(sink),
      policy_(policy) {
  capacity_ = 2;
  while (capacity_ < capacity_rows) capacity_ <<= 1;
  width_ = cols_.size() + 1;
  ring_ = std::make_unique<std::uint64_t[]>(capacity_ * width_);
  for (const auto& c : cols_) kinds_.push_back(c.kind);
}

Logger::~Logger() {
  try {
    stop();
  } catch (...) {
  }
}

void Logger::start() {
  std::vector<std::string> names;
  for (const auto& c : cols_) names.push_back(c.name);
  sink_.header(names);
  running_ = true;
  thread_ = std::thread([this] { writer(); });
}

void Logger::writer() {
  for (;;) {
    const bool last = !running_.load(std::memory_order_acquire);
    std::size_t t = tail_.load(std::memory_order_relaxed);
    const std::size_t h = head_.load(std::memory_order_acquire);
    for (; t != h; ++t) {
      const std::uint64_t* r = &ring_[(t & (capacity_ - 1)) * width_];
      sink_.row(static_cast<std::int64_t>(r[0]) * tick_ns_, {r + 1, cols_.size()}, kinds_);
      tail_.store(t + 1, std::memory_order_release);
      written_.fetch_add(1, std::memory_order_relaxed);
    }
    if (last) break;
    std::this_thread::sleep_for(std::chrono::microseconds(300));
  }
}

void Logger::stop() {
  if (!thread_.joinable()) return;
  running_.store(false, std::memory_order_release);
  thread_.join();
  sink_.flush();
}

}  // namespace pneuma
