#include "sbmpo_planner/options.h"

#include <array>
#include <utility>

namespace sbmpo_planner {
namespace {

template <class E, std::size_t N>
using Names = std::array<std::pair<E, const char*>, N>;

// Finds @p text among @p names; the error lists them ("cost must be 'energy' or 'distance', got 'x'").
template <class E, std::size_t N>
Status parseName(const Names<E, N>& names, const char* option, const std::string& text, E* out) {
  std::string allowed;
  for (std::size_t i = 0; i < N; ++i) {
    if (text == names[i].second) {
      *out = names[i].first;
      return Status::success();
    }
    allowed += std::string(i == 0 ? "" : i + 1 == N ? " or " : ", ") + "'" + names[i].second + "'";
  }
  return Status::failure(std::string(option) + " must be " + allowed + ", got '" + text + "'");
}

template <class E, std::size_t N>
const char* nameOf(const Names<E, N>& names, E value) {
  for (const auto& n : names) {
    if (n.first == value) return n.second;
  }
  return "?";
}

constexpr Names<Propagation, 2> kPropagations{{{Propagation::kPaper, "paper"}, {Propagation::kArc, "arc"}}};
constexpr Names<CostKind, 2> kCosts{{{CostKind::kEnergy, "energy"}, {CostKind::kDistance, "distance"}}};
constexpr Names<SamplerKind, 4> kSamplers{{{SamplerKind::kHalton, "halton"},
                                           {SamplerKind::kGrid, "grid"},
                                           {SamplerKind::kRandom, "random"},
                                           {SamplerKind::kTurns, "turns"}}};
constexpr Names<HeuristicKind, 4> kHeuristics{{{HeuristicKind::kObstacle, "obstacle"},
                                               {HeuristicKind::kGeodesic, "geodesic"},
                                               {HeuristicKind::kEuclidean, "euclidean"},
                                               {HeuristicKind::kNone, "none"}}};
constexpr Names<WallSelection, 2> kWallSelections{
    {{WallSelection::kOnTheWay, "on_the_way"}, {WallSelection::kAll, "all"}}};

}  // namespace

Status parsePropagation(const std::string& text, Propagation* out) {
  return parseName(kPropagations, "propagation", text, out);
}
const char* toString(Propagation p) { return nameOf(kPropagations, p); }

Status parseCostKind(const std::string& text, CostKind* out) { return parseName(kCosts, "cost", text, out); }
const char* toString(CostKind kind) { return nameOf(kCosts, kind); }

Status parseSamplerKind(const std::string& text, SamplerKind* out) {
  return parseName(kSamplers, "sampler", text, out);
}
const char* toString(SamplerKind kind) { return nameOf(kSamplers, kind); }

Status parseHeuristicKind(const std::string& text, HeuristicKind* out) {
  return parseName(kHeuristics, "heuristic", text, out);
}
const char* toString(HeuristicKind kind) { return nameOf(kHeuristics, kind); }

Status parseWallSelection(const std::string& text, WallSelection* out) {
  return parseName(kWallSelections, "wall_selection", text, out);
}
const char* toString(WallSelection selection) { return nameOf(kWallSelections, selection); }

}  // namespace sbmpo_planner
