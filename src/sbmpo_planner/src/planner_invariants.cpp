// Checks of the search's invariants (tests) and the search tree (visualisation).
#include <cmath>
#include <string>
#include <vector>

#include "planner_impl.h"

namespace sbmpo_planner {

Status Planner::checkInvariants() const {
  const Impl& m = *impl_;
  if (!m.has_search) return Status::success();
  auto fail = [](std::size_t n, const std::string& what) {
    return Status::failure("node " + std::to_string(n) + ": " + what);
  };
  std::vector<double> min_in(m.nodes.size(), kInf);
  for (std::size_t i = 0; i < m.edges.size(); ++i) {
    if (!m.edges[i].alive || m.edges[i].to < 0) continue;
    // Strides not checked yet count with their true status: the lazy checks must not change rhs.
    Edge ed = m.edges[i];
    const std::pair<bool, bool> status = m.strideStatus(ed);
    if (ed.prim >= 0) {
      // The status the search uses (checked on demand, both masks in one pass) is what the two
      // checkers answer pose by pose.
      const Pose2D& from = m.nodes[ed.from].state;
      const Primitive& p = m.prims[static_cast<size_t>(ed.prim)];
      const double c = m.heading_cs[static_cast<size_t>(ed.from)][0],
                   sn = m.heading_cs[static_cast<size_t>(ed.from)][1];
      const bool free = m.strideFree(from, c, sn, p);
      const bool near = free && m.softZone() && !m.strideFreeOf(m.soft_checker, from, c, sn, p);
      if (status.first != free || status.second != near) {
        return fail(static_cast<size_t>(ed.from),
                    "stride " + std::to_string(i) + " is " + (status.first ? "free" : "blocked") +
                        (status.second ? ", in the zone" : "") + " in the graph but " + (free ? "free" : "blocked") +
                        (near ? ", in the zone" : "") + " on the map");
      }
    }
    if (!status.first) continue;
    ed.near = status.second;
    min_in[static_cast<size_t>(ed.to)] =
        std::min(min_in[static_cast<size_t>(ed.to)], m.nodes[ed.from].g + m.edgeCostNow(ed));
    const Node& from = m.nodes[ed.from];
    if (!from.expanded) return fail(static_cast<size_t>(ed.from), "live stride from an unexpanded node");
    if (ed.prim >= 0) {
      const Primitive& p = m.prims[static_cast<size_t>(ed.prim)];
      const double c = m.heading_cs[static_cast<size_t>(ed.from)][0],
                   sn = m.heading_cs[static_cast<size_t>(ed.from)][1];
      if (std::abs(c - std::cos(from.state.yaw)) > 1e-12 || std::abs(sn - std::sin(from.state.yaw)) > 1e-12) {
        return fail(static_cast<size_t>(ed.from), "the heading's cosine and sine have drifted from the heading");
      }
      if (std::abs(from.state.x + c * p.ex - sn * p.ey - ed.end.x) > 1e-9 ||
          std::abs(from.state.y + sn * p.ex + c * p.ey - ed.end.y) > 1e-9) {
        return fail(static_cast<size_t>(ed.from), "live stride does not start at the node's state");
      }
      if (m.cellKey(ed.end) != m.nodes[ed.to].key)
        return fail(static_cast<size_t>(ed.to), "stride ends in another cell");
    }
  }
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    const Node& nd = m.nodes[n];
    if (static_cast<std::int32_t>(n) == kStartNode) {
      if (nd.rhs != 0.0) return fail(n, "start rhs is not 0");
    } else {
      if (nd.rhs != min_in[n])
        return fail(n, "rhs " + std::to_string(nd.rhs) + " != min over predecessors " + std::to_string(min_in[n]));
      if (std::isfinite(nd.rhs)) {
        if (nd.best_edge < 0) return fail(n, "finite rhs without back-pointer");
        const Edge& be = m.edges[static_cast<size_t>(nd.best_edge)];
        if (!be.alive || be.blocked || be.to != static_cast<std::int32_t>(n))
          return fail(n, "back-pointer to a dead, blocked or foreign stride");
        if (m.nodes[be.from].g + m.edgeCostNow(be) != nd.rhs) return fail(n, "back-pointer is not the argmin");
        if (!sameState(be.end, nd.rhs_state)) return fail(n, "rhs_state is not the back-pointer's end");
      }
    }
    if (m.inconsistent(nd) != (nd.heap_pos >= 0)) return fail(n, "queue membership does not match consistency");
    if (nd.heap_pos >= 0) {
      const HeapEntry& he = m.heap[static_cast<size_t>(nd.heap_pos)];
      const Key k = m.calcKey(static_cast<std::int32_t>(n));
      if (!(k.k1 >= 0.0 && k.k2 >= 0.0)) return fail(n, "negative or NaN queue key");
      const HeapKey hk = HeapKey::of(k);
      if (he.node != static_cast<std::int32_t>(n) || he.key.k1 != hk.k1 || he.key.k2 != hk.k2)
        return fail(n, "stale queue key");
    }
  }
  for (std::size_t i = 1; i < m.heap.size(); ++i) {
    if (m.heap[i].key < m.heap[(i - 1) / Impl::kArity].key) return Status::failure("heap order violated");
  }
  return Status::success();
}

std::vector<TreeEdge> Planner::searchTree() const {
  std::vector<TreeEdge> tree;
  for (const Edge& ed : impl_->edges) {
    if (!ed.alive || ed.prim < 0) continue;
    tree.push_back({impl_->nodes[ed.from].state, ed.end, !impl_->strideStatus(ed).first});
  }
  return tree;
}

}  // namespace sbmpo_planner
