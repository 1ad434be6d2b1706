#include "sbmpo_planner/planner.h"

#include "sbmpo_planner/heuristic.h"

#include <sys/mman.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>

namespace sbmpo_planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};
constexpr std::uint64_t kGoalKey = ~std::uint64_t{0} - 1;
constexpr std::int32_t kGoalNode = 0;
constexpr std::int32_t kStartNode = 1;
constexpr int kDeadlineCheckPeriod = 32;
/// Storage for this many expansions is reserved when a planner is made (address space only: pages
/// come as a search touches them), so that the first search does not grow it by copying.
constexpr std::size_t kReservedExpansions = 8192;

/// Blocks aligned to cache lines; blocks of 2 MB and more (a search's strides and nodes) aligned
/// to 2 MB and offered to the kernel for transparent huge pages, so that a first search takes a few
/// huge-page faults instead of thousands of 4 kB ones (docs/planner.md, "First solve").
template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHuge = std::size_t{2} << 20;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHuge) {  // cache-line aligned (the nodes are laid out in lines)
      void* p = std::aligned_alloc(64, (bytes + 63) & ~std::size_t{63});
      if (p == nullptr) throw std::bad_alloc();
      return static_cast<T*>(p);
    }
    const std::size_t rounded = (bytes + kHuge - 1) & ~(kHuge - 1);  // aligned_alloc wants a multiple
    void* p = std::aligned_alloc(kHuge, rounded);
    if (p == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    madvise(p, rounded, MADV_HUGEPAGE);  // a hint: refused is fine
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t /*n*/) { std::free(p); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const { return false; }
};

/// Open-addressing hash map from cell key to node index (linear probing, power-of-two capacity).
/// A key and its value share a slot, so a probe touches one cache line.
class CellIndex {
 public:
  /// Room for @p n keys before the first growth.
  void reserve(std::size_t n) {
    std::size_t capacity = 1024;
    while (capacity < 2 * n) capacity *= 2;
    if (capacity > slots_.size()) resize(capacity);
  }
  void clear() {
    if (slots_.empty()) resize(1024);
    std::fill(slots_.begin(), slots_.end(), Slot{kEmptyKey, -1});
    size_ = 0;
  }
  std::int32_t find(std::uint64_t key) const {
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (slots_[i].key == key) return slots_[i].value;
      if (slots_[i].key == kEmptyKey) return -1;
    }
  }
  /// Starts loading the slot of @p key (a hint; a later find or insert of it then hits the cache).
  void prefetch(std::uint64_t key) const { __builtin_prefetch(&slots_[slot(key)]); }
  /// The value stored for @p key, inserting @p value first if the key is new.
  std::int32_t findOrInsert(std::uint64_t key, std::int32_t value, bool* inserted) {
    if (2 * (size_ + 1) > slots_.size()) resize(2 * slots_.size());
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (slots_[i].key == key) {
        *inserted = false;
        return slots_[i].value;
      }
      if (slots_[i].key == kEmptyKey) {
        slots_[i] = {key, value};
        ++size_;
        *inserted = true;
        return value;
      }
    }
  }

 private:
  struct Slot {
    std::uint64_t key;
    std::int32_t value;
  };
  std::size_t slot(std::uint64_t key) const { return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_); }
  void resize(std::size_t capacity) {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(capacity, Slot{kEmptyKey, -1});
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    size_ = 0;
    for (const Slot& sl : old) {
      if (sl.key == kEmptyKey) continue;
      bool inserted;
      findOrInsert(sl.key, sl.value, &inserted);
    }
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0, size_ = 0;
  int shift_ = 64;
};

struct Key {
  double k1, k2;
};

/// A control with everything an expansion needs, in the frame of the stride's start pose.
struct Primitive {
  Control u;
  Prediction prediction;
  double duration, energy, length, cost;
  double ex, ey, dtheta;  //!< end offset (dtheta not wrapped)
  double cos_dtheta, sin_dtheta;  //!< of dtheta: turn a heading's cosine and sine by the stride
  double reach;           //!< largest distance of a checked position from the start [m]
  std::int32_t samples_begin, samples_count;
  bool valid;
};

struct PoseSample {
  double x, y, theta;
};

/// Two cache lines, the nodes' array aligned to them: the first holds what every stride into the
/// node touches (rhs, and the head of the incoming list it joins), what a stride that improves the
/// node writes and what queueing it then reads; the second what expanding the node needs.
struct alignas(64) Node {
  double g, rhs;
  double h_rhs;     //!< heuristic of rhs_state
  State rhs_state;  //!< end state of best_edge
  std::int32_t best_edge, heap_pos;
  std::int32_t in_head;  //!< first incoming stride (Edge::next_in links the rest)
  bool expanded;
  std::uint64_t key;
  State state;      //!< the state its strides start from (valid once expanded)
  double in_f;      //!< f of the stride that delivered state (-1: none, the start); see Planner::transitionCost()
  double h_state;   //!< heuristic of state
  std::int32_t out_begin, out_count, prim_begin;
};
static_assert(sizeof(Node) == 128 && offsetof(Node, key) == 64 && offsetof(Node, in_head) < 64, "a node is two cache lines (see above)");

/// A stride of the graph. Kept small (56 bytes): a search writes tens of thousands, and the bytes
/// written are a good part of its time (72-byte strides padded to 136 bytes took 15 % longer). Its
/// cost and cell key are recomputed where needed (the cell is nodes[to].key once linked).
struct Edge {
  State end;
  double h_end;  //!< heuristic of end, NaN until needed
  std::int32_t from, to, prim, next_in;  //!< prim -1: the goal stride (stays in place, costs nothing)
  bool blocked;  //!< the stride collides (false until checked)
  bool alive;    //!< (the four flags side by side keep the stride at 56 bytes)
  bool near;     //!< the stride enters the keep-clear zone (PlannerParams::soft_inflation; false until checked)
  bool checked;  //!< blocked and near are known (see Planner::Impl::settle())
};
static_assert(sizeof(Edge) == 56, "the stride's size is measured (see above)");

/// A queue key as the bit patterns of its two doubles, which are non-negative (costs and
/// heuristics; -0.0 becomes +0.0) and then order like the doubles. The heap compares integers, so
/// picking the smaller child needs no branch on the outcome, which cannot be predicted.
struct HeapKey {
  std::uint64_t k1, k2;
  static HeapKey of(const Key& k) {
    HeapKey h;
    const double a = k.k1 + 0.0, b = k.k2 + 0.0;
    std::memcpy(&h.k1, &a, sizeof a);
    std::memcpy(&h.k2, &b, sizeof b);
    return h;
  }
  bool operator<(const HeapKey& o) const { return (k1 < o.k1) | ((k1 == o.k1) & (k2 < o.k2)); }
};

struct HeapEntry {
  HeapKey key;
  std::int32_t node;
};

/// floor() as an integer; truncation for the usual non-negative argument (cells of the map), which
/// is the same and much cheaper in the expansion loop.
inline std::int64_t floorToInt(double v) {
  return v >= 0.0 ? static_cast<std::int64_t>(v) : static_cast<std::int64_t>(std::floor(v));
}

bool sameState(const State& a, const State& b) { return a.x == b.x && a.y == b.y && a.theta == b.theta; }

enum class SearchEnd { kConverged, kExhausted, kExpansionLimit, kDeadline };

/// The masks of the hard checker and of the keep-clear zone's side by side, so that testing a pose
/// against both loads one cache line, and their clearances likewise; indexed by
/// CollisionChecker::cellIndex() of either checker (they share the map).
struct ZoneMasks {
  std::vector<std::array<std::uint64_t, 2>> cells;
  std::vector<std::array<float, 2>> clearances;
  void build(const CollisionChecker& hard, const CollisionChecker& zone) {
    const std::size_t n = hard.masks().size();
    cells.resize(n);
    clearances.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      cells[i] = {hard.masks()[i], zone.masks()[i]};
      clearances[i] = {hard.clearances()[i], zone.clearances()[i]};
    }
  }
};

}  // namespace

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kExact: return "exact";
    case PlanStatus::kApproximate: return "approximate";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kInvalidGoal: return "invalid_goal";
  }
  return "unknown";
}

struct Planner::Impl {
  Impl(Planner& owner) : self(owner), checker(owner.params_.footprint), soft_checker(softFootprint(owner.params_)) {
    parsePropagation(owner.params_.propagation, &mode);
  }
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
  std::vector<Control> controls;
  double model_bound = -1.0;  // lazily computed Model/CostFunction bound

  std::vector<Node, HugePageAllocator<Node>> nodes;
  std::vector<Edge, HugePageAllocator<Edge>> edges;
  std::vector<HeapEntry> heap;
  /// Cosine and sine of each node's heading (state.theta), turned from its predecessor's by its
  /// stride's dtheta when the state is set (headingOf()): one multiply-add where a call to sincos
  /// cost 3 % of a search. Every test of a node's strides uses these.
  std::vector<std::array<double, 2>> heading_cs;
  CellIndex index;

  bool has_search = false;
  State start;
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
  std::vector<Box2> walls;         // for the geodesic heuristic, of the current map
  std::vector<Box2> search_candidates;  // the map's walls the current search's heuristic chose from
  std::int32_t best_partial = -1;
  double best_partial_distance_sq = kInf;  //!< squared (the order is the same, no square root per expansion)
  Box2 pending;
  double inv_xy = 1.0, inv_heading = 1.0;
  int heading_cells = 1;                  //!< of the current search (params' or refined)
  double xy_shift = 0.0;                  //!< [cells] x/y cell boundaries moved by this (shift_on_exhaustion)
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
  std::uint64_t cellKey(const State& s) const {
    const OccupancyGrid& g = checker.grid();
    const bool fine = inFineRegion(s.x, s.y);
    const double inv = fine ? inv_xy_fine : inv_xy;
    const std::int64_t ix = floorToInt((s.x - g.origin_x) * inv + xy_shift) + (1 << 20);
    // Fine cells are a key space of their own (bit 54; coarse keys stay below 2^54).
    const std::int64_t iy = floorToInt((s.y - g.origin_y) * inv + xy_shift) + (1 << 20) + (fine ? kFineFlag : 0);
    // Heading 0 lies at a cell centre, so straight runs do not straddle two cells.
    std::int64_t it = static_cast<std::int64_t>((s.theta + M_PI) * inv_heading + 0.5);
    if (it >= heading_cells) it -= heading_cells;
    return (static_cast<std::uint64_t>(ix) << 33) | (static_cast<std::uint64_t>(iy) << 12) | static_cast<std::uint64_t>(it);
  }

  // ---- primitives ----
  bool buildPrimitive(const Control& u, Primitive* p) {
    p->u = u;
    p->valid = false;
    p->samples_begin = static_cast<std::int32_t>(samples.size());
    p->samples_count = 0;
    if (!self.model_->domain().contains(u)) return false;
    p->prediction = self.model_->predict(u);
    const Stride st = self.model_->propagate(State{}, u, p->prediction);
    p->duration = st.duration;
    p->energy = st.energy;
    p->length = st.length;
    p->cost = self.cost_->stepCost(st);
    if (!(std::isfinite(p->cost) && p->cost > 0.0 && std::isfinite(st.length) && st.length > 0.0)) return false;
    const Eigen::Vector3d end = strideOffset(p->prediction, st.duration, 1.0, mode);
    p->ex = end.x();
    p->ey = end.y();
    p->dtheta = end.z();
    p->cos_dtheta = std::cos(p->dtheta);
    p->sin_dtheta = std::sin(p->dtheta);
    // Spacing of at most positionStep() along the path (length >= chord) and headingStep() in yaw.
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(st.length / checker.positionStep(),
                                                                     std::abs(p->dtheta) / checker.headingStep()))));
    p->reach = 0.0;
    // The end pose first: most colliding strides are caught there.
    for (int k = n; k >= 1; --k) {
      const Eigen::Vector3d o = k == n ? end : strideOffset(p->prediction, st.duration, static_cast<double>(k) / n, mode);
      samples.push_back({o.x(), o.y(), o.z()});
      p->reach = std::max(p->reach, std::hypot(o.x(), o.y()));
    }
    p->samples_count = n;
    p->valid = true;
    return true;
  }

  void buildFixedPrimitives() {
    const double res = checker.grid().resolution;
    if (fixed_count > 0 && prims_resolution == res) {
      prims.resize(fixed_count);
      return;
    }
    prims.clear();
    samples.clear();
    self.sampler_->sample(0, &controls);
    for (const Control& u : controls) {
      Primitive p;
      buildPrimitive(u, &p);
      prims.push_back(p);
    }
    fixed_count = prims.size();
    prims_resolution = res;
  }

  std::size_t fixedSampleCount() const {
    return fixed_count == 0 ? 0 : static_cast<std::size_t>(prims[fixed_count - 1].samples_begin + prims[fixed_count - 1].samples_count);
  }

  bool strideFree(const State& from, double c, double s, const Primitive& p) const {
    return strideFreeOf(checker, from, c, s, p);
  }
  bool strideFreeOf(const CollisionChecker& ch, const State& from, double c, double s, const Primitive& p) const {
    const PoseSample* smp = samples.data() + p.samples_begin;
    for (std::int32_t k = 0; k < p.samples_count; ++k) {
      const double x = from.x + c * smp[k].x - s * smp[k].y;
      const double y = from.y + s * smp[k].x + c * smp[k].y;
      if (ch.blocked(x, y, from.theta + smp[k].theta)) return false;
    }
    return true;
  }
  /// True when the (free) stride enters the keep-clear zone; @p soft_clearance is the zone
  /// checker's clearance at the stride's start less a cell diagonal (open space: one lookup).
  bool strideNear(const State& from, double c, double s, const Primitive& p, double soft_clearance) const {
    if (!softZone() || p.reach < soft_clearance) return false;
    return !strideFreeOf(soft_checker, from, c, s, p);
  }
  double softClearance(const State& from) const {
    return softZone() ? soft_checker.clearance(from.x, from.y) - soft_checker.cellDiagonal() : kInf;
  }

  /// What checking a node's strides needs once per node: its heading's cosine and sine, and the
  /// clearances at its state (in open space one lookup clears every stride).
  struct StrideCheck {
    std::int32_t node = -1;  //!< the node these belong to (-1: none)
    double c = 1.0, s = 0.0, clearance = 0.0, soft_clearance = 0.0;
    static StrideCheck at(const Impl& m, std::int32_t n) {
      const State& from = m.nodes[n].state;
      StrideCheck k;
      k.node = n;
      k.c = m.heading_cs[static_cast<size_t>(n)][0];
      k.s = m.heading_cs[static_cast<size_t>(n)][1];
      if (m.softZone()) {  // both from one line (0 outside the map, as clearance())
        const std::ptrdiff_t i = m.checker.cellIndex(from.x, from.y);
        const std::array<float, 2> cl = i < 0 ? std::array<float, 2>{0.0f, 0.0f} : m.zone_masks.clearances[static_cast<size_t>(i)];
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
    const State& from = nodes[ed.from].state;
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
        const int bin = CollisionChecker::headingBin(from.theta + smp[j].theta);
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

  double costPerMetre() {
    if (self.sampler_->fixedSet()) {
      // Exact for the search graph: every stride it contains is one of these.
      double w = kInf;
      for (std::size_t i = 0; i < fixed_count; ++i) {
        const Primitive& p = prims[i];
        const double chord = std::hypot(p.ex, p.ey);
        if (p.valid && chord > 0.0) w = std::min(w, p.cost / chord);
      }
      return std::isfinite(w) ? w : 0.0;
    }
    if (model_bound < 0.0) model_bound = self.cost_->costPerMetreLowerBound(*self.model_);
    return model_bound;
  }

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
        if (k < old) siftUp(pos); else siftDown(pos);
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
      if (ed.end.x < region.x_min || ed.end.x > region.x_max || ed.end.y < region.y_min || ed.end.y > region.y_max) continue;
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
    if (std::isnan(ed.h_end)) ed.h_end = pot(ed.end);
    return edgeCostNow(ed);
  }
  /// The same without caching the heuristic (for const checks).
  double edgeCostNow(const Edge& ed) const {
    const double step = ed.prim < 0 ? 0.0 : strideCost(ed);  // the goal stride: 0, and h vanishes
    return reducedCost(step, nodes[ed.from].h_state, std::isnan(ed.h_end) ? pot(ed.end) : ed.h_end);
  }
  /// A lower bound of edgeCost() that needs no geodesic query (transitions only add).
  double edgeCostLowerBound(const Edge& ed) const {
    if (!std::isnan(ed.h_end)) return edgeCostNow(ed);
    return reducedCost(prims[static_cast<size_t>(ed.prim)].cost, nodes[ed.from].h_state, euclid->GoalRegionHeuristic::costToGo(ed.end));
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
    if (!settle(e)) return;  // collides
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
        if (prev < 0) nodes[v].in_head = next; else edges[static_cast<size_t>(prev)].next_in = next;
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
    const State from = nodes[u].state;
    std::int32_t pbegin = 0, pcount = static_cast<std::int32_t>(fixed_count);
    if (!self.sampler_->fixedSet()) {
      if (nodes[u].prim_begin < 0) {
        // The controls depend on the cell only, so a re-expansion reuses them.
        nodes[u].prim_begin = static_cast<std::int32_t>(prims.size());
        self.sampler_->sample(nodes[u].key, &controls);
        for (const Control& c : controls) {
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
      double th = from.theta + p.dtheta;
      if (th > M_PI) th -= 2.0 * M_PI; else if (th <= -M_PI) th += 2.0 * M_PI;
      ed.end.theta = th;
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
  std::array<double, 2> headingOf(std::int32_t e, const State& end) const {
    if (e < 0) return {std::cos(end.theta), std::sin(end.theta)};
    const Edge& ed = edges[static_cast<size_t>(e)];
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
    const State& st = nodes[u].state;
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

  double pot(const State& s) const { return heuristic->costToGo(s); }
  static double reducedCost(double cost, double h_from, double h_to) {
    return std::max(0.0, cost + h_to - h_from);  // >= 0 up to rounding: h is consistent
  }

  void makeHeuristic(double cost_per_metre) {
    search_candidates = walls;
    self.stats_.heuristic_walls = 0;
    euclid = std::make_unique<GoalRegionHeuristic>(goal, params().heuristic == "none" ? 0.0 : cost_per_metre);
    if (params().heuristic == "none") {
      heuristic = std::make_unique<ZeroHeuristic>();
    } else if (params().heuristic == "geodesic") {
      const std::vector<Box2> around = params().wall_selection == "all" ? walls : wallsOnTheWay(goal, start.x, start.y, walls);
      auto geodesic = std::make_unique<GeodesicHeuristic>(goal, cost_per_metre, around, gridBounds(checker.grid()));
      self.stats_.heuristic_walls = geodesic->walls().size();
      heuristic = std::move(geodesic);
    } else {
      heuristic = std::make_unique<GoalRegionHeuristic>(goal, cost_per_metre);
    }
  }

  /// The map's walls are the ones the search's heuristic chose its walls from (the choice depends
  /// on them, the start and the goal only).
  bool searchWallsCurrent() const {
    if (walls.size() != search_candidates.size()) return false;
    for (std::size_t i = 0; i < walls.size(); ++i) {
      const Box2& a = walls[i];
      const Box2& b = search_candidates[i];
      if (a.x_min != b.x_min || a.y_min != b.y_min || a.x_max != b.x_max || a.y_max != b.y_max) return false;
    }
    return true;
  }

  void updateWalls() {
    walls.clear();
    if (params().heuristic == "geodesic") walls = extractWalls(checker, params().wall_min_length, params().max_walls);
  }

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
  bool validStart(const State& s, std::string* why) const {
    const OccupancyGrid& g = checker.grid();
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.theta)) return *why = "start pose is not finite", false;
    int ix, iy;
    g.worldToCell(s.x, s.y, &ix, &iy);
    if (!g.cellInMap(ix, iy)) return *why = "start lies outside the map", false;
    if (g.at(ix, iy) != 0) return *why = "start lies inside an obstacle", false;
    if (checker.blocked(s.x, s.y, s.theta)) return *why = "the footprint at the start touches an obstacle or leaves the map", false;
    return true;
  }
  bool validGoal(const GoalRegion& goal_region, std::string* why) const {
    const OccupancyGrid& g = checker.grid();
    if (!std::isfinite(goal_region.x) || !std::isfinite(goal_region.y)) return *why = "goal is not finite", false;
    if (!(std::isfinite(goal_region.tolerance) && goal_region.tolerance > 0.0)) return *why = "goal tolerance must be positive", false;
    int ix, iy;
    g.worldToCell(goal_region.x, goal_region.y, &ix, &iy);
    if (!g.cellInMap(ix, iy)) return *why = "goal lies outside the map", false;
    if (g.at(ix, iy) != 0) return *why = "goal lies inside an obstacle", false;
    // Some pose with its centre in the disc must be free for at least one heading.
    const int r = static_cast<int>(std::ceil(goal_region.tolerance / g.resolution));
    for (int jy = iy - r; jy <= iy + r; ++jy) {
      for (int jx = ix - r; jx <= ix + r; ++jx) {
        const double cx = g.origin_x + (jx + 0.5) * g.resolution, cy = g.origin_y + (jy + 0.5) * g.resolution;
        if (goal_region.contains(cx, cy) && checker.cellMask(jx, jy) != ~std::uint64_t{0}) return true;
      }
    }
    *why = "no pose in the goal region is collision-free for the footprint";
    return false;
  }

  Plan extract(std::int32_t last, PlanStatus status, std::string message) const {
    Plan plan;
    plan.status = status;
    plan.message = std::move(message);
    plan.start = start;
    plan.goal = goal;
    std::vector<std::int32_t> chain;
    std::int32_t n = last;
    while (n != kStartNode && n >= 0 && chain.size() <= nodes.size()) {
      const std::int32_t e = nodes[n].best_edge;
      if (e < 0) break;
      if (edges[static_cast<size_t>(e)].prim >= 0) chain.push_back(e);
      n = edges[static_cast<size_t>(e)].from;
    }
    double prev_f = -1.0;  // the plan starts from a stand (or an unknown stride): no transition
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const Edge& ed = edges[static_cast<size_t>(*it)];
      const Primitive& p = prims[static_cast<size_t>(ed.prim)];
      PlannedStride s;
      s.control = p.u;
      s.prediction = p.prediction;
      s.duration = p.duration;
      s.transition_energy = self.transitionEnergy(prev_f, p.u.f);
      s.energy = p.energy + s.transition_energy;
      s.length = p.length;
      s.cost = stepCost(p, ed.near) + self.transitionCost(prev_f, p.u.f);
      prev_f = p.u.f;
      s.end = ed.end;
      plan.cost += s.cost;
      plan.energy += s.energy;
      plan.distance += s.length;
      plan.duration += s.duration;
      plan.strides.push_back(s);
    }
    return plan;
  }

  Plan finish(SearchEnd end, std::size_t expansions) const {
    const Node& gn = nodes[kGoalNode];
    const std::string n = std::to_string(expansions) + " expansions";
    Plan plan;
    if (end == SearchEnd::kConverged && std::isfinite(gn.g)) {
      plan = extract(kGoalNode, PlanStatus::kExact, "goal reached, optimal over the search graph (" + n + ")");
    } else if (end == SearchEnd::kExhausted) {
      plan = extract(-1, PlanStatus::kNoPath, "goal unreachable: search space exhausted after " + n);
    } else {
      const bool deadline = end == SearchEnd::kDeadline;
      const std::string why = deadline ? "deadline passed" : "max_expansions reached";
      if (std::isfinite(gn.rhs)) {
        plan = extract(kGoalNode, PlanStatus::kApproximate, why + ": goal reached without proof of optimality (" + n + ")");
      } else if (self.params_.allow_approximate && best_partial >= 0) {
        plan = extract(best_partial, PlanStatus::kApproximate,
                       why + ": path to the node nearest the goal (" + n + ")");
      } else {
        plan = extract(-1, deadline ? PlanStatus::kTimeout : PlanStatus::kNoPath, why + " before reaching the goal (" + n + ")");
      }
    }
    plan.expansions = expansions;
    return plan;
  }
};

Planner::Planner(std::shared_ptr<const Model> model, std::unique_ptr<Sampler> sampler,
                 std::unique_ptr<CostFunction> cost, const PlannerParams& params)
    : model_(std::move(model)), sampler_(std::move(sampler)), cost_(std::move(cost)), params_(params),
      impl_(std::make_unique<Impl>(*this)) {
  energy_cost_ = cost_->name() == "energy";
  impl_->setResolution(0);
  impl_->nodes.reserve(kReservedExpansions * 5 / 4);  // 1.2 nodes per expansion on the bundled problems
  impl_->edges.reserve(kReservedExpansions * static_cast<std::size_t>(sampler_->samplesPerExpansion() + 1));
  impl_->heap.reserve(kReservedExpansions);
  impl_->heading_cs.reserve(kReservedExpansions * 5 / 4);
  impl_->index.reserve(kReservedExpansions * 5 / 4);
}

Planner::~Planner() = default;

double cheapestStraightFrequency(const Model& model, const CostFunction& cost, const ControlDomain& domain) {
  constexpr int kSteps = 1000;
  const double dy = 0.5 * (domain.dy_min + domain.dy_max);
  double best_f = domain.f_max, best_cost = kInf, best_energy = kInf;
  for (int i = 0; i <= kSteps; ++i) {
    const Control u{domain.f_min + (domain.f_max - domain.f_min) * i / kSteps, dy};
    if (!model.domain().contains(u)) continue;
    const Stride st = model.propagate(State{}, u);
    const double chord = std::hypot(st.end.x, st.end.y);
    if (!(chord > 0.0)) continue;
    const double c = cost.stepCost(st) / chord, e = st.energy / chord;
    if (!(std::isfinite(c) && c > 0.0)) continue;
    // Equal within rounding (the distance cost is 1 per metre for every f): the cheaper in energy.
    const bool tie = best_cost < kInf && std::abs(c - best_cost) <= 1e-9 * best_cost;
    if ((c < best_cost && !tie) || (tie && e < best_energy)) {
      best_f = u.f;
      best_cost = std::min(c, best_cost);
      best_energy = e;
    }
  }
  return best_f;
}

Status makePlannerSampler(const PlannerParams& params, const Model& model, const CostFunction& cost,
                          const ControlDomain& domain, int n, std::unique_ptr<Sampler>* out) {
  double f = 0.0;
  if (params.sampler == "turns") {
    f = params.turn_frequency > 0.0 ? params.turn_frequency : cheapestStraightFrequency(model, cost, domain);
  }
  return makeSampler(params.sampler, domain, n, params.seed, out, f);
}

Status Planner::create(const PlannerParams& params, std::shared_ptr<const Model> model, std::unique_ptr<Planner>* out) {
  const Status valid = params.validate();
  if (!valid.ok()) return valid;
  if (!model) return Status::failure("planner needs a model");
  Propagation mode;
  parsePropagation(params.propagation, &mode);
  if (mode != model->propagation()) {
    return Status::failure(std::string("params.propagation is '") + params.propagation + "' but the model propagates '" +
                           toString(model->propagation()) + "'");
  }
  // The plan's controls: the model's domain with DY turn_margin inside its bounds.
  ControlDomain domain = model->domain();
  domain.dy_min += params.turn_margin;
  domain.dy_max -= params.turn_margin;
  if (!(domain.dy_min < domain.dy_max)) {
    return Status::failure("turn_margin " + std::to_string(params.turn_margin) + " leaves no DY of the model's range [" +
                           std::to_string(model->domain().dy_min) + ", " + std::to_string(model->domain().dy_max) + "]");
  }
  std::unique_ptr<CostFunction> cost;
  Status s = makeCostFunction(params.cost, &cost);
  if (!s.ok()) return s;
  std::unique_ptr<Sampler> sampler;
  s = makePlannerSampler(params, *model, *cost, domain, params.samples_per_expansion, &sampler);
  if (!s.ok()) return s;
  *out = std::make_unique<Planner>(std::move(model), std::move(sampler), std::move(cost), params);
  return Status::success();
}

Status Planner::setMap(const OccupancyGrid& grid) {
  Status s = impl_->checker.setMap(grid);
  if (s.ok() && impl_->softZone()) s = impl_->soft_checker.setMap(grid);
  if (s.ok() && impl_->softZone()) impl_->zone_masks.build(impl_->checker, impl_->soft_checker);
  impl_->has_map = s.ok();
  impl_->resetSearch();
  if (s.ok()) impl_->updateWalls();
  return s;
}

Status Planner::updateMap(const OccupancyGrid& grid) {
  if (!impl_->has_map || !sameGeometry(impl_->checker.grid(), grid)) return setMap(grid);
  const Box2 changed = changedRegion(impl_->checker.grid(), grid);
  Status s = impl_->checker.setMap(grid);
  if (s.ok() && impl_->softZone()) s = impl_->soft_checker.setMap(grid);
  if (s.ok() && impl_->softZone()) impl_->zone_masks.build(impl_->checker, impl_->soft_checker);
  if (!s.ok()) {
    impl_->has_map = false;
    impl_->resetSearch();
    return s;
  }
  impl_->pending.extend(changed);
  impl_->updateWalls();
  impl_->pending_fine.extend(impl_->fineRegionChange(changed));
  return Status::success();
}

void Planner::clear() { impl_->resetSearch(); }
bool Planner::hasSearch() const { return impl_->has_search; }
const CollisionChecker& Planner::collisionChecker() const { return impl_->checker; }

Plan Planner::solve(const State& start, const GoalRegion& goal) {
  return solve(start, goal, Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(params_.time_limit)));
}

Plan Planner::solve(const State& start_in, const GoalRegion& goal, Clock::time_point deadline) {
  const Clock::time_point t0 = Clock::now();
  Impl& m = *impl_;
  stats_ = SearchStats();
  m.setResolution(0);
  m.xy_shift = 0.0;
  Plan plan = startSearch(start_in, goal, deadline, t0);
  std::size_t expansions = plan.expansions;
  // Merging lost the way through: the same cells shifted by half a cell (shift_on_exhaustion),
  // then finer cells (refine_on_exhaustion).
  if (m.last_end == SearchEnd::kExhausted && params_.shift_on_exhaustion && Clock::now() < deadline) {
    m.xy_shift = 0.5;
    stats_.shifted = true;
    plan = startSearch(start_in, goal, deadline, t0);
    expansions += plan.expansions;
    plan.message += " (search 2 on cells shifted by half a cell after an exhausted one; " + std::to_string(expansions) +
                    " expansions in all)";
    if (m.last_end == SearchEnd::kExhausted) m.xy_shift = 0.0;
  }
  while (m.last_end == SearchEnd::kExhausted && stats_.refinements < params_.refine_on_exhaustion &&
         Clock::now() < deadline) {
    m.setResolution(++stats_.refinements);
    plan = startSearch(start_in, goal, deadline, t0);
    expansions += plan.expansions;
    plan.message += " (search " + std::to_string(stats_.refinements + (stats_.shifted ? 2 : 1)) + " on cells of " +
                    std::to_string(1.0 / m.inv_xy) + " m and " + std::to_string(m.heading_cells) +
                    " headings after exhausted coarser ones; " + std::to_string(expansions) + " expansions in all)";
  }
  return plan;
}

Plan Planner::startSearch(const State& start_in, const GoalRegion& goal, Clock::time_point deadline,
                          Clock::time_point t0) {
  Impl& m = *impl_;
  m.resetSearch();
  m.last_end = SearchEnd::kConverged;  // a refused request ends no search
  State start = start_in;
  start.theta = wrapAngle(start.theta);
  Plan plan;
  if (refuse(start, goal, t0, &plan)) return plan;
  if (sampler_->fixedSet()) {
    m.buildFixedPrimitives();
    stats_.dropped_controls = 0;
    for (std::size_t i = 0; i < m.fixed_count; ++i) stats_.dropped_controls += m.prims[i].valid ? 0 : 1;
  }
  m.start = start;
  m.goal = goal;
  stats_.heuristic_cost_per_metre = params_.heuristic == "none" ? 0.0 : m.costPerMetre();
  m.makeHeuristic(stats_.heuristic_cost_per_metre);
  m.findOrCreate(kGoalKey);            // node kGoalNode
  m.findOrCreate(m.cellKey(start));    // node kStartNode
  m.nodes[kStartNode].rhs = 0.0;
  m.nodes[kStartNode].rhs_state = start;
  m.nodes[kStartNode].state = start;
  m.nodes[kStartNode].h_state = m.nodes[kStartNode].h_rhs = m.pot(start);
  m.updateVertex(kStartNode);
  m.has_search = true;
  return runSearch(deadline, t0);
}

Plan Planner::replan() {
  return replan(Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(params_.time_limit)));
}

Plan Planner::replan(Clock::time_point deadline) {
  const Clock::time_point t0 = Clock::now();
  Impl& m = *impl_;
  Plan plan;
  if (!m.has_search) {
    plan.status = PlanStatus::kNoPath;
    plan.message = "replan() needs a previous solve() on this map";
    return plan;
  }
  if (refuse(m.start, m.goal, t0, &plan)) return plan;
  stats_.edges_rechecked = 0;
  stats_.edges_rekeyed = 0;
  // Plan from scratch (what a fresh planner does) when the graph is a new one.
  auto from_scratch = [&](const char* why) {
    Plan fresh = solve(m.start, m.goal, deadline);
    fresh.message += std::string(" (replan: ") + why + ", planned from scratch)";
    fresh.planning_time_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return fresh;
  };
  // The geodesic heuristic's walls changed with the map: every reduced cost and with them the
  // merging change.
  if (!m.searchWallsCurrent()) return from_scratch("the heuristic's walls changed");
  // The last solve() ended on other cells than the params' (after an exhausted search): a fresh
  // solve() on the new map starts on the params' cells again, so the repair would answer for
  // another graph.
  if (stats_.shifted || stats_.refinements > 0) return from_scratch("the last search ran on shifted or finer cells");
  if (!m.pending_fine.empty()) {
    const Box2 region = m.pending_fine;
    m.pending_fine = Box2();
    // The start's own cell changed: the search's root is another node.
    if (m.cellKey(m.start) != m.nodes[kStartNode].key) return from_scratch("the start's grid cell changed");
    stats_.edges_rekeyed = m.rekeyStrides(region);
  }
  if (!m.pending.empty()) {
    // A stride can only change status if its swept footprint reaches a changed cell.
    // (The keep-clear zone reaches farther: a stride can enter or leave it from farther away.)
    // (maskReach(), not reach(): with reach() strides 1-2 cells farther out kept the status of the
    // old map, which checkInvariants() now compares with the checkers.)
    const Box2 region = m.pending.grown(m.softZone() ? m.soft_checker.maskReach() : m.checker.maskReach());
    const std::size_t n_edges = m.edges.size();
    for (std::size_t i = 0; i < n_edges; ++i) {
      Edge& ed = m.edges[i];
      // (An unchecked stride has not been used: it is checked against the new map when it is.)
      if (!ed.alive || ed.prim < 0 || !ed.checked) continue;
      const Primitive& p = m.prims[static_cast<size_t>(ed.prim)];
      const State from = m.nodes[ed.from].state;
      const Box2 swept{from.x - p.reach, from.y - p.reach, from.x + p.reach, from.y + p.reach};
      if (!swept.intersects(region)) continue;
      ++stats_.edges_rechecked;
      const double c = m.heading_cs[static_cast<size_t>(ed.from)][0], sn = m.heading_cs[static_cast<size_t>(ed.from)][1];
      const bool free = m.strideFree(from, c, sn, p);
      const std::int32_t e = static_cast<std::int32_t>(i);
      const bool near = free && m.strideNear(from, c, sn, p, m.softClearance(from));
      const bool cost_changed = near != ed.near;
      if (cost_changed) ed.near = near;
      if (cost_changed && free && !ed.blocked) {
        // Still free, another cost: the node it leads to takes its best stride again.
        if (m.nodes[ed.to].best_edge == e) {
          m.recomputeRhs(ed.to);
          m.updateVertex(ed.to);
        } else if (std::isfinite(m.nodes[ed.from].g)) {
          m.relax(e);
        }
      } else if (free && ed.blocked) {
        ed.blocked = false;
        if (m.edges[i].to < 0) {
          const std::int32_t v = m.findOrCreate(m.cellKey(m.edges[i].end));
          m.edges[i].to = v;
          m.linkIn(e);
        }
        if (std::isfinite(m.nodes[m.edges[i].from].g)) m.relax(e);
      } else if (!free && !ed.blocked) {
        ed.blocked = true;
        if (m.nodes[ed.to].best_edge == e) {
          m.recomputeRhs(ed.to);
          m.updateVertex(ed.to);
        }
      }
    }
    m.pending = Box2();
  }
  return runSearch(deadline, t0);
}

Plan Planner::runSearch(Clock::time_point deadline, Clock::time_point t0) {
  Impl& m = *impl_;
  std::size_t expansions = 0;
  const SearchEnd end = m.computeShortestPath(deadline, &expansions);
  m.last_end = end;
  stats_.total_expansions += expansions;
  Plan plan = m.finish(end, expansions);
  stats_.nodes = m.nodes.size();
  stats_.edges = m.edges.size();
  plan.planning_time_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return plan;
}

bool Planner::refuse(const State& start, const GoalRegion& goal, Clock::time_point t0, Plan* plan) const {
  plan->start = start;
  plan->goal = goal;
  std::string why;
  if (!impl_->has_map) {
    plan->status = PlanStatus::kInvalidStart;
    plan->message = "no map set";
  } else if (!impl_->validStart(start, &why)) {
    plan->status = PlanStatus::kInvalidStart;
    plan->message = why;
  } else if (!impl_->validGoal(goal, &why)) {
    plan->status = PlanStatus::kInvalidGoal;
    plan->message = why;
  }
  if (plan->message.empty()) return false;
  plan->planning_time_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return true;
}

bool Planner::strideCollisionFree(const State& from, const Control& u) const {
  if (!impl_->has_map || !model_->domain().contains(u)) return false;
  // Build the primitive in a scratch copy so the planner's caches stay untouched.
  Impl& m = *impl_;
  const std::size_t samples_before = m.samples.size();
  Primitive p;
  const bool ok = m.buildPrimitive(u, &p) && m.strideFree(from, std::cos(from.theta), std::sin(from.theta), p);
  m.samples.resize(samples_before);
  return ok;
}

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
      const State& from = m.nodes[ed.from].state;
      const Primitive& p = m.prims[static_cast<size_t>(ed.prim)];
      const double c = m.heading_cs[static_cast<size_t>(ed.from)][0], sn = m.heading_cs[static_cast<size_t>(ed.from)][1];
      const bool free = m.strideFree(from, c, sn, p);
      const bool near = free && m.softZone() && !m.strideFreeOf(m.soft_checker, from, c, sn, p);
      if (status.first != free || status.second != near) {
        return fail(static_cast<size_t>(ed.from), "stride " + std::to_string(i) + " is " + (status.first ? "free" : "blocked") +
                    (status.second ? ", in the zone" : "") + " in the graph but " + (free ? "free" : "blocked") +
                    (near ? ", in the zone" : "") + " on the map");
      }
    }
    if (!status.first) continue;
    ed.near = status.second;
    min_in[static_cast<size_t>(ed.to)] = std::min(min_in[static_cast<size_t>(ed.to)], m.nodes[ed.from].g + m.edgeCostNow(ed));
    const Node& from = m.nodes[ed.from];
    if (!from.expanded) return fail(static_cast<size_t>(ed.from), "live stride from an unexpanded node");
    if (ed.prim >= 0) {
      const Primitive& p = m.prims[static_cast<size_t>(ed.prim)];
      const double c = m.heading_cs[static_cast<size_t>(ed.from)][0], sn = m.heading_cs[static_cast<size_t>(ed.from)][1];
      if (std::abs(c - std::cos(from.state.theta)) > 1e-12 || std::abs(sn - std::sin(from.state.theta)) > 1e-12) {
        return fail(static_cast<size_t>(ed.from), "the heading's cosine and sine have drifted from the heading");
      }
      if (std::abs(from.state.x + c * p.ex - sn * p.ey - ed.end.x) > 1e-9 ||
          std::abs(from.state.y + sn * p.ex + c * p.ey - ed.end.y) > 1e-9) {
        return fail(static_cast<size_t>(ed.from), "live stride does not start at the node's state");
      }
      if (m.cellKey(ed.end) != m.nodes[ed.to].key) return fail(static_cast<size_t>(ed.to), "stride ends in another cell");
    }
  }
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    const Node& nd = m.nodes[n];
    if (static_cast<std::int32_t>(n) == kStartNode) {
      if (nd.rhs != 0.0) return fail(n, "start rhs is not 0");
    } else {
      if (nd.rhs != min_in[n]) return fail(n, "rhs " + std::to_string(nd.rhs) + " != min over predecessors " + std::to_string(min_in[n]));
      if (std::isfinite(nd.rhs)) {
        if (nd.best_edge < 0) return fail(n, "finite rhs without back-pointer");
        const Edge& be = m.edges[static_cast<size_t>(nd.best_edge)];
        if (!be.alive || be.blocked || be.to != static_cast<std::int32_t>(n)) return fail(n, "back-pointer to a dead, blocked or foreign stride");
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
      if (he.node != static_cast<std::int32_t>(n) || he.key.k1 != hk.k1 || he.key.k2 != hk.k2) return fail(n, "stale queue key");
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
