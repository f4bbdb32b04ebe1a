// Hot-swap: one block replaced by a new instance between two ticks.
//
//   prepare (off the real-time thread): load the library (a rebuilt one from a copy with
//     a unique file name, never the loaded file), configure and activate the new
//     instance, bind it to the very arena slots of the block it replaces, and refuse it,
//     naming the mismatch, when its ports or its feedthrough do not fit the graph;
//   commit (at a tick boundary, allocation-free): copy the state entries with the same
//     names and sizes, call the new block's handover(old), exchange the pointer;
//   warm (the stepping thread, in the slack after a tick, before the boundary): bring the
//     new instance and its record into this core's cache for writing, so that a plan
//     prepared on another core costs the boundary no cache transfers (warm_swap below);
//   retire (off the real-time thread): destroy the old instance, unload libraries that
//     nothing uses any more.
#pragma once

#include <cstddef>

#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>
#include <string>

#include "pneuma/runtime/graph.hpp"

namespace pneuma {

struct SwapPlan {
  std::size_t block_index = 0;             ///< in Graph::blocks()
  std::unique_ptr<PluginLibrary> library;  ///< loaded for this swap (declared first: outlives `incoming`)
  BlockInstance incoming;                  ///< the new instance; after commit, the old one
  /// State entries with the same name and size: (new, old), matched at prepare.
  std::vector<std::pair<std::span<std::byte>, std::span<const std::byte>>> copies;  ///< state entries, new ← running
  std::string from, to;                    ///< "impedance.conventional (impedance 1.0.0)"
  std::int64_t at_tick = -1;               ///< scheduled swaps
  /// The spare arena elements its extra outputs took, [from, to) of each kind (real,
  /// integer, boolean): given back when the plan is retired without a commit (and no plan
  /// prepared after it took spare ones of that kind).
  std::size_t spare_from[3] = {0, 0, 0}, spare_to[3] = {0, 0, 0};
  std::atomic<std::int64_t> committed_tick{-1};
  std::atomic<bool> refused{false};
  Location loc;
};

/// Brings what commit_swap and the first tick of the new instance touch into this core's
/// cache, for writing: the new object (BlockType::object_size bytes), the instance record,
/// the state entries and the old ones they are copied from, the port records. Every byte
/// keeps its value; the plan's atomics are only read. No allocation, no lock; for the
/// stepping thread between the end of a tick and the next boundary.
void warm_swap(SwapPlan& plan) noexcept;

}  // namespace pneuma
