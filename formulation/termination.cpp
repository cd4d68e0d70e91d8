#include "formulation/termination.h"

#include <algorithm>
#include <cmath>

namespace rescueplan {

struct Termination::Node {
  enum class Kind { deadline, iterations, no_improvement, any, all } kind;
  Clock::time_point at{};
  std::int64_t count = 0;
  std::string reason;
  std::shared_ptr<const Node> left, right;
};

Termination Termination::deadline(Clock::time_point at, std::string reason) {
  return Termination(std::make_shared<const Node>(Node{Node::Kind::deadline, at, 0, std::move(reason), {}, {}}));
}

Termination Termination::after_seconds(double seconds, Clock::time_point from, std::string reason) {
  if (!(seconds > 0.0)) return {};
  const auto span = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  return deadline(from + span, std::move(reason));
}

Termination Termination::after_iterations(std::int64_t n, std::string reason) {
  return Termination(std::make_shared<const Node>(Node{Node::Kind::iterations, {}, n, std::move(reason), {}, {}}));
}

Termination Termination::after_no_improvement(std::int64_t k, std::string reason) {
  if (k <= 0) return {};
  return Termination(std::make_shared<const Node>(Node{Node::Kind::no_improvement, {}, k, std::move(reason), {}, {}}));
}

Termination operator||(const Termination& a, const Termination& b) {
  if (a.never()) return b;
  if (b.never()) return a;
  return Termination(std::make_shared<const Termination::Node>(
      Termination::Node{Termination::Node::Kind::any, {}, 0, {}, a.node_, b.node_}));
}

Termination operator&&(const Termination& a, const Termination& b) {
  if (a.never() || b.never()) return {};
  return Termination(std::make_shared<const Termination::Node>(
      Termination::Node{Termination::Node::Kind::all, {}, 0, {}, a.node_, b.node_}));
}

namespace {

using Node = Termination::Node;

std::optional<std::string> holds(const Node* n, const Progress& p) {
  if (n == nullptr) return std::nullopt;
  switch (n->kind) {
    case Node::Kind::deadline:
      if (Termination::Clock::now() >= n->at) return n->reason;
      return std::nullopt;
    case Node::Kind::iterations:
      if (p.iterations >= n->count) return n->reason;
      return std::nullopt;
    case Node::Kind::no_improvement:
      if (p.since_improvement >= n->count) return n->reason;
      return std::nullopt;
    case Node::Kind::any:
      if (auto r = holds(n->left.get(), p)) return r;
      return holds(n->right.get(), p);
    case Node::Kind::all:
      if (!holds(n->left.get(), p)) return std::nullopt;
      return holds(n->right.get(), p);
  }
  return std::nullopt;
}

std::optional<Termination::Clock::time_point> earliest(const Node* n) {
  if (n == nullptr) return std::nullopt;
  switch (n->kind) {
    case Node::Kind::deadline:
      return n->at;
    case Node::Kind::any: {
      const auto a = earliest(n->left.get()), b = earliest(n->right.get());
      if (a && b) return std::min(*a, *b);
      return a ? a : b;
    }
    default:  // an && needs its other side too; a counter is not a time
      return std::nullopt;
  }
}

}  // namespace

std::optional<std::string> Termination::reason(const Progress& progress) const { return holds(node_.get(), progress); }

std::optional<Termination::Clock::time_point> Termination::earliest_deadline() const { return earliest(node_.get()); }

std::optional<double> Termination::seconds_left() const {
  const auto at = earliest_deadline();
  if (!at) return std::nullopt;
  return std::chrono::duration<double>(*at - Clock::now()).count();
}

}  // namespace rescueplan
