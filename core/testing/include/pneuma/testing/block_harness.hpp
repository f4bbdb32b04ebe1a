// One block without a graph, for tests (what Drake's FixValue/Eval give a System):
//
//   pneuma::BlockHarness h("sensors.ft", {{"torque_range", "[50, 50, 50]"}, {"force_range", "165N"}});
//   h.fix("wrench", {-306.6, 0, 0, 0, 0, 0});
//   h.tick();                                   // step(), then update() when it asks for it
//   EXPECT_EQ(h.output("wrench", 0), -165.0);   // by name; vector ports by element
//
// The block is made from its plugin (found as a graph finds it: $PNEUMA_PLUGIN_PATH, then
// the plugins/ folder beside the executable, or Options::plugin_paths) and configured by
// core's own Config: parameters are read as a graph reads them (values are YAML, with
// units: "10N/mm", "[0, 0.5]", "20deg"), with the same range, unit and relation checks.
// Every error is a GraphError whose message is worded as the graph's (unknown parameter,
// unknown input or output, input not connected, wrong size or type) and located at the C++
// line that made the call. A constant given as text ("25mm", "[1, 2]") is converted to the
// port's unit like a constant input of a graph; a number is taken as SI and may be NaN or
// infinite (a graph refuses those as constants; a test of a fault path needs them).
//
// Time: tick() runs one tick of the block's period; now() is the Tick the next step() sees
// (n counts base ticks, t = n·tick). Every input must be fixed before the first step();
// activate() runs then, and deactivate() when the harness is destroyed.
//
// It configures the block as the graph builder does (pneuma/runtime/instance.hpp); a plugin
// written outside this repository tests its blocks with it by linking pneuma::testing
// (find_package(pneuma)).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>
#include <version>
#if defined(__cpp_lib_source_location)
#include <source_location>
#endif

#include "pneuma/block.hpp"
#include "pneuma/runtime/graph.hpp"

namespace pneuma {

struct BlockHarnessOptions {
  std::string name = "dut";     ///< the block's name in errors and its seed
  std::string tick = "1ms";     ///< the base tick (a duration, as a graph's tick:)
  std::string period;           ///< the block's period, a whole multiple of the tick; "" = the tick
  std::uint64_t seed = 1;       ///< the graph seed the block's seed derives from
  std::vector<std::string> plugin_paths;
};

/// Where a call was made: std::source_location where the library has it; with clang
/// before 15 and libstdc++ (the asan preset's clang 14), whose <source_location> needs
/// __builtin_source_location, the same file, line and column from clang's builtins. The
/// harness and the tests that call it are built by one compiler.
#if defined(__cpp_lib_source_location)
using CallSite = std::source_location;
#else
struct CallSite {
  const char* file_ = "";
  std::uint_least32_t line_ = 0, column_ = 0;
  static constexpr CallSite current(const char* file = __builtin_FILE(), std::uint_least32_t line = __builtin_LINE(),
                                    std::uint_least32_t column = __builtin_COLUMN()) noexcept {
    return {file, line, column};
  }
  constexpr const char* file_name() const noexcept { return file_; }
  constexpr std::uint_least32_t line() const noexcept { return line_; }
  constexpr std::uint_least32_t column() const noexcept { return column_; }
};
#endif

class BlockHarness {
 public:
  /// Parameter name → its value as a graph writes it ("10N/mm", "[1, 2]", "paper").
  using Params = std::map<std::string, std::string>;
  using Where = CallSite;

  using Options = BlockHarnessOptions;

  /// Makes and configures block `type` ("LIB.TYPE"); throws GraphError with every error.
  explicit BlockHarness(const std::string& type, const Params& params = {}, Options opts = {},
                        Where where = Where::current());
  ~BlockHarness();
  BlockHarness(const BlockHarness&) = delete;
  BlockHarness& operator=(const BlockHarness&) = delete;

  // ---- inputs: fixed values, kept until fixed again ----
  BlockHarness& fix(std::string_view input, double v, Where where = Where::current());
  BlockHarness& fix(std::string_view input, int v, Where where = Where::current());  ///< a real or int64 port
  BlockHarness& fix(std::string_view input, std::int64_t v, Where where = Where::current());
  BlockHarness& fix(std::string_view input, bool v, Where where = Where::current());
  BlockHarness& fix(std::string_view input, std::initializer_list<double> v, Where where = Where::current());
  BlockHarness& fix(std::string_view input, std::span<const double> v, Where where = Where::current());
  /// A constant as a graph writes it, converted to the port's unit: "25mm", "[0, 20deg]", "true".
  BlockHarness& fix(std::string_view input, const char* text, Where where = Where::current());
  BlockHarness& fix(std::string_view input, const std::string& text, Where where = Where::current()) {
    return fix(input, text.c_str(), where);
  }

  // ---- time ----
  /// Block::step at now() (activates the block first; every input must be fixed).
  void step(Where where = Where::current());
  /// Block::update at now() when the block asked for it (Config::use_update), then now()
  /// moves on by one period.
  void update(Where where = Where::current());
  /// n × (step, update).
  void tick(int n = 1, Where where = Where::current());
  Tick now() const;

  // ---- outputs, in the port's unit (SI) ----
  /// A scalar output (int64 and bool read as numbers); a vector port is an error.
  double output(std::string_view name, Where where = Where::current()) const;
  /// Element i of an output.
  double output(std::string_view name, std::size_t i, Where where = Where::current()) const;
  /// Every element of an output.
  std::vector<double> outputs(std::string_view name, Where where = Where::current()) const;

  // ---- faults, safety, state ----
  /// The reason the block gave to fault() in a step or update so far, or nullptr.
  const char* fault() const { return fault_.reason; }
  void clear_fault() { fault_ = {}; }
  /// The graph's safe state as it reaches this block: Block::on_fault(reason).
  void enter_safe_state(const char* reason);
  bool tripped() const { return inst_.block->tripped(); }
  /// A named state entry (Config::state) as numbers (an integer's value, a flag's 0/1), or
  /// an error naming the entries there are.
  std::vector<double> state(std::string_view name, Where where = Where::current()) const;

  /// What configure declared: ports (with units), parameters, relations.
  const BlockInstance& instance() const { return inst_; }
  Block& block() { return *inst_.block; }

 private:
  const PortInfo& input_port(std::string_view name, const Where& where) const;
  const PortInfo& output_port(std::string_view name, const Where& where) const;
  template <class T>
  T* input_slot(const PortInfo& in);
  template <class T>
  BlockHarness& fix_scalar(std::string_view input, T v, const Where& where);
  [[noreturn]] void fail(const Where& where, std::string message) const;
  void mark_fixed(const PortInfo& in);

  std::unique_ptr<PluginLoader> loader_;  // declared first: the code unloads after the block is gone
  BlockInstance inst_;
  std::int64_t tick_ns_ = 1000000;
  std::int64_t n_ = 0;
  bool active_ = false;
  FaultState fault_;
  std::vector<double> reals_;
  std::vector<std::int64_t> ints_;
  std::unique_ptr<bool[]> bools_;
  std::size_t first_input_[3] = {0, 0, 0};  // per kind: outputs first, then the inputs' slots
  std::vector<bool> fixed_;                 // per input
};

}  // namespace pneuma
