// The pneuma command line: one function per command; each returns the exit code
// (0 ok, 1 error, 2 usage).
#pragma once

#include <string>
#include <vector>

namespace pneuma::cli {

using Args = std::vector<std::string>;

int cmd_run(const Args& args);
int cmd_check(const Args& args);
int cmd_blocks(const Args& args);
int cmd_graph(const Args& args);
int cmd_swap(const Args& args);
int cmd_set(const Args& args);
int cmd_status(const Args& args);
int cmd_new_plugin(const Args& args);  ///< cmd_new_plugin.cpp
int cmd_reproduce(const Args& args);  ///< tools/reproduce
int cmd_identify(const Args& args);   ///< identification/
int cmd_test(const Args& args);       ///< tools/graphtest
int cmd_sweep(const Args& args);      ///< tools/sweep
int cmd_freqresp(const Args& args);   ///< analysis/freqresp_graph.hpp
int cmd_view(const Args& args);       ///< tools/live
int cmd_log(const Args& args);        ///< cmd_log.cpp

}  // namespace pneuma::cli
