// Shared by the graph builder and hot-swap: one block instance made and configured.
#pragma once

#include "pneuma/core/graph.hpp"

namespace pneuma::detail {

/// Makes an instance of `bt` into `inst` (name, type, location and period already set)
/// and configures it with `params`; false, with the diagnostics, when it fails.
bool configure_instance(BlockInstance& inst, const BlockType& bt, const YNode& params, Diagnostics& diags,
                        std::uint64_t graph_seed, std::int64_t tick_ns, FaultState* fault);

}  // namespace pneuma::detail
