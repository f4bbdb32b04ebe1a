// What `pneuma blocks` and `pneuma graph` print: a block type's ports and parameters
// (configured with its defaults), and a wired graph as Graphviz DOT.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "pneuma/core/graph.hpp"
#include "pneuma/core/json.hpp"
#include "pneuma/core/plugin_loader.hpp"

namespace pneuma {

struct TypeDescription {
  std::string name;  ///< library.type
  std::string doc, library_version, library_path;
  std::vector<ParamInfo> params;
  std::vector<std::string> relations;  ///< between parameters: "u_min < u_max"
  std::vector<PortInfo> inputs, outputs;
  bool uses_update = false;
  bool drives_actuators = false;
  std::string error;  ///< non-empty when the type could not describe itself
};

TypeDescription describe_type(const PluginLibrary& lib, const BlockType& type);
void print_description(std::ostream& os, const TypeDescription& d);
/// The same facts as JSON (`pneuma blocks --json`): type, doc, library {version, path},
/// inputs and outputs {name, type, kind, size, unit, doc; outputs: depends_on},
/// parameters {name, kind, unit, default, range, required, doc}, uses_update,
/// drives_actuators, error (when the type could not describe itself).
Json describe_json(const TypeDescription& d);
void print_dot(std::ostream& os, const Graph& g);

}  // namespace pneuma
