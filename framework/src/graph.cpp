#include "sot/graph.hpp"

#include <sstream>

namespace sot {

namespace {

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string quoted(const std::string& s) { return "\"" + escaped(s) + "\""; }

}  // namespace

std::vector<GraphEdge> graphEdges(const Pool& pool) {
  std::vector<GraphEdge> edges;
  for (const Entity* e : pool.entities()) {
    for (const SignalBase* s : e->signals()) {
      if (s->direction() == Direction::In && s->source() != nullptr) {
        edges.push_back({s->source()->fullName(), s->fullName()});
      }
    }
  }
  return edges;
}

std::string graphToDot(const Pool& pool) {
  std::ostringstream out;
  out << "digraph sot {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n"
         "  edge [fontname=\"Helvetica\", fontsize=10];\n";
  for (const Entity* e : pool.entities()) {
    out << "  " << quoted(e->name()) << " [label=\"" << escaped(e->name()) << "\\n"
        << escaped(e->className()) << "\"];\n";
  }
  for (const Entity* e : pool.entities()) {
    for (const SignalBase* s : e->signals()) {
      const SignalBase* src = s->source();
      if (s->direction() != Direction::In || src == nullptr) continue;
      std::string from = src->entity() ? src->entity()->name() : src->name();
      out << "  " << quoted(from) << " -> " << quoted(e->name())
          << " [label=" << quoted(src->name() + " -> " + s->name()) << "];\n";
    }
  }
  out << "}\n";
  return out.str();
}

}  // namespace sot
