#pragma once

#include <string>
#include <vector>

#include "sot/pool.hpp"

namespace sot {

struct GraphEdge {
  std::string from;  ///< "entity.output"
  std::string to;    ///< "entity.input"
};

/// Every plug of the pool, in entity then signal order.
std::vector<GraphEdge> graphEdges(const Pool& pool);

/// Graphviz dot: entities as boxes (name and type), plugs as edges labelled "output -> input".
std::string graphToDot(const Pool& pool);

}  // namespace sot
