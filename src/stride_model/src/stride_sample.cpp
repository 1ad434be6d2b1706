#include "stride_model/stride_sample.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace stride_model {

TrainingData selectTrainingData(const std::vector<StrideRecord>& samples, const ControlDomain& domain,
                                int settle_strides, SampleFilterReport* report) {
  SampleFilterReport r;
  std::vector<const StrideRecord*> kept;
  kept.reserve(samples.size());
  for (const StrideRecord& s : samples) {
    if (s.gait != domain.gait) {
      ++r.other_gait;
      continue;
    }
    if (s.startup) {
      ++r.startup;
      continue;
    }
    if (static_cast<long>(s.strides_since_change) < settle_strides) {
      ++r.settling;
      continue;
    }
    const double parameter = s.command().parameter();
    const double v[] = {s.f, parameter, s.omega, s.vx, s.vy, s.mean_power};
    bool finite = true;
    for (double x : v) finite = finite && std::isfinite(x);
    if (!finite) {
      ++r.non_finite;
      continue;
    }
    if (!domain.contains(s.f, parameter)) {
      ++r.out_of_domain;
      continue;
    }
    kept.push_back(&s);
  }
  TrainingData data;
  data.inputs.resize(2, static_cast<Eigen::Index>(kept.size()));
  data.targets.resize(4, static_cast<Eigen::Index>(kept.size()));
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    data.inputs.col(c) << kept[i]->f, kept[i]->command().parameter();
    data.targets.col(c) << kept[i]->omega, kept[i]->vx, kept[i]->vy, kept[i]->mean_power;
  }
  r.kept = kept.size();
  if (report) *report = r;
  return data;
}

std::string datasetHash(const TrainingData& data) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  auto feed = [&h](double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    for (int b = 0; b < 8; ++b) {
      h ^= (bits >> (8 * b)) & 0xffU;
      h *= 0x100000001b3ULL;
    }
  };
  for (Eigen::Index c = 0; c < data.inputs.cols(); ++c) {
    feed(data.inputs(0, c));
    feed(data.inputs(1, c));
    for (int k = 0; k < 4; ++k) feed(data.targets(k, c));
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace stride_model
