#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "sbmpo_planner/types.h"

namespace sbmpo_planner {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kGoalKey = ~std::uint64_t{0} - 1;
constexpr std::int32_t kGoalNode = 0;
constexpr std::int32_t kStartNode = 1;

/// Two cache lines, the nodes' array aligned to them: the first holds what every stride into the
/// node touches (rhs, and the head of the incoming list it joins), what a stride that improves the
/// node writes and what queueing it then reads; the second what expanding the node needs.
struct alignas(64) Node {
  double g, rhs;
  double h_rhs;      //!< heuristic of rhs_state
  Pose2D rhs_state;  //!< end state of best_edge
  std::int32_t best_edge, heap_pos;
  std::int32_t in_head;  //!< first incoming stride (Edge::next_in links the rest)
  bool expanded;
  std::uint64_t key;
  Pose2D state;    //!< the state its strides start from (valid once expanded)
  double in_f;     //!< f of the stride that delivered state (-1: none, the start); see Planner::transitionCost()
  double h_state;  //!< heuristic of state
  std::int32_t out_begin, out_count, prim_begin;
};
static_assert(sizeof(Node) == 128 && offsetof(Node, key) == 64 && offsetof(Node, in_head) < 64,
              "a node is two cache lines (see above)");

/// A stride of the graph. Kept small (56 bytes): a search writes tens of thousands, and the bytes
/// written are a good part of its time (docs/history/planner.md). Its cost and cell key are
/// recomputed where needed (the cell is nodes[to].key once linked).
struct Edge {
  Pose2D end;
  double h_end;                          //!< heuristic of end, NaN until needed
  std::int32_t from, to, prim, next_in;  //!< prim -1: the goal stride (stays in place, costs nothing)
  bool blocked;                          //!< the stride collides (false until checked)
  bool alive;                            //!< (the four flags side by side keep the stride at 56 bytes)
  bool near;     //!< the stride enters the keep-clear zone (PlannerParams::soft_inflation; false until checked)
  bool checked;  //!< blocked and near are known (see Planner::Impl::settle())
};
static_assert(sizeof(Edge) == 56, "the stride's size is measured (see above)");

/// floor() as an integer; truncation for the usual non-negative argument (cells of the map), which
/// is the same and much cheaper in the expansion loop.
inline std::int64_t floorToInt(double v) {
  return v >= 0.0 ? static_cast<std::int64_t>(v) : static_cast<std::int64_t>(std::floor(v));
}

inline bool sameState(const Pose2D& a, const Pose2D& b) { return a.x == b.x && a.y == b.y && a.yaw == b.yaw; }

enum class SearchEnd { kConverged, kExhausted, kExpansionLimit, kDeadline };

}  // namespace sbmpo_planner
