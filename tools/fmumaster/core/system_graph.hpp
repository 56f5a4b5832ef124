// The coupling structure of a system, from the FMUs' ModelStructure (FMI 2.0 sec. 2.2.8):
// a graph whose nodes are the connected inputs and outputs, with an edge along every
// connection and, inside a component, from an input to every output that depends on it
// directly (an output without a dependencies attribute depends on all inputs). A cycle of
// this graph is an algebraic loop: the values at one instant depend on themselves.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/model_description.hpp"

namespace fmumaster {

class System;

struct AlgebraicLoop {
  std::vector<std::size_t> connections;  // the connections into the inputs on the loop
  std::vector<std::size_t> components;
  std::string cycle;  // "A.u -> A.e -> B.u -> B.e -> A.u"
};

// Connections to evaluate together at a communication point: one, or those of a loop,
// iterated to a fixed point.
struct EvaluationBlock {
  std::vector<std::size_t> connections;
  bool loop = false;
};

// Components stepped together: one alone, or all the components of algebraic loops that
// share components, whose internal connections are iterated per step (--solve-loops).
struct StepUnit {
  std::vector<std::size_t> components;
  std::vector<std::size_t> internalConnections;  // only for a loop unit
  bool loop = false;
};

struct SystemGraph {
  std::vector<AlgebraicLoop> loops;
  std::vector<EvaluationBlock> evaluation;  // in an order where every value is set before it is read
  // In Gauss-Seidel order: a unit comes after those it takes inputs from, where the coupling
  // allows; a cycle between units is broken, where it can be, at a connection from an
  // output without direct feedthrough, so direct-feedthrough chains see this step's values.
  std::vector<StepUnit> units;
  std::vector<std::size_t> unitOf;  // component -> index into units
};

// Does `output` depend directly on `input` (both of the description)? An output missing from
// ModelStructure/Outputs is taken to depend on every input, the safe assumption.
bool dependsDirectly(const ModelDescription& md, const ScalarVariable& output, const ScalarVariable& input);

SystemGraph analyseSystem(const System& system);

}  // namespace fmumaster
