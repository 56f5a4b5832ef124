#include "core/system_graph.hpp"

#include <algorithm>
#include <deque>
#include <functional>
#include <map>
#include <numeric>

#include "core/system.hpp"

namespace fmumaster {

bool dependsDirectly(const ModelDescription& md, const ScalarVariable& output, const ScalarVariable& input) {
  const auto indexOf = [&](const ScalarVariable& v) {
    return static_cast<std::uint32_t>(&v - md.modelVariables.data()) + 1;
  };
  const std::uint32_t out = indexOf(output), in = indexOf(input);
  for (const Unknown& u : md.outputs) {
    if (u.index != out) continue;
    if (!u.dependencies) return true;  // FMI 2.0 sec. 2.2.8: absent means all knowns
    return std::find(u.dependencies->begin(), u.dependencies->end(), in) != u.dependencies->end();
  }
  return true;
}

namespace {

struct Graph {
  std::vector<Port> nodes;
  std::vector<std::vector<std::size_t>> successors;
  std::vector<std::size_t> connectionInto;  // node -> connection ending there (inputs only)
  std::vector<bool> isInput;
  std::map<std::pair<std::size_t, const ScalarVariable*>, std::size_t> ids;

  std::size_t node(const Port& p, const bool input) {
    const auto [it, added] = ids.try_emplace({p.component, p.variable}, nodes.size());
    if (added) {
      nodes.push_back(p);
      successors.emplace_back();
      connectionInto.push_back(0);
      isInput.push_back(input);
    }
    return it->second;
  }
};

Graph buildGraph(const System& system) {
  Graph g;
  const auto& connections = system.connections();
  for (std::size_t c = 0; c < connections.size(); ++c) {
    const std::size_t from = g.node(connections[c].source, false);
    const std::size_t to = g.node(connections[c].destination, true);
    g.successors[from].push_back(to);
    g.connectionInto[to] = c;
  }
  for (std::size_t in = 0; in < g.nodes.size(); ++in) {
    if (!g.isInput[in]) continue;
    for (std::size_t out = 0; out < g.nodes.size(); ++out) {
      const Port& i = g.nodes[in];
      const Port& o = g.nodes[out];
      if (g.isInput[out] || o.component != i.component) continue;
      if (dependsDirectly(system.component(o.component).description(), *o.variable, *i.variable)) {
        g.successors[in].push_back(out);
      }
    }
  }
  return g;
}

// Tarjan's strongly connected components, in topological order (sources first).
std::vector<std::vector<std::size_t>> components(const Graph& g) {
  const std::size_t n = g.nodes.size();
  std::vector<std::size_t> index(n, SIZE_MAX), low(n, 0);
  std::vector<bool> onStack(n, false);
  std::vector<std::size_t> stack;
  std::vector<std::vector<std::size_t>> result;
  std::size_t next = 0;
  const std::function<void(std::size_t)> visit = [&](const std::size_t v) {
    index[v] = low[v] = next++;
    stack.push_back(v);
    onStack[v] = true;
    for (const std::size_t w : g.successors[v]) {
      if (index[w] == SIZE_MAX) {
        visit(w);
        low[v] = std::min(low[v], low[w]);
      } else if (onStack[w]) {
        low[v] = std::min(low[v], index[w]);
      }
    }
    if (low[v] != index[v]) return;
    std::vector<std::size_t> scc;
    for (std::size_t w = SIZE_MAX; w != v;) {
      w = stack.back();
      stack.pop_back();
      onStack[w] = false;
      scc.push_back(w);
    }
    std::sort(scc.begin(), scc.end());
    result.push_back(std::move(scc));
  };
  for (std::size_t v = 0; v < n; ++v) {
    if (index[v] == SIZE_MAX) visit(v);
  }
  std::reverse(result.begin(), result.end());  // Tarjan finishes sinks first
  return result;
}

// The shortest cycle through the first node of the component, by breadth-first search.
std::string describeCycle(const Graph& g, const std::vector<std::size_t>& scc, const System& system) {
  const std::size_t start = scc.front();
  std::vector<std::size_t> parent(g.nodes.size(), SIZE_MAX);
  std::deque<std::size_t> queue{start};
  while (!queue.empty()) {
    const std::size_t v = queue.front();
    queue.pop_front();
    for (const std::size_t w : g.successors[v]) {
      if (!std::binary_search(scc.begin(), scc.end(), w) || parent[w] != SIZE_MAX) continue;
      parent[w] = v;
      if (w == start) {
        queue.clear();
        break;
      }
      queue.push_back(w);
    }
  }
  std::vector<std::size_t> path{start};
  for (std::size_t v = parent[start]; v != start && v != SIZE_MAX; v = parent[v]) path.push_back(v);
  path.push_back(start);
  std::reverse(path.begin(), path.end());
  std::string text;
  for (const std::size_t v : path) text += (text.empty() ? "" : " -> ") + system.portName(g.nodes[v]);
  return text;
}

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Greedy Gauss-Seidel order: a unit whose sources are all placed goes first; in a cycle,
// the first unit that no feedthrough output of an unplaced unit feeds, else the one fed by
// the fewest such (ties in the order of the system file).
std::vector<std::size_t> gaussSeidelOrder(const System& system, const Graph& g, const std::vector<std::size_t>& unitOf,
                                          const std::size_t unitCount) {
  std::vector<std::vector<std::pair<std::size_t, bool>>> incoming(unitCount);  // (source unit, feedthrough)
  for (const Connection& c : system.connections()) {
    const std::size_t from = unitOf[c.source.component], to = unitOf[c.destination.component];
    if (from == to) continue;
    const std::size_t node = g.ids.at({c.source.component, c.source.variable});
    bool feedthrough = false;
    for (std::size_t in = 0; in < g.nodes.size(); ++in) {
      if (g.isInput[in] && std::find(g.successors[in].begin(), g.successors[in].end(), node) != g.successors[in].end()) {
        feedthrough = true;
      }
    }
    incoming[to].emplace_back(from, feedthrough);
  }
  std::vector<bool> placed(unitCount, false);
  std::vector<std::size_t> order;
  while (order.size() < unitCount) {
    // 0: every source placed; else 1 + the number of open feedthrough inputs.
    std::size_t best = SIZE_MAX, bestKey = SIZE_MAX;
    for (std::size_t u = 0; u < unitCount; ++u) {
      if (placed[u]) continue;
      std::size_t open = 0, openFeedthrough = 0;
      for (const auto& [from, feedthrough] : incoming[u]) {
        if (placed[from]) continue;
        ++open;
        if (feedthrough) ++openFeedthrough;
      }
      const std::size_t key = open == 0 ? 0 : 1 + openFeedthrough;
      if (key < bestKey) {
        best = u;
        bestKey = key;
      }
    }
    placed[best] = true;
    order.push_back(best);
  }
  return order;
}

}  // namespace

SystemGraph analyseSystem(const System& system) {
  const Graph g = buildGraph(system);
  SystemGraph result;
  std::vector<std::size_t> parent(system.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (const std::vector<std::size_t>& scc : components(g)) {
    EvaluationBlock block;
    for (const std::size_t v : scc) {
      if (g.isInput[v]) block.connections.push_back(g.connectionInto[v]);
    }
    if (scc.size() > 1) {
      block.loop = true;
      AlgebraicLoop loop{block.connections, {}, describeCycle(g, scc, system)};
      for (const std::size_t v : scc) loop.components.push_back(g.nodes[v].component);
      std::sort(loop.components.begin(), loop.components.end());
      loop.components.erase(std::unique(loop.components.begin(), loop.components.end()), loop.components.end());
      for (const std::size_t c : loop.components) parent[findRoot(parent, c)] = findRoot(parent, loop.components.front());
      result.loops.push_back(std::move(loop));
    }
    if (!block.connections.empty()) result.evaluation.push_back(std::move(block));
  }
  // Units: the classes of the union-find, numbered by their first component.
  std::vector<std::size_t> unitOfRoot(system.size(), SIZE_MAX);
  std::vector<StepUnit> units;
  std::vector<std::size_t> unitOf(system.size());
  for (std::size_t c = 0; c < system.size(); ++c) {
    std::size_t& u = unitOfRoot[findRoot(parent, c)];
    if (u == SIZE_MAX) {
      u = units.size();
      units.emplace_back();
    }
    units[u].components.push_back(c);
    unitOf[c] = u;
  }
  for (const AlgebraicLoop& loop : result.loops) units[unitOf[loop.components.front()]].loop = true;
  const auto& connections = system.connections();
  for (std::size_t c = 0; c < connections.size(); ++c) {
    const std::size_t u = unitOf[connections[c].source.component];
    if (units[u].loop && u == unitOf[connections[c].destination.component]) units[u].internalConnections.push_back(c);
  }
  const std::vector<std::size_t> order = gaussSeidelOrder(system, g, unitOf, units.size());
  std::vector<std::size_t> position(units.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    position[order[i]] = i;
    result.units.push_back(std::move(units[order[i]]));
  }
  for (std::size_t c = 0; c < system.size(); ++c) result.unitOf.push_back(position[unitOf[c]]);
  return result;
}

}  // namespace fmumaster
