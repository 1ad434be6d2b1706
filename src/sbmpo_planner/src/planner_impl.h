#pragma once

// Planner::Impl: the search's state and its hot paths (the LPA* queue and graph, the stride
// checks), inline here so that the search loop compiles as one unit; the colder parts are in
// primitives.cpp, planner_heuristic.cpp, request_checks.cpp and plan_extraction.cpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cell_index.h"
#include "huge_page_allocator.h"
#include "primitive.h"
#include "sbmpo_planner/distance_field.h"
#include "sbmpo_planner/heuristic.h"
#include "sbmpo_planner/planner.h"
#include "sbmpo_planner/turn_bound.h"
#include "search_graph.h"
#include "search_queue.h"
#include "zone_masks.h"

namespace sbmpo_planner {

constexpr int kDeadlineCheckPeriod = 32;

struct Planner::Impl {
  Impl(Planner& owner)
      : self(owner),
        mode(owner.params_.propagation),
        checker(owner.params_.footprint),
        soft_checker(softFootprint(owner.params_)) {}
  static FootprintParams softFootprint(const PlannerParams& p) {
    FootprintParams f = p.footprint;
    f.inflation += p.soft_inflation;
    return f;
  }

  Planner& self;
  Propagation mode = Propagation::kPaper;
  CollisionChecker checker;
  // The keep-clear zone (PlannerParams::soft_inflation): the footprint with the larger inflation.
  // Its masks are built only when the zone costs something (softZone()).
  CollisionChecker soft_checker;
  ZoneMasks zone_masks;  //!< both checkers' masks, when softZone()
  bool softZone() const { return params().soft_inflation > 0.0 && params().soft_penalty > 0.0; }
  bool has_map = false;

  // Primitive cache: fixed sets are built once per map resolution; random sets grow per node.
  std::vector<Primitive> prims;
  std::vector<PoseSample> samples;
  std::size_t fixed_count = 0;
  double prims_resolution = 0.0;
  std::vector<GaitCommand> controls;
  double model_bound = -1.0;  // lazily computed Model/CostFunction bound

  std::vector<Node, HugePageAllocator<Node>> nodes;
  std::vector<Edge, HugePageAllocator<Edge>> edges;
  std::vector<HeapEntry> heap;
  /// Cosine and sine of each node's heading (state.yaw), turned from its predecessor's by its
  /// stride's dtheta when the state is set (headingOf()): one multiply-add instead of a sincos per
  /// test of a node's strides.
  std::vector<std::array<double, 2>> heading_cs;
  CellIndex index;

  bool has_search = false;
  Pose2D start;
  GoalRegion goal;
  // The heuristic h serves as a potential that reduces stride costs: c' = c + h(end) - h(start of
  // the stride) >= 0 (h is consistent). Node values g and rhs are reduced costs-to-come (true cost
  // plus h(state) minus h(start)): LPA* runs with a zero heuristic on reduced costs, which orders
  // the search exactly like A* and makes merging keep the state with the least cost-to-come plus
  // cost-to-go bound, the order it is expanded in. Ties go to the state nearer the goal.
  std::unique_ptr<Heuristic> heuristic;
  // The Euclidean goal-region bound with the same weight: never above heuristic, and cheap, it
  // bounds reduced costs from below so that most strides into cells that already hold a better
  // state are discarded without the (costlier) geodesic query.
  std::unique_ptr<GoalRegionHeuristic> euclid;
  // The obstacle heuristic's wavefront, from field_goal. It is computed for a new goal or map and
  // kept while updateMap() only adds obstacles (it stays a lower bound, and replan() can repair the
  // search it guided); the map's own cells then wait in next_field for the next goal.
  DistanceField field;
  DistanceField next_field;
  bool next_pending = false;
  bool field_current = false;  //!< field holds a wavefront from field_goal valid on the current map
  GoalRegion field_goal;
  /// The current map's cells (kObstacle); @p keep_if_only_added: keep the wavefront when the map
  /// only gained obstacles.
  void updateField(bool keep_if_only_added) {
    if (params().heuristic != HeuristicKind::kObstacle) return;
    DistanceField next;
    next.setMap(checker, params().heuristic_resolution);
    if (field_current && keep_if_only_added && next.blocksAllOf(field)) {
      next_pending = !next.sameCells(field);
      if (next_pending) next_field = std::move(next);
      return;
    }
    field = std::move(next);
    next_pending = false;
    field_current = false;
  }
  std::vector<Box2> walls;              // for the geodesic heuristic, of the current map
  std::vector<Box2> search_candidates;  // the map's walls the current search's heuristic chose from
  std::int32_t best_partial = -1;
  double best_partial_distance_sq = kInf;  //!< squared (the order is the same, no square root per expansion)
  Box2 pending;
  double inv_xy = 1.0, inv_heading = 1.0;
  int heading_cells = 1;                       //!< of the current search (params' or refined)
  double xy_shift = 0.0;                       //!< [cells] x/y cell boundaries moved by this (shift_on_exhaustion)
  SearchEnd last_end = SearchEnd::kConverged;  //!< how the last computeShortestPath() ended
  /// The cells of refinement level @p level: the params' cells halved @p level times (headings
  /// at most 4096).
  void setResolution(int level) {
    const PlannerParams& p = params();
    const double scale = static_cast<double>(1 << level);
    inv_xy = scale / p.xy_resolution;
    inv_xy_fine = inv_xy * std::max(1, p.fine_xy_factor);
    heading_cells = std::min(4096, p.heading_cells << level);
    inv_heading = heading_cells / (2.0 * M_PI);
  }

  const PlannerParams& params() const { return self.params_; }

  // ---- transitions (PlannerParams::transition_energy_per_hz) ----
  // A stride's energy depends on the f of the stride before it, so a node's strides depend on
  // the stride that delivered its state as well as on the state: in_f joins the state in the
  // checks that make a node's strides be regenerated (inconsistent(), expandOverconsistent()).
  /// f of the node's best incoming stride (what in_f becomes when the node is expanded).
  double rhsF(const Node& nd) const {
    if (nd.best_edge < 0) return -1.0;
    const std::int32_t p = edges[static_cast<size_t>(nd.best_edge)].prim;
    return p >= 0 ? prims[static_cast<size_t>(p)].u.f : -1.0;
  }
  double strideCost(const Edge& ed) const {
    const Primitive& p = prims[static_cast<size_t>(ed.prim)];
    return stepCost(p, ed.near) + self.transitionCost(nodes[ed.from].in_f, p.u.f);
  }
  /// The primitive's step cost, with the keep-clear penalty when it enters the zone.
  double stepCost(const Primitive& p, bool near) const {
    return near ? p.cost * (1.0 + params().soft_penalty) : p.cost;
  }

  // ---- grid keys ----
  // Clearance-adaptive merging (PlannerParams::fine_xy_factor): map cells whose clearance is
  // below the footprint's reach plus fine_clearance use x/y cells fine_xy_factor times smaller, so
  // that states threading a narrow passage are not merged into (and replaced by) neighbours that
  // cannot pass. The region follows the checker's map; after updateMap() replan() moves the
  // strides whose end changed cell (rekeyStrides()), so a repaired search and a fresh one use the
  // same grid.
  static constexpr std::int64_t kFineFlag = std::int64_t{1} << 42;
  double inv_xy_fine = 1.0;
  bool inFineRegion(double x, double y) const {
    return params().fine_xy_factor > 1 && checker.clearance(x, y) < checker.reach() + params().fine_clearance;
  }
  /// Where a change of the map inside @p changed can have changed the fine region. Clearance is
  /// the distance to the nearest cell the footprint can touch an obstacle from (the c-space mask,
  /// whose cells change within maskReach() of a changed map cell), so a cell's fineness changes
  /// only if a mask changed within reach + fine_clearance of it (plus a cell of rounding).
  Box2 fineRegionChange(const Box2& changed) const {
    if (params().fine_xy_factor <= 1) return Box2();
    return changed.grown(checker.maskReach() + checker.reach() + params().fine_clearance + checker.grid().resolution);
  }
  Box2 pending_fine;  // where the fine region may have changed since the last search (updateMap())
  std::uint64_t cellKey(const Pose2D& s) const {
    const OccupancyGrid& g = checker.grid();
    const bool fine = inFineRegion(s.x, s.y);
    const double inv = fine ? inv_xy_fine : inv_xy;
    const std::int64_t ix = floorToInt((s.x - g.origin_x) * inv + xy_shift) + (1 << 20);
    // Fine cells are a key space of their own (bit 54; coarse keys stay below 2^54).
    const std::int64_t iy = floorToInt((s.y - g.origin_y) * inv + xy_shift) + (1 << 20) + (fine ? kFineFlag : 0);
    // Heading 0 lies at a cell centre, so straight runs do not straddle two cells.
    std::int64_t it = static_cast<std::int64_t>((s.yaw + M_PI) * inv_heading + 0.5);
    if (it >= heading_cells) it -= heading_cells;
    return (static_cast<std::uint64_t>(ix) << 33) | (static_cast<std::uint64_t>(iy) << 12) |
           static_cast<std::uint64_t>(it);
  }

  // ---- primitives ----
  bool buildPrimitive(const GaitCommand& u, Primitive* p);

  void buildFixedPrimitives();

  std::size_t fixedSampleCount() const;

  bool strideFree(const Pose2D& from, double c, double s, const Primitive& p) const {
    return strideFreeOf(checker, from, c, s, p);
  }
  bool strideFreeOf(const CollisionChecker& ch, const Pose2D& from, double c, double s, const Primitive& p) const {
    const PoseSample* smp = samples.data() + p.samples_begin;
    for (std::int32_t k = 0; k < p.samples_count; ++k) {
      const double x = from.x + c * smp[k].x - s * smp[k].y;
      const double y = from.y + s * smp[k].x + c * smp[k].y;
      if (ch.blocked(x, y, from.yaw + smp[k].yaw)) return false;
    }
    return true;
  }
  /// True when the (free) stride enters the keep-clear zone; @p soft_clearance is the zone
  /// checker's clearance at the stride's start less a cell diagonal (open space: one lookup).
  bool strideNear(const Pose2D& from, double c, double s, const Primitive& p, double soft_clearance) const {
    if (!softZone() || p.reach < soft_clearance) return false;
    return !strideFreeOf(soft_checker, from, c, s, p);
  }
  double softClearance(const Pose2D& from) const {
    return softZone() ? soft_checker.clearance(from.x, from.y) - soft_checker.cellDiagonal() : kInf;
  }

  /// What checking a node's strides needs once per node: its heading's cosine and sine, and the
  /// clearances at its state (in open space one lookup clears every stride).
  struct StrideCheck {
    std::int32_t node = -1;  //!< the node these belong to (-1: none)
    double c = 1.0, s = 0.0, clearance = 0.0, soft_clearance = 0.0;
    static StrideCheck at(const Impl& m, std::int32_t n) {
      const Pose2D& from = m.nodes[n].state;
      StrideCheck k;
      k.node = n;
      k.c = m.heading_cs[static_cast<size_t>(n)][0];
      k.s = m.heading_cs[static_cast<size_t>(n)][1];
      if (m.softZone()) {  // both from one line (0 outside the map, as clearance())
        const std::ptrdiff_t i = m.checker.cellIndex(from.x, from.y);
        const std::array<float, 2> cl =
            i < 0 ? std::array<float, 2>{0.0f, 0.0f} : m.zone_masks.clearances[static_cast<size_t>(i)];
        k.clearance = cl[0] - m.checker.cellDiagonal();
        k.soft_clearance = cl[1] - m.soft_checker.cellDiagonal();
      } else {
        k.clearance = m.checker.clearance(from.x, from.y) - m.checker.cellDiagonal();
        k.soft_clearance = m.softClearance(from);
      }
      return k;
    }
  };
  /// The node being expanded (generateOutEdges()); -1 outside an expansion.
  StrideCheck expansion;
  /// The cell keys of the strides generateOutEdges() is adding.
  std::vector<std::uint64_t> end_keys;

  /// {free, near} of a stride on the current map, from its node's current state.
  std::pair<bool, bool> strideStatus(const Edge& ed, const StrideCheck& k) const {
    const Primitive& p = prims[static_cast<size_t>(ed.prim)];
    const Pose2D& from = nodes[ed.from].state;
    if (softZone() && p.reach >= k.clearance && p.reach >= k.soft_clearance) {
      // Both tests needed: one pass over the poses, both masks from one line.
      const PoseSample* smp = samples.data() + p.samples_begin;
      std::uint64_t near = 0;
      for (std::int32_t j = 0; j < p.samples_count; ++j) {
        const double x = from.x + k.c * smp[j].x - k.s * smp[j].y;
        const double y = from.y + k.s * smp[j].x + k.c * smp[j].y;
        const std::ptrdiff_t i = checker.cellIndex(x, y);
        if (i < 0) return {false, false};  // outside the map: blocked
        const std::array<std::uint64_t, 2>& m = zone_masks.cells[static_cast<size_t>(i)];
        const int bin = CollisionChecker::headingBin(from.yaw + smp[j].yaw);
        if ((m[0] >> bin) & 1u) return {false, false};
        near |= (m[1] >> bin) & 1u;
      }
      return {true, near != 0};
    }
    const bool free = p.reach < k.clearance || strideFree(from, k.c, k.s, p);
    return {free, free && strideNear(from, k.c, k.s, p, k.soft_clearance)};
  }
  std::pair<bool, bool> strideStatus(const Edge& ed) const {
    if (ed.checked) return {!ed.blocked, ed.near};
    return strideStatus(ed, ed.from == expansion.node ? expansion : StrideCheck::at(*this, ed.from));
  }
  /// Checks a stride for collisions (and the keep-clear zone) on first use; true when it is free.
  /// Strides are linked into their cell unchecked: most end in a cell they cannot improve, and the
  /// search never needs to know whether those collide (relax() and recomputeRhs() test a lower
  /// bound of the cost first). The graph is the same as with every stride checked at once.
  bool settle(std::int32_t e) {
    Edge& ed = edges[static_cast<size_t>(e)];
    if (!ed.checked) {
      const std::pair<bool, bool> st = strideStatus(ed);
      ed.blocked = !st.first;
      ed.near = st.second;
      ed.checked = true;
      ++self.stats_.strides_checked;
    }
    return !ed.blocked;
  }

  double costPerMetre();
  /// How sharply the control set turns (TurnBound); no bound for a set drawn anew per expansion.
  TurnBound turnBound() const;

  // ---- heap (indexed binary heap over nodes) ----
  Key calcKey(std::int32_t n) const {
    const Node& nd = nodes[n];
    const double m = std::min(nd.g, nd.rhs);
    if (n == kGoalNode) return {m, 0.0};
    return {m, nd.rhs <= nd.g ? nd.h_rhs : nd.h_state};
  }
  void heapSet(std::size_t pos, const HeapEntry& e) {
    heap[pos] = e;
    nodes[e.node].heap_pos = static_cast<std::int32_t>(pos);
  }
  // A 4-ary heap: half the levels of a binary one, and a level's four children compared without a
  // branch on the outcome (the chain of dependent loads per level is what a removal waits on).
  static constexpr std::size_t kArity = 4;
  void siftUp(std::size_t pos) {
    const HeapEntry e = heap[pos];
    while (pos > 0) {
      const std::size_t parent = (pos - 1) / kArity;
      if (!(e.key < heap[parent].key)) break;
      heapSet(pos, heap[parent]);
      pos = parent;
    }
    heapSet(pos, e);
  }
  void siftDown(std::size_t pos) {
    const HeapEntry e = heap[pos];
    const std::size_t n = heap.size();
    for (;;) {
      const std::size_t first = kArity * pos + 1;
      if (first >= n) break;
      std::size_t child = first;
      if (first + kArity <= n) {
        const std::size_t a = first + static_cast<std::size_t>(heap[first + 1].key < heap[first].key);
        const std::size_t b = first + 2 + static_cast<std::size_t>(heap[first + 3].key < heap[first + 2].key);
        child = heap[b].key < heap[a].key ? b : a;
      } else {
        for (std::size_t c = first + 1; c < n; ++c) child = heap[c].key < heap[child].key ? c : child;
      }
      if (!(heap[child].key < e.key)) break;
      heapSet(pos, heap[child]);
      pos = child;
    }
    heapSet(pos, e);
  }
  void heapRemove(std::int32_t n) {
    const std::size_t pos = static_cast<std::size_t>(nodes[n].heap_pos);
    nodes[n].heap_pos = -1;
    const HeapEntry last = heap.back();
    heap.pop_back();
    if (pos == heap.size()) return;
    heapSet(pos, last);
    siftDown(pos);
    siftUp(static_cast<std::size_t>(nodes[last.node].heap_pos));
  }
  /// Locally inconsistent: g != rhs, or the node's strides start from another state than the one
  /// its cheapest incoming stride delivers (possible when two paths tie exactly).
  bool inconsistent(const Node& nd) const {
    return nd.g != nd.rhs ||
           (nd.expanded && std::isfinite(nd.rhs) && (!sameState(nd.state, nd.rhs_state) || nd.in_f != rhsF(nd)));
  }

  void updateVertex(std::int32_t n) {
    Node& nd = nodes[n];
    if (inconsistent(nd)) {
      const HeapKey k = HeapKey::of(calcKey(n));
      if (nd.heap_pos < 0) {
        heap.push_back({k, n});
        nd.heap_pos = static_cast<std::int32_t>(heap.size() - 1);
        siftUp(heap.size() - 1);
      } else {
        const std::size_t pos = static_cast<std::size_t>(nd.heap_pos);
        const HeapKey old = heap[pos].key;
        heap[pos].key = k;
        if (k < old)
          siftUp(pos);
        else
          siftDown(pos);
      }
    } else if (nd.heap_pos >= 0) {
      heapRemove(n);
    }
  }

  // ---- graph ----
  std::int32_t findOrCreate(std::uint64_t key) {
    bool inserted;
    const std::int32_t id = index.findOrInsert(key, static_cast<std::int32_t>(nodes.size()), &inserted);
    if (inserted) {
      Node nd;
      nd.key = key;
      nd.g = nd.rhs = kInf;
      nd.h_state = nd.h_rhs = 0.0;
      nd.in_f = -1.0;
      nd.best_edge = nd.heap_pos = nd.out_begin = nd.in_head = nd.prim_begin = -1;
      nd.out_count = 0;
      nd.expanded = false;
      nodes.push_back(nd);
      heading_cs.push_back({1.0, 0.0});
    }
    return id;
  }

  void linkIn(std::int32_t e) {
    Edge& ed = edges[static_cast<size_t>(e)];
    ed.next_in = nodes[ed.to].in_head;
    nodes[ed.to].in_head = e;
  }
  void unlinkIn(std::int32_t e) {
    Edge& ed = edges[static_cast<size_t>(e)];
    std::int32_t* link = &nodes[ed.to].in_head;
    while (*link >= 0 && *link != e) link = &edges[static_cast<size_t>(*link)].next_in;
    if (*link == e) *link = ed.next_in;
    ed.next_in = -1;
  }

  /// After the fine region changed inside @p region: strides ending there move to the cell their
  /// end now belongs to (the LPA* graph change of merging on the new grid). Returns how many moved.
  std::size_t rekeyStrides(const Box2& region) {
    std::size_t moved = 0;
    const std::size_t n_edges = edges.size();
    for (std::size_t i = 0; i < n_edges; ++i) {
      Edge& ed = edges[i];
      if (!ed.alive || ed.prim < 0) continue;
      if (ed.end.x < region.x_min || ed.end.x > region.x_max || ed.end.y < region.y_min || ed.end.y > region.y_max)
        continue;
      // (A stride unlinked while blocked finds its cell when replan() frees it.)
      if (ed.to < 0) continue;
      const std::uint64_t key = cellKey(ed.end);
      if (key == nodes[ed.to].key) continue;
      ++moved;
      const std::int32_t e = static_cast<std::int32_t>(i);
      const std::int32_t old_to = ed.to;
      unlinkIn(e);
      if (nodes[old_to].best_edge == e) {
        recomputeRhs(old_to);
        updateVertex(old_to);
      }
      edges[i].to = -1;
      if (edges[i].blocked) continue;  // linked when replan() frees it
      const std::int32_t v = findOrCreate(key);
      edges[i].to = v;
      linkIn(e);
      if (std::isfinite(nodes[edges[i].from].g)) relax(e);
    }
    return moved;
  }

  /// The reduced cost of a free stride (its end's heuristic computed on first use). Its inputs
  /// stay fixed while the stride lives (a node whose state moves gets new strides).
  double edgeCost(std::int32_t e) {
    Edge& ed = edges[static_cast<size_t>(e)];
    if (std::isnan(ed.h_end)) ed.h_end = potAtEnd(ed);
    return edgeCostNow(ed);
  }
  /// The same without caching the heuristic (for const checks).
  double edgeCostNow(const Edge& ed) const {
    const double step = ed.prim < 0 ? 0.0 : strideCost(ed);  // the goal stride: 0, and h vanishes
    return reducedCost(step, nodes[ed.from].h_state, std::isnan(ed.h_end) ? potAtEnd(ed) : ed.h_end);
  }
  /// A lower bound of edgeCost() that needs no geodesic query (transitions only add).
  double edgeCostLowerBound(const Edge& ed) const {
    if (!std::isnan(ed.h_end)) return edgeCostNow(ed);
    return reducedCost(prims[static_cast<size_t>(ed.prim)].cost, nodes[ed.from].h_state,
                       euclid->GoalRegionHeuristic::costToGo(ed.end));
  }

  /// g + edgeCostLowerBound(ed) < rhs, or (rarely, by rounding) just above it; for a stride not
  /// scored yet without the square root of the Euclidean distance.
  bool mayImprove(const Edge& ed, double g, double rhs) const {
    if (!std::isnan(ed.h_end)) return g + edgeCostNow(ed) < rhs;
    // max(0, cost + h_end - h_from) < rhs - g  <=>  rhs - g > 0 and h_end < rhs - g - cost + h_from.
    const double room = rhs - g;
    if (!(room > 0.0)) return false;
    const double t = room - prims[static_cast<size_t>(ed.prim)].cost + nodes[ed.from].h_state;
    return t > 0.0 && euclid->below(ed.end, t);
  }

  void relax(std::int32_t e) {
    const double g = nodes[edges[static_cast<size_t>(e)].from].g;
    const std::int32_t to = edges[static_cast<size_t>(e)].to;
    if (!mayImprove(edges[static_cast<size_t>(e)], g, nodes[to].rhs)) return;  // cannot improve
    if (!settle(e)) return;                                                    // collides
    const double cand = g + edgeCost(e);
    const Edge& ed = edges[static_cast<size_t>(e)];
    Node& v = nodes[ed.to];
    if (cand < v.rhs) {
      v.rhs = cand;
      v.best_edge = e;
      v.rhs_state = ed.end;
      v.h_rhs = ed.h_end;
      updateVertex(ed.to);
    }
  }

  void recomputeRhs(std::int32_t v) {
    if (v == kStartNode) return;
    double best = kInf;
    std::int32_t best_edge = -1;
    std::int32_t prev = -1;
    for (std::int32_t e = nodes[v].in_head; e >= 0;) {
      const Edge& ed = edges[static_cast<size_t>(e)];
      const std::int32_t next = ed.next_in;
      if (!ed.alive) {  // unlink strides removed since the last scan
        if (prev < 0)
          nodes[v].in_head = next;
        else
          edges[static_cast<size_t>(prev)].next_in = next;
        e = next;
        continue;
      }
      if (ed.blocked) {  // stays linked: replan() may free it again
        prev = e;
        e = next;
        continue;
      }
      const double g = nodes[ed.from].g;
      const bool candidate = g + edgeCostLowerBound(ed) <= best;
      if (candidate && !settle(e)) {  // checked now: it collides
        prev = e;
        e = next;
        continue;
      }
      const double cand = candidate ? g + edgeCost(e) : kInf;
      // On an exact tie keep the state the node already expands from (no needless re-expansion).
      if (cand < best || (cand == best && sameState(edges[static_cast<size_t>(e)].end, nodes[v].state))) {
        best = cand;
        best_edge = e;
      }
      prev = e;
      e = next;
    }
    Node& nd = nodes[v];
    nd.rhs = best;
    nd.best_edge = best_edge;
    if (best_edge >= 0) {
      nd.rhs_state = edges[static_cast<size_t>(best_edge)].end;
      nd.h_rhs = edges[static_cast<size_t>(best_edge)].h_end;
    }
  }

  void killOutEdges(std::int32_t u) {
    const std::int32_t begin = nodes[u].out_begin, count = nodes[u].out_count;
    for (std::int32_t e = begin; e < begin + count; ++e) {
      Edge& ed = edges[static_cast<size_t>(e)];
      if (!ed.alive) continue;
      ed.alive = false;
      if (ed.to >= 0 && nodes[ed.to].best_edge == e) {
        recomputeRhs(ed.to);
        updateVertex(ed.to);
      }
    }
  }

  void generateOutEdges(std::int32_t u) {
    const Pose2D from = nodes[u].state;
    std::int32_t pbegin = 0, pcount = static_cast<std::int32_t>(fixed_count);
    if (!self.sampler_->fixedSet()) {
      if (nodes[u].prim_begin < 0) {
        // The controls depend on the cell only, so a re-expansion reuses them.
        nodes[u].prim_begin = static_cast<std::int32_t>(prims.size());
        self.sampler_->sample(nodes[u].key, &controls);
        for (const GaitCommand& c : controls) {
          Primitive p;
          if (!buildPrimitive(c, &p)) ++self.stats_.dropped_controls;
          prims.push_back(p);
        }
      }
      pbegin = nodes[u].prim_begin;
      pcount = self.sampler_->samplesPerExpansion();
    }
    expansion = StrideCheck::at(*this, u);
    nodes[u].out_begin = static_cast<std::int32_t>(edges.size());
    // Passes over the new strides, so that the cache misses of one pass overlap across the strides:
    // end poses and cell keys (prefetching the index slots), the index lookups (prefetching the
    // nodes), then the links and relaxations. A stride is checked for collisions only when it
    // could improve its cell (relax()).
    const double c = expansion.c, s = expansion.s;
    const std::size_t first = edges.size();
    end_keys.clear();
    for (std::int32_t i = pbegin; i < pbegin + pcount; ++i) {
      const Primitive& p = prims[static_cast<size_t>(i)];
      if (!p.valid) continue;
      // Built in place: a stack copy reloads the fields written one by one in wider moves, which
      // stalls on store forwarding.
      edges.emplace_back();
      Edge& ed = edges.back();
      ed.end.x = from.x + c * p.ex - s * p.ey;
      ed.end.y = from.y + s * p.ex + c * p.ey;
      double th = from.yaw + p.dtheta;
      if (th > M_PI)
        th -= 2.0 * M_PI;
      else if (th <= -M_PI)
        th += 2.0 * M_PI;
      ed.end.yaw = th;
      const std::uint64_t key = cellKey(ed.end);
      index.prefetch(key);
      end_keys.push_back(key);
      ed.from = u;
      ed.to = -1;
      ed.prim = i;
      ed.next_in = -1;
      ed.alive = true;
      ed.blocked = ed.near = ed.checked = false;
      ed.h_end = std::numeric_limits<double>::quiet_NaN();  // computed on first use
    }
    const std::size_t last = edges.size();
    for (std::size_t e = first; e < last; ++e) {
      const std::int32_t to = findOrCreate(end_keys[e - first]);
      edges[e].to = to;
      __builtin_prefetch(&nodes[static_cast<size_t>(to)]);
    }
    for (std::size_t e = first; e < last; ++e) {
      linkIn(static_cast<std::int32_t>(e));
      relax(static_cast<std::int32_t>(e));
    }
    expansion.node = -1;
    if (goal.contains(from.x, from.y)) {
      Edge ed;
      ed.end = from;
      ed.h_end = 0.0;  // the heuristic vanishes in the goal region
      ed.blocked = false;
      ed.near = false;
      ed.checked = true;
      ed.from = u;
      ed.to = kGoalNode;
      ed.prim = -1;
      ed.next_in = -1;
      ed.alive = true;
      edges.push_back(ed);
      const std::int32_t e = static_cast<std::int32_t>(edges.size() - 1);
      linkIn(e);
      relax(e);
    }
    nodes[u].out_count = static_cast<std::int32_t>(edges.size()) - nodes[u].out_begin;
    nodes[u].expanded = true;
  }

  /// Cosine and sine of the heading of @p end, the end of stride @p e (-1: the start): the stride's
  /// start node's turned by its dtheta (a live stride starts at its node's current state).
  std::array<double, 2> headingOf(std::int32_t e, const Pose2D& end) const {
    if (e < 0) return {std::cos(end.yaw), std::sin(end.yaw)};
    return endHeading(edges[static_cast<size_t>(e)]);
  }
  /// The same for a stride of a primitive (not the goal stride).
  std::array<double, 2> endHeading(const Edge& ed) const {
    const Primitive& p = prims[static_cast<size_t>(ed.prim)];
    const std::array<double, 2>& f = heading_cs[static_cast<size_t>(ed.from)];
    return {f[0] * p.cos_dtheta - f[1] * p.sin_dtheta, f[1] * p.cos_dtheta + f[0] * p.sin_dtheta};
  }

  void expandOverconsistent(std::int32_t u) {
    if (u == kGoalNode) return;
    Node& nd = nodes[u];
    if (!nd.expanded || !sameState(nd.state, nd.rhs_state) || nd.in_f != rhsF(nd)) {
      // A cheaper stride moved the node's state (or came with another f): its strides change with it.
      if (nd.expanded) {
        ++self.stats_.state_changes;
        killOutEdges(u);
      }
      nodes[u].state = nodes[u].rhs_state;
      heading_cs[static_cast<size_t>(u)] = headingOf(nodes[u].best_edge, nodes[u].state);
      nodes[u].h_state = nodes[u].h_rhs;
      nodes[u].in_f = rhsF(nodes[u]);
      generateOutEdges(u);
    } else {
      const std::int32_t begin = nd.out_begin, count = nd.out_count;
      for (std::int32_t e = begin; e < begin + count; ++e) {
        const Edge& ed = edges[static_cast<size_t>(e)];
        if (ed.alive && ed.to >= 0 && !ed.blocked) relax(e);
      }
    }
    const Pose2D& st = nodes[u].state;
    const double d_sq = (st.x - goal.x) * (st.x - goal.x) + (st.y - goal.y) * (st.y - goal.y);
    if (d_sq < best_partial_distance_sq) {
      best_partial_distance_sq = d_sq;
      best_partial = u;
    }
  }

  void expandUnderconsistent(std::int32_t u) {
    const std::int32_t begin = nodes[u].out_begin, count = nodes[u].out_count;
    for (std::int32_t e = begin; e < begin + count; ++e) {
      const Edge& ed = edges[static_cast<size_t>(e)];
      if (ed.alive && ed.to >= 0 && nodes[ed.to].best_edge == e) {
        recomputeRhs(ed.to);
        updateVertex(ed.to);
      }
    }
  }

  /// The first locally inconsistent node on the goal's back-pointer path, or -1.
  std::int32_t inconsistentOnGoalPath() const {
    std::size_t steps = 0;
    for (std::int32_t n = kGoalNode; n != kStartNode && steps <= nodes.size(); ++steps) {
      const std::int32_t e = nodes[n].best_edge;
      if (e < 0) return -1;
      n = edges[static_cast<size_t>(e)].from;
      if (inconsistent(nodes[n])) return n;
    }
    return -1;
  }

  SearchEnd computeShortestPath(Clock::time_point deadline, std::size_t* expansions) {
    *expansions = 0;
    const std::size_t limit = static_cast<std::size_t>(self.params_.max_expansions);
    while (!heap.empty()) {
      const HeapKey goal_key = HeapKey::of(calcKey(kGoalNode));
      const Node& gn = nodes[kGoalNode];
      std::int32_t u = heap[0].node;
      if (!(heap[0].key < goal_key) && gn.rhs == gn.g) {
        // LPA*'s condition holds, but a node of the goal's path may still expand from a state that a
        // cheaper stride has replaced (its key can exceed the goal's when the new state lies
        // farther from the goal). Its old strides are not part of the graph any more: settle it
        // first, out of key order, then test again.
        u = inconsistentOnGoalPath();
        if (u < 0) return SearchEnd::kConverged;
      }
      if (*expansions >= limit) return SearchEnd::kExpansionLimit;
      if (*expansions % kDeadlineCheckPeriod == 0 && Clock::now() >= deadline) return SearchEnd::kDeadline;
      heapRemove(u);
      ++*expansions;
      if (nodes[u].g >= nodes[u].rhs) {  // over-consistent, or consistent with a moved state
        nodes[u].g = nodes[u].rhs;
        expandOverconsistent(u);
      } else {
        nodes[u].g = kInf;
        ++self.stats_.underconsistent;
        expandUnderconsistent(u);
        updateVertex(u);
      }
    }
    return std::isfinite(nodes[kGoalNode].g) ? SearchEnd::kConverged : SearchEnd::kExhausted;
  }

  double pot(const Pose2D& s) const { return heuristic->costToGo(s); }
  /// pot() at the end of stride @p ed, its heading turned from its node's (no sine or cosine).
  double potAtEnd(const Edge& ed) const {
    if (ed.prim < 0) return pot(ed.end);  // the goal stride
    const std::array<double, 2> cs = endHeading(ed);
    return heuristic->costToGo(ed.end, cs[0], cs[1]);
  }
  static double reducedCost(double cost, double h_from, double h_to) {
    return std::max(0.0, cost + h_to - h_from);  // >= 0 up to rounding: h is consistent
  }

  void makeHeuristic(double cost_per_metre);

  /// The map's walls are the ones the search's heuristic chose its walls from (the choice depends
  /// on them, the start and the goal only).
  bool searchWallsCurrent() const;

  void updateWalls();

  void resetSearch() {
    nodes.clear();
    edges.clear();
    heap.clear();
    heading_cs.clear();
    index.clear();
    if (!self.sampler_->fixedSet()) {
      prims.clear();
      samples.clear();
    }
    best_partial = -1;
    best_partial_distance_sq = kInf;
    pending = Box2();
    pending_fine = Box2();
    has_search = false;
  }

  // ---- validity of the request ----
  bool validStart(const Pose2D& s, std::string* why) const;
  bool validGoal(const GoalRegion& goal_region, std::string* why) const;

  Plan extract(std::int32_t last, PlanStatus status, std::string message) const;

  Plan finish(SearchEnd end, std::size_t expansions) const;
};

}  // namespace sbmpo_planner
